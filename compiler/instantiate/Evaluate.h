// Constant evaluation of parameter expressions during instantiation.
//
// Structural parameters (array sizes, for ranges, if-equation conditions, component conditions) must
// have values at flattening, and package constants are folded into the flat model. This evaluator
// computes such values from expressions whose names the caller resolves: it knows arithmetic,
// relations, logic, if-expressions, arrays, ranges and the pure built-in functions, and reports
// anything else as "cannot be evaluated" with the offending sub-expression.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ast/Ast.h"

namespace vmt::instantiate {

struct Value {
  enum class Kind { Real, Integer, Boolean, String, Enumeration, Array };
  Kind kind = Kind::Integer;
  double real = 0;
  long long integer = 0;      // Integer value, or the 1-based index of an enumeration literal
  bool boolean = false;
  std::string text;           // String value, or "Type.literal" of an enumeration value
  const ast::ClassDef* enumeration = nullptr;  // the type of an enumeration value (for ranges)
  std::vector<Value> elements;  // Array: the elements along the first dimension

  static Value ofReal(double v);
  static Value ofInteger(long long v);
  static Value ofBoolean(bool v);
  static Value ofString(std::string v);
  static Value ofArray(std::vector<Value> elements);

  bool isNumeric() const { return kind == Kind::Real || kind == Kind::Integer; }
  double asReal() const { return kind == Kind::Real ? real : static_cast<double>(integer); }
  std::vector<long long> dimensions() const;
};

// Thrown by the evaluator; the caller turns it into a diagnostic at `span`.
struct EvaluationError {
  Span span;
  std::string message;
};

// Resolves a component reference (ExprKind::Ref) to its value, or throws EvaluationError.
using RefEvaluator = std::function<Value(const ast::Expr& ref)>;
// Gives the dimensions of the array a reference denotes, for size() and 'end' (nullopt: unknown).
using RefDimensions = std::function<std::optional<std::vector<long long>>(const ast::Expr& ref)>;

class Evaluator {
 public:
  Evaluator(RefEvaluator evaluateRef, RefDimensions dimensionsOf)
      : evaluateRef_(std::move(evaluateRef)), dimensionsOf_(std::move(dimensionsOf)) {}

  Value evaluate(const ast::Expr& expr);

 private:
  Value evaluateCall(const ast::Expr& call);
  Value evaluateRef(const ast::Expr& ref);
  Value binary(const ast::Expr& expr, const Value& a, const Value& b);
  Value iterate(const ast::Expr& expr, std::size_t iterator, const std::function<Value()>& body);

  RefEvaluator evaluateRef_;
  RefDimensions dimensionsOf_;
  std::vector<std::pair<std::string, Value>> iterators_;  // active reduction/comprehension iterators
  std::vector<std::vector<long long>> endStack_;        // dimensions of the array being subscripted
};

// `expr` with every 'end' that belongs to this subscript replaced by `size` ('end' inside the
// subscripts of a nested reference belongs to that reference and is kept).
ast::ExprPtr substituteEnd(const ast::ExprPtr& expr, long long size);

// Builds a literal expression for a value (used to fold package constants into the flat model).
ast::ExprPtr toExpr(const Value& value, const Span& span);
std::string describe(const Value& value);

}  // namespace vmt::instantiate
