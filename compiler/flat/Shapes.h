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
  static std::optional<long long> rangeCount(const ast::Expr& range);

 private:
  std::optional<Shape> binary(const ast::Expr& e) const;
  std::optional<Shape> call(const ast::Expr& e) const;

  std::unordered_map<std::string, Shape> dims_;
  std::unordered_map<std::string, Shape> outputs_;
};

}  // namespace vmt::flat
