// Shapes of flat expressions: the dimensions of the value an expression denotes.
//
// A small inference over the flat model: variables carry their dimensions, literals and operators
// combine them per MLS 10.6 (element-wise operators keep the array operand's shape, '*' follows
// the matrix/vector product rules), and the built-ins that build or reduce arrays are known.
// Shapes that depend on run-time values are nullopt.
#pragma once

#include <functional>
#include <map>
#include <unordered_map>
#include <optional>
#include <string>
#include <vector>

#include "ast/ArrayIndices.h"
#include "flat/FlatModel.h"

namespace vmt::flat {

using Shape = ast::Dimensions;

class ShapeInference {
 public:
  explicit ShapeInference(const FlatModel& model);
  std::optional<Shape> of(const ast::Expr& e) const;
  // The number of elements of a range whose bounds are Integer expressions of literals and
  // Integer parameters or constants with such bindings.
  std::optional<long long> rangeCount(const ast::Expr& range) const;

 private:
  std::optional<Shape> binary(const ast::Expr& e) const;
  std::optional<Shape> call(const ast::Expr& e) const;

  std::unordered_map<std::string, Shape> dims_;
  std::unordered_map<std::string, const Function*> functions_;  // those with an output
  std::unordered_map<std::string, const ast::Expr*> integerBindings_;  // scalar Integer parameters and constants
};

// The value of an Integer expression of literals and size(a, k) of the arrays in `arrays` (by
// name), with unary minus, + - * and div; nullopt for anything else.
// `names` (when given) gives the value of a scalar name (an Integer parameter, say).
std::optional<long long> integerValue(const ast::Expr& e, const std::map<std::string, Shape>& arrays,
                                      const std::function<std::optional<long long>(const std::string&)>& names = {});

// The dimensions of a function's variables at one call (MLS 12.4.5): an input's `:` takes the size
// of its argument, the other dimensions are Integer expressions of literals and size(input, k)
// with + - * and div. nullopt where a dimension is none of these or an argument does not fit.
class FunctionShapes {
 public:
  FunctionShapes(const Function& function, const std::vector<Shape>& argumentShapes);
  // Whether every input has a shape and every argument fits its input's declared dimensions.
  bool valid() const { return valid_; }
  std::optional<Shape> of(const Variable& variable) const;

 private:
  std::optional<long long> dimension(const ast::Expr& d) const;

  const Function& function_;
  std::map<std::string, Shape> inputs_;
  bool valid_ = true;
};

}  // namespace vmt::flat
