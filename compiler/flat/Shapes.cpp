#include "flat/Shapes.h"

#include <set>

namespace vmt::flat {

using ast::Expr;
using ast::ExprKind;

ShapeInference::ShapeInference(const FlatModel& model) {
  for (const Variable& v : model.variables) dims_[v.name] = v.dimensions;
  for (const Function& f : model.functions) {
    if (f.outputs.empty()) continue;
    const Variable& out = f.outputs[0];
    if (out.dimensionExpressions.empty()) outputs_[f.name] = Shape{};
    bool literal = true;
    Shape shape;
    for (const auto& d : out.dimensionExpressions) {
      if (d->kind != ExprKind::Integer)
        literal = false;
      else
        shape.push_back(d->intValue);
    }
    if (literal) outputs_[f.name] = shape;
  }
}

std::optional<Shape> ShapeInference::of(const Expr& e) const {
  switch (e.kind) {
    case ExprKind::Real:
    case ExprKind::Integer:
    case ExprKind::Boolean:
    case ExprKind::String:
      return Shape{};
    case ExprKind::Ref: {
      auto it = dims_.find(e.path[0].name);
      if (it == dims_.end()) return Shape{};  // iterators, enumeration literals, time
      Shape shape;
      const auto& subs = e.path[0].subscripts;
      for (std::size_t k = 0; k < it->second.size(); ++k) {
        if (k >= subs.size() || subs[k]->kind == ExprKind::Colon) {
          shape.push_back(it->second[k]);
        } else if (subs[k]->kind == ExprKind::Range) {
          auto count = rangeCount(*subs[k]);
          if (!count) return std::nullopt;
          shape.push_back(*count);
        } else if (subs[k]->kind == ExprKind::Array) {
          shape.push_back(static_cast<long long>(subs[k]->children.size()));
        }
      }
      return shape;
    }
    case ExprKind::Unary:
      return of(*e.children[0]);
    case ExprKind::Binary:
      return binary(e);
    case ExprKind::If:
      return of(*e.children[1]);
    case ExprKind::Array: {
      if (!e.iterators.empty()) return std::nullopt;
      if (e.children.empty()) return Shape{0};
      auto inner = of(*e.children[0]);
      if (!inner) return std::nullopt;
      Shape shape{static_cast<long long>(e.children.size())};
      shape.insert(shape.end(), inner->begin(), inner->end());
      return shape;
    }
    case ExprKind::Matrix: {
      long long rows = 0, columns = 0;
      for (const auto& row : e.rows) {
        long long height = 1, width = 0;
        for (const auto& item : row) {
          auto s = of(*item);
          if (!s) return std::nullopt;
          if (s->empty())
            width += 1;
          else if (s->size() == 1) {
            // A vector in a matrix constructor is a column (MLS 10.4.2: promoted to n x 1).
            height = (*s)[0];
            width += 1;
          } else {
            height = (*s)[0];
            width += (*s)[1];
          }
        }
        rows += height;
        columns = width;
      }
      return Shape{rows, columns};
    }
    case ExprKind::Range: {
      auto count = rangeCount(e);
      if (!count) return std::nullopt;
      return Shape{*count};
    }
    case ExprKind::Call:
      return call(e);
    default:
      return std::nullopt;
  }
}

std::optional<long long> ShapeInference::rangeCount(const Expr& range) {
  if (range.kind != ExprKind::Range) return std::nullopt;
  for (const auto& c : range.children) {
    if (c->kind != ExprKind::Integer) return std::nullopt;
  }
  long long start = range.children.front()->intValue, stop = range.children.back()->intValue;
  long long step = range.children.size() == 3 ? range.children[1]->intValue : 1;
  if (step == 0) return std::nullopt;
  long long count = (stop - start) / step + 1;
  return count < 0 ? 0 : count;
}

std::optional<Shape> ShapeInference::binary(const Expr& e) const {
  auto a = of(*e.children[0]);
  auto b = of(*e.children[1]);
  if (!a || !b) return std::nullopt;
  switch (e.op) {
    case ast::Op::Mul:
      if (a->size() == 1 && b->size() == 1) return Shape{};
      if (a->size() == 2 && b->size() == 1) return Shape{(*a)[0]};
      if (a->size() == 1 && b->size() == 2) return Shape{(*b)[1]};
      if (a->size() == 2 && b->size() == 2) return Shape{(*a)[0], (*b)[1]};
      return a->empty() ? b : a;
    case ast::Op::Less:
    case ast::Op::LessEq:
    case ast::Op::Greater:
    case ast::Op::GreaterEq:
    case ast::Op::Equal:
    case ast::Op::NotEqual:
    case ast::Op::And:
    case ast::Op::Or:
      return Shape{};
    default:
      return a->empty() ? b : a;
  }
}

std::optional<Shape> ShapeInference::call(const Expr& e) const {
  const std::string& name = e.path[0].name;
  static const std::set<std::string> elementWise = {
      "der",   "pre",  "noEvent", "abs",   "sign",     "sqrt", "sin",    "cos",       "tan",
      "asin",  "acos", "atan",    "sinh",  "cosh",     "tanh", "exp",    "log",       "log10",
      "floor", "ceil", "integer", "delay", "homotopy", "edge", "change", "semiLinear", kStartValue};
  static const std::set<std::string> scalar = {"sum",    "product", "scalar", "ndims", "initial", "terminal",
                                               "sample", "atan2",   "mod",    "rem",   "div",     "String"};
  if (elementWise.count(name)) return e.children.empty() ? std::optional<Shape>(Shape{}) : of(*e.children[0]);
  if (name == "smooth") return of(*e.children.at(1));
  if (scalar.count(name)) return Shape{};
  if (name == "min" || name == "max")
    return e.children.size() == 2 ? of(*e.children[0]) : std::optional<Shape>(Shape{});
  if (name == "size") return e.children.size() == 2 ? std::optional<Shape>(Shape{}) : std::nullopt;
  if (name == "transpose") {
    auto s = of(*e.children[0]);
    if (!s || s->size() != 2) return std::nullopt;
    return Shape{(*s)[1], (*s)[0]};
  }
  if (name == "cross") return Shape{3};
  if (name == "zeros" || name == "ones" || name == "fill") {
    Shape shape;
    for (std::size_t i = name == "fill" ? 1 : 0; i < e.children.size(); ++i) {
      if (e.children[i]->kind != ExprKind::Integer) return std::nullopt;
      shape.push_back(e.children[i]->intValue);
    }
    return shape;
  }
  if (name == "identity") {
    if (e.children[0]->kind != ExprKind::Integer) return std::nullopt;
    return Shape{e.children[0]->intValue, e.children[0]->intValue};
  }
  if (auto it = outputs_.find(name); it != outputs_.end()) return it->second;
  return std::nullopt;
}

}  // namespace vmt::flat
