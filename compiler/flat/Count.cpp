#include "flat/Count.h"

#include <map>
#include <optional>
#include <set>

#include "flat/Printer.h"

namespace vmt::flat {

using ast::Expr;
using ast::ExprKind;
using Shape = std::vector<long long>;

namespace {

class ShapeInference {
 public:
  explicit ShapeInference(const FlatModel& model) {
    for (const Variable& v : model.variables) dims_[v.name] = v.dimensions;
    for (const Function& f : model.functions) {
      if (f.outputs.empty()) continue;
      const Variable& out = f.outputs[0];
      if (out.dimensionExpressions.empty()) outputs_[f.name] = Shape{};
      bool literal = true;
      Shape shape;
      for (const auto& d : out.dimensionExpressions) {
        if (d->kind != ExprKind::Integer) literal = false;
        else shape.push_back(d->intValue);
      }
      if (literal) outputs_[f.name] = shape;
    }
  }

  // nullopt when the shape cannot be known from the flat model alone.
  std::optional<Shape> of(const Expr& e) const {
    switch (e.kind) {
      case ExprKind::Real: case ExprKind::Integer: case ExprKind::Boolean: case ExprKind::String:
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
      case ExprKind::Unary: return of(*e.children[0]);
      case ExprKind::Binary: return binary(e);
      case ExprKind::If: return of(*e.children[1]);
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
            if (s->empty()) width += 1;
            else if (s->size() == 1) width += (*s)[0];
            else {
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
      case ExprKind::Call: return call(e);
      default: return std::nullopt;
    }
  }

 private:
  static std::optional<long long> rangeCount(const Expr& range) {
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

  std::optional<Shape> binary(const Expr& e) const {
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
      case ast::Op::Less: case ast::Op::LessEq: case ast::Op::Greater: case ast::Op::GreaterEq:
      case ast::Op::Equal: case ast::Op::NotEqual: case ast::Op::And: case ast::Op::Or:
        return Shape{};
      default:
        return a->empty() ? b : a;
    }
  }

  std::optional<Shape> call(const Expr& e) const {
    const std::string& name = e.path[0].name;
    static const std::set<std::string> elementWise = {
        "der", "pre", "noEvent", "abs", "sign", "sqrt", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh",
        "tanh", "exp", "log", "log10", "floor", "ceil", "integer", "delay", "homotopy", "edge", "change", "semiLinear"};
    static const std::set<std::string> scalar = {"sum", "product", "scalar", "ndims", "initial", "terminal", "sample",
                                                 "atan2", "mod", "rem", "div", "String"};
    if (elementWise.count(name)) return e.children.empty() ? std::optional<Shape>(Shape{}) : of(*e.children[0]);
    if (name == "smooth") return of(*e.children.at(1));
    if (scalar.count(name)) return Shape{};
    if (name == "min" || name == "max") return e.children.size() == 2 ? of(*e.children[0]) : std::optional<Shape>(Shape{});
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

  std::map<std::string, Shape> dims_;
  std::map<std::string, Shape> outputs_;
};

long long product(const Shape& shape) {
  long long n = 1;
  for (long long d : shape) n *= d;
  return n;
}

class EquationCounter {
 public:
  EquationCounter(const ShapeInference& shapes, DiagnosticSink& sink) : shapes_(shapes), sink_(sink) {}

  long long count(const std::vector<ast::Equation>& equations) {
    long long total = 0;
    for (const ast::Equation& eq : equations) total += count(eq);
    return total;
  }

 private:
  long long count(const ast::Equation& eq) {
    switch (eq.kind) {
      case ast::EquationKind::Simple: {
        auto left = shapes_.of(*eq.lhs);
        auto right = shapes_.of(*eq.rhs);
        if (eq.lhs->kind == ExprKind::Tuple) {
          long long n = 0;
          for (const auto& c : eq.lhs->children) n += c ? product(shapes_.of(*c).value_or(Shape{})) : 0;
          return n;
        }
        if (left && right && *left != *right && !(left->empty() && right->empty())) {
          sink_.error("T012", eq.span, "the two sides of this equation have different sizes: " + describe(*left) + " and " + describe(*right),
                      "both sides of an equation must have the same dimensions (MLS 10.6)");
        }
        if (left) return product(*left);
        if (right) return product(*right);
        return 1;
      }
      case ast::EquationKind::Connect: return 0;
      case ast::EquationKind::Call: return 0;
      case ast::EquationKind::For: {
        long long iterations = 1;
        for (const auto& it : eq.iterators) {
          auto shape = shapes_.of(*it.range);
          iterations *= shape && !shape->empty() ? (*shape)[0] : 1;
        }
        return iterations * count(eq.body);
      }
      case ast::EquationKind::If: {
        std::optional<long long> size;
        for (const auto& branch : eq.branches) {
          long long n = count(branch.body);
          if (size && *size != n) {
            sink_.error("T019", branch.span, "the branches of this if-equation have different numbers of equations (" +
                        std::to_string(*size) + " and " + std::to_string(n) + ")",
                        "an if-equation with a non-parameter condition needs the same number of equations in every branch (MLS 8.3.4)");
          }
          if (!size) size = n;
        }
        bool hasElse = !eq.branches.empty() && !eq.branches.back().condition;
        if (!hasElse && size && *size > 0) {
          sink_.error("T019", eq.span, "this if-equation has no else branch", "add 'else' with the same number of equations (MLS 8.3.4)");
        }
        return size.value_or(0);
      }
      case ast::EquationKind::When: return eq.branches.empty() ? 0 : count(eq.branches[0].body);
    }
    return 0;
  }

  static std::string describe(const Shape& shape) {
    if (shape.empty()) return "scalar";
    std::string text = "[";
    for (std::size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
    return text + "]";
  }

  const ShapeInference& shapes_;
  DiagnosticSink& sink_;
};

void collectDerivatives(const Expr& e, std::set<std::string>& out) {
  if (e.kind == ExprKind::Call && e.path.size() == 1 && e.path[0].name == "der" && e.children.size() == 1 &&
      e.children[0]->kind == ExprKind::Ref) {
    out.insert(e.children[0]->path[0].name);
  }
  for (const auto& c : e.children) {
    if (c) collectDerivatives(*c, out);
  }
  for (const auto& row : e.rows) {
    for (const auto& c : row) collectDerivatives(*c, out);
  }
  for (const auto& a : e.namedArgs) collectDerivatives(*a.value, out);
}

void collectDerivatives(const std::vector<ast::Equation>& equations, std::set<std::string>& out) {
  for (const ast::Equation& eq : equations) {
    for (const auto* e : {&eq.lhs, &eq.rhs, &eq.call}) {
      if (*e) collectDerivatives(**e, out);
    }
    collectDerivatives(eq.body, out);
    for (const auto& b : eq.branches) collectDerivatives(b.body, out);
  }
}

void collectAssigned(const std::vector<ast::Statement>& statements, std::set<std::string>& out) {
  for (const ast::Statement& st : statements) {
    if (st.kind == ast::StatementKind::Assign && st.lhs) {
      if (st.lhs->kind == ExprKind::Ref) out.insert(st.lhs->path[0].name);
      for (const auto& c : st.lhs->children) {
        if (c && c->kind == ExprKind::Ref) out.insert(c->path[0].name);
      }
    }
    collectAssigned(st.body, out);
    for (const auto& b : st.branches) collectAssigned(b.body, out);
  }
}

}  // namespace

ModelCounts countModel(const FlatModel& model, DiagnosticSink& sink) {
  ModelCounts counts;
  std::set<std::string> derivatives;
  collectDerivatives(model.equations, derivatives);
  std::map<std::string, long long> sizes;
  for (const Variable& v : model.variables) {
    long long n = v.scalarCount();
    sizes[v.name] = n;
    counts.variables += n;
    if (v.variability == ast::Variability::Parameter) counts.parameters += n;
    else if (v.variability == ast::Variability::Constant) counts.constants += n;
    else if (v.causality == ast::Causality::Input) counts.topLevelInputs += n;
    else if (v.typeName != "String") counts.unknowns += n;
    if (derivatives.count(v.name)) counts.stateCandidates += n;
  }
  ShapeInference shapes(model);
  EquationCounter counter(shapes, sink);
  counts.equations = counter.count(model.equations);
  counts.initialEquations = counter.count(model.initialEquations);
  for (const auto& algorithm : model.algorithms) {
    std::set<std::string> assigned;
    collectAssigned(algorithm, assigned);
    for (const std::string& name : assigned) counts.algorithmOutputs += sizes.count(name) ? sizes[name] : 1;
  }
  // Bindings of non-parameters are equations too (MLS 4.4.3).
  for (const Variable& v : model.variables) {
    if (v.binding && v.variability != ast::Variability::Parameter && v.variability != ast::Variability::Constant &&
        v.causality != ast::Causality::Input)
      counts.equations += v.scalarCount();
  }
  return counts;
}

}  // namespace vmt::flat
