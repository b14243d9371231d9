#include "flat/Check.h"

#include <algorithm>
#include <functional>
#include <map>
#include <unordered_map>
#include <optional>
#include <set>

#include "ast/Printer.h"
#include "flat/Shapes.h"

namespace vmt::flat {

using ast::Expr;
using ast::ExprKind;
using ast::product;

namespace {

std::string shapeText(const Shape& shape) {
  if (shape.empty()) return "scalar";
  std::string text = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + "]";
}

class TypeInference;
void checkOperands(const Expr& e, const TypeInference& types, const ShapeInference& shapes, DiagnosticSink& sink);
void checkBindingTypes(const FlatModel& model, const TypeInference& types, DiagnosticSink& sink);
void checkParameterCycles(const FlatModel& model, DiagnosticSink& sink);

// The kind of value an expression has; Unknown where the flat model alone cannot tell.
enum class Kind { Unknown, Integer, Real, Boolean, String, Enumeration };

class TypeInference {
 public:
  explicit TypeInference(const FlatModel& model) {
    for (const Variable& v : model.variables) variables_[v.name] = kindOfType(v.typeName);
    for (const Function& f : model.functions) {
      if (!f.outputs.empty()) outputs_[f.name] = kindOfType(f.outputs[0].typeName);
    }
  }

  static Kind kindOfType(const std::string& typeName) {
    if (typeName == "Real") return Kind::Real;
    if (typeName == "Integer") return Kind::Integer;
    if (typeName == "Boolean") return Kind::Boolean;
    if (typeName == "String") return Kind::String;
    return typeName.empty() ? Kind::Unknown : Kind::Enumeration;
  }

  static const char* name(Kind kind) {
    switch (kind) {
      case Kind::Integer: return "Integer";
      case Kind::Real: return "Real";
      case Kind::Boolean: return "Boolean";
      case Kind::String: return "String";
      case Kind::Enumeration: return "an enumeration";
      case Kind::Unknown: return "unknown";
    }
    return "unknown";
  }

  // Whether a value of kind `value` may stand where `target` is expected.
  static bool compatible(Kind target, Kind value) {
    if (target == Kind::Unknown || value == Kind::Unknown || target == value) return true;
    return target == Kind::Real && value == Kind::Integer;
  }

  Kind of(const Expr& e) const {
    switch (e.kind) {
      case ExprKind::Real: return Kind::Real;
      case ExprKind::Integer: return Kind::Integer;
      case ExprKind::Boolean: return Kind::Boolean;
      case ExprKind::String: return Kind::String;
      case ExprKind::Ref: {
        if (auto it = variables_.find(e.path[0].name); it != variables_.end()) return it->second;
        if (e.path[0].name == "time") return Kind::Real;
        if (e.path.size() > 1) return Kind::Enumeration;  // flat variables are one dotted name; E.a is a literal
        return Kind::Unknown;  // iterators, enumeration literals
      }
      case ExprKind::Unary: return e.op == ast::Op::Not ? Kind::Boolean : of(*e.children[0]);
      case ExprKind::Binary:
        switch (e.op) {
          case ast::Op::And: case ast::Op::Or: case ast::Op::Less: case ast::Op::LessEq: case ast::Op::Greater:
          case ast::Op::GreaterEq: case ast::Op::Equal: case ast::Op::NotEqual:
            return Kind::Boolean;
          case ast::Op::Div: case ast::Op::ElemDiv: case ast::Op::Pow: case ast::Op::ElemPow: return Kind::Real;
          default: {
            Kind a = of(*e.children[0]), b = of(*e.children[1]);
            if (a == Kind::String && b == Kind::String) return Kind::String;
            if (a == Kind::Real || b == Kind::Real) return Kind::Real;
            if (a == Kind::Integer && b == Kind::Integer) return Kind::Integer;
            return Kind::Unknown;
          }
        }
      case ExprKind::If: {
        Kind k = of(*e.children[1]);
        for (std::size_t i = 1; i < e.children.size(); i += 2) {
          if (of(*e.children[i]) == Kind::Real) k = Kind::Real;
        }
        return of(*e.children.back()) == Kind::Real ? Kind::Real : k;
      }
      case ExprKind::Array:
        if (!e.iterators.empty()) return Kind::Unknown;
        for (const auto& c : e.children) {
          if (of(*c) == Kind::Real) return Kind::Real;
        }
        return e.children.empty() ? Kind::Unknown : of(*e.children[0]);
      case ExprKind::Matrix:
        for (const auto& row : e.rows) {
          for (const auto& c : row) {
            if (of(*c) == Kind::Real) return Kind::Real;
          }
        }
        return e.rows.empty() || e.rows[0].empty() ? Kind::Unknown : of(*e.rows[0][0]);
      case ExprKind::Range: return of(*e.children[0]);
      case ExprKind::Call: return call(e);
      default: return Kind::Unknown;
    }
  }

 private:
  Kind call(const Expr& e) const {
    const std::string& name = e.path[0].name;
    static const std::set<std::string> real = {"der", "sqrt", "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh",
                                               "cosh", "tanh", "exp", "log", "log10", "floor", "ceil", "delay", "linspace"};
    static const std::set<std::string> integer = {"size", "ndims", "integer", "Integer", "sign"};
    static const std::set<std::string> boolean = {"initial", "terminal", "sample", "edge", "change"};
    static const std::set<std::string> sameAsArgument = {"pre", "noEvent", "abs", "min", "max", "sum", "product",
                                                         "transpose", "scalar", "vector", "matrix", "homotopy"};
    if (real.count(name)) return Kind::Real;
    if (integer.count(name)) return Kind::Integer;
    if (boolean.count(name)) return Kind::Boolean;
    if (name == "String") return Kind::String;
    if (name == "smooth") return e.children.size() > 1 ? of(*e.children[1]) : Kind::Unknown;
    if (sameAsArgument.count(name)) return e.children.empty() ? Kind::Unknown : of(*e.children[0]);
    if (name == "div" || name == "mod" || name == "rem") {
      if (e.children.size() != 2) return Kind::Unknown;
      return of(*e.children[0]) == Kind::Integer && of(*e.children[1]) == Kind::Integer ? Kind::Integer : Kind::Real;
    }
    if (name == "zeros" || name == "ones" || name == "identity") return Kind::Integer;
    if (name == "fill") return e.children.empty() ? Kind::Unknown : of(*e.children[0]);
    if (auto it = outputs_.find(name); it != outputs_.end()) return it->second;
    return Kind::Unknown;
  }

  std::unordered_map<std::string, Kind> variables_;
  std::unordered_map<std::string, Kind> outputs_;
};


class EquationCounter {
 public:
  EquationCounter(const FlatModel& model, const ShapeInference& shapes, const TypeInference& types, DiagnosticSink& sink)
      : shapes_(shapes), types_(types), sink_(sink) {
    for (const Variable& v : model.variables) {
      if (v.variability == ast::Variability::Continuous || v.variability == ast::Variability::Discrete) timeVarying_.insert(v.name);
    }
  }

  void requireBoolean(const Expr& condition, const char* what) {
    Kind kind = types_.of(condition);
    if (kind != Kind::Boolean && kind != Kind::Unknown) {
      sink_.error("T020", condition.span, std::string("the condition of ") + what + " must be Boolean, not " + TypeInference::name(kind),
                  "write a relation such as x > 0");
    }
  }

  // `initial`: an initial equation section, where parameters with fixed = false are unknowns.
  long long count(const std::vector<ast::Equation>& equations, bool initial) {
    ScopedInitial scope(initial_, initial);
    return count(equations);
  }

 private:
  struct ScopedInitial {
    bool& slot;
    bool saved;
    ScopedInitial(bool& s, bool value) : slot(s), saved(s) { slot = value; }
    ~ScopedInitial() { slot = saved; }
  };

  long long count(const std::vector<ast::Equation>& equations) {
    long long total = 0;
    for (const ast::Equation& eq : equations) total += count(eq);
    return total;
  }

  bool isTimeVarying(const std::string& name) const { return name == "time" || timeVarying_.count(name); }

  bool involvesTimeVaryingVariable(const Expr& e) const {
    if (e.kind == ExprKind::Ref && isTimeVarying(e.path[0].name)) return true;
    for (const auto& c : e.children) {
      if (c && involvesTimeVaryingVariable(*c)) return true;
    }
    for (const auto& row : e.rows) {
      for (const auto& c : row) {
        if (involvesTimeVaryingVariable(*c)) return true;
      }
    }
    for (const auto& a : e.namedArgs) {
      if (involvesTimeVaryingVariable(*a.value)) return true;
    }
    return false;
  }

  // The left-hand sides of the equations of a when-branch, as written (MLS 8.3.5.2).
  static void assignedNames(const std::vector<ast::Equation>& equations, std::set<std::string>& out) {
    for (const ast::Equation& eq : equations) {
      if (eq.kind == ast::EquationKind::Simple) {
        if (eq.lhs->kind == ExprKind::Tuple) {
          for (const auto& c : eq.lhs->children) {
            if (c) out.insert(toString(c));
          }
        } else {
          out.insert(toString(eq.lhs));
        }
      }
      assignedNames(eq.body, out);
      for (const auto& branch : eq.branches) assignedNames(branch.body, out);
    }
  }

  static std::string nameList(const std::set<std::string>& names) {
    std::string text = "{";
    for (const std::string& name : names) text += (text.size() > 1 ? ", " : "") + name;
    return text + "}";
  }

  void requireAssertArguments(const Expr& call) {
    auto argument = [&](std::size_t position, const char* name) -> const Expr* {
      if (position < call.children.size()) return call.children[position].get();
      for (const auto& a : call.namedArgs) {
        if (a.name == name) return a.value.get();
      }
      return nullptr;
    };
    if (const Expr* message = argument(1, "message"); message && !TypeInference::compatible(Kind::String, types_.of(*message))) {
      sink_.error("T020", message->span, std::string("the message of assert must be a String, not ") + TypeInference::name(types_.of(*message)),
                  "write the message as a String, e.g. \"x must be positive\" (MLS 8.3.7)");
    }
    if (const Expr* level = argument(2, "level"); level && !TypeInference::compatible(Kind::Enumeration, types_.of(*level))) {
      sink_.error("T020", level->span, std::string("the level of assert must be AssertionLevel.error or AssertionLevel.warning, not ") +
                  TypeInference::name(types_.of(*level)), "write AssertionLevel.warning or AssertionLevel.error (MLS 8.3.7)");
    }
  }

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
        checkOperands(*eq.lhs, types_, shapes_, sink_);
        checkOperands(*eq.rhs, types_, shapes_, sink_);
        if (!initial_ && !involvesTimeVaryingVariable(*eq.lhs) && !involvesTimeVaryingVariable(*eq.rhs)) {
          sink_.error("T025", eq.span, "this equation involves only parameters and constants, no variable",
                      "a parameter gets its value from its declaration equation, or with fixed = false from an initial equation (MLS 4.5, 8.6)");
        }
        Kind leftKind = types_.of(*eq.lhs), rightKind = types_.of(*eq.rhs);
        if (!TypeInference::compatible(leftKind, rightKind) && !TypeInference::compatible(rightKind, leftKind)) {
          sink_.error("T020", eq.span, std::string("the two sides of this equation have different types: ") +
                      TypeInference::name(leftKind) + " and " + TypeInference::name(rightKind),
                      "both sides of an equation must have the same type (MLS 8.3.1)");
        }
        if (left && right && *left != *right && !(left->empty() && right->empty())) {
          sink_.error("T012", eq.span, "the two sides of this equation have different sizes: " + shapeText(*left) + " and " + shapeText(*right),
                      "both sides of an equation must have the same dimensions (MLS 10.6)");
        }
        if (left) return product(*left);
        if (right) return product(*right);
        return 1;
      }
      case ast::EquationKind::Connect: return 0;
      case ast::EquationKind::Call:
        checkOperands(*eq.call, types_, shapes_, sink_);
        if (eq.call->path[0].name == "assert") {
          if (!eq.call->children.empty()) requireBoolean(*eq.call->children[0], "assert");
          requireAssertArguments(*eq.call);
        }
        return 0;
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
          if (branch.condition) requireBoolean(*branch.condition, "an if-equation");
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
      case ast::EquationKind::When: {
        std::optional<std::set<std::string>> firstAssigned;
        std::optional<long long> size;
        for (const auto& branch : eq.branches) {
          const long long n = count(branch.body);
          if (!size) size = n;
          if (branch.condition && branch.condition->kind != ExprKind::Array) requireBoolean(*branch.condition, "a when-equation");
          std::set<std::string> assigned;
          assignedNames(branch.body, assigned);
          if (firstAssigned && assigned != *firstAssigned) {
            sink_.error("T024", branch.span, "this elsewhen branch assigns " + nameList(assigned) + " but the first branch assigns " +
                        nameList(*firstAssigned), "every branch of a when-equation must assign the same variables (MLS 8.3.5.2)");
          }
          if (!firstAssigned) firstAssigned = std::move(assigned);
        }
        return size.value_or(0);
      }
    }
    return 0;
  }

  const ShapeInference& shapes_;
  const TypeInference& types_;
  DiagnosticSink& sink_;
  std::set<std::string> timeVarying_;  // continuous and discrete variables
  bool initial_ = false;
};

const char* operatorText(ast::Op op) {
  switch (op) {
    case ast::Op::Add: return "+";
    case ast::Op::Sub: return "-";
    case ast::Op::Mul: return "*";
    case ast::Op::Div: return "/";
    case ast::Op::ElemAdd: return ".+";
    case ast::Op::ElemSub: return ".-";
    case ast::Op::ElemMul: return ".*";
    case ast::Op::ElemDiv: return "./";
    case ast::Op::ElemPow: return ".^";
    default: return "";
  }
}

// Why the operand sizes of an arithmetic operator do not fit (MLS 10.6), or "" when they do.
std::string operandSizeProblem(ast::Op op, const Shape& a, const Shape& b) {
  const std::string sizes = shapeText(a) + " and " + shapeText(b);
  switch (op) {
    case ast::Op::Add: case ast::Op::Sub:
      if (a == b) return "";
      if (a.empty() || b.empty())
        return std::string("'") + operatorText(op) + "' of a scalar and an array (" + sizes + "); write '." + operatorText(op) + "' for element-wise";
      return std::string("the operands of '") + operatorText(op) + "' have different sizes: " + sizes;
    case ast::Op::ElemAdd: case ast::Op::ElemSub: case ast::Op::ElemMul: case ast::Op::ElemDiv: case ast::Op::ElemPow:
      if (a.empty() || b.empty() || a == b) return "";
      return std::string("the operands of '") + operatorText(op) + "' have different sizes: " + sizes;
    case ast::Op::Mul: {
      if (a.empty() || b.empty() || a.size() > 2 || b.size() > 2) return "";
      const long long inner = a.size() == 1 ? a[0] : a[1];
      if (inner == b[0]) return "";
      return "the sizes of the operands of '*' do not fit a matrix product: " + sizes;
    }
    case ast::Op::Div:
      return b.empty() ? "" : "'/' divides by an array (" + sizes + "); write './' for element-wise division";
    default: return "";
  }
}

// Built-ins whose arguments are numbers, and those whose argument is a Boolean (MLS 3.7).
const std::set<std::string>& numericArgumentBuiltins() {
  static const std::set<std::string> names = {"abs", "sign", "sqrt", "sin", "cos", "tan", "asin", "acos", "atan", "atan2",
                                              "sinh", "cosh", "tanh", "exp", "log", "log10", "floor", "ceil", "integer",
                                              "div", "mod", "rem", "der", "delay", "semiLinear", "sample"};
  return names;
}

// Operands of arithmetic must be numeric (or String for +), of and/or/not Boolean (MLS 3.4, 3.5);
// array operands must have fitting sizes (MLS 10.6); built-ins take arguments of their types (MLS 3.7).
void checkOperands(const Expr& e, const TypeInference& types, const ShapeInference& shapes, DiagnosticSink& sink) {
  for (const auto& c : e.children) {
    if (c) checkOperands(*c, types, shapes, sink);
  }
  for (const auto& row : e.rows) {
    for (const auto& c : row) checkOperands(*c, types, shapes, sink);
  }
  for (const auto& a : e.namedArgs) checkOperands(*a.value, types, shapes, sink);
  auto numeric = [](Kind k) { return k == Kind::Integer || k == Kind::Real || k == Kind::Unknown; };
  auto boolean = [](Kind k) { return k == Kind::Boolean || k == Kind::Unknown; };
  if (e.kind == ExprKind::Call && e.path.size() == 1 && e.iterators.empty()) {
    const std::string& name = e.path[0].name;
    const bool wantsNumber = numericArgumentBuiltins().count(name) > 0, wantsBoolean = name == "edge";
    for (const auto& argument : e.children) {
      Kind kind = types.of(*argument);
      if ((wantsNumber && !numeric(kind)) || (wantsBoolean && !boolean(kind))) {
        sink.error("T026", argument->span, "'" + name + "' needs " + (wantsBoolean ? "a Boolean" : "a Real or Integer") + " argument, not " +
                   TypeInference::name(kind), wantsBoolean ? "edge(b) is true when b changes to true; compare numbers first, e.g. edge(x > 0) (MLS 3.7.3)"
                                                           : "pass a number (MLS 3.7)");
      }
    }
  }
  if (e.kind == ExprKind::Unary && e.op == ast::Op::Not && !boolean(types.of(*e.children[0]))) {
    sink.error("T023", e.span, std::string("'not' needs a Boolean operand, not ") + TypeInference::name(types.of(*e.children[0])), "");
  }
  if (e.kind == ExprKind::Unary && (e.op == ast::Op::Neg || e.op == ast::Op::Plus) && !numeric(types.of(*e.children[0]))) {
    sink.error("T023", e.span, std::string("unary minus needs a number, not ") + TypeInference::name(types.of(*e.children[0])), "");
  }
  if (e.kind == ExprKind::If) {
    for (std::size_t i = 0; i + 1 < e.children.size(); i += 2) {
      if (!boolean(types.of(*e.children[i])))
        sink.error("T023", e.children[i]->span, std::string("the condition of an if-expression must be Boolean, not ") +
                   TypeInference::name(types.of(*e.children[i])), "write a relation such as x > 0");
    }
  }
  if (e.kind != ExprKind::Binary) return;
  if (auto left = shapes.of(*e.children[0]), right = shapes.of(*e.children[1]); left && right) {
    if (std::string problem = operandSizeProblem(e.op, *left, *right); !problem.empty())
      sink.error("T027", e.span, problem, "array operators need operands of matching sizes (MLS 10.6)");
  }
  Kind a = types.of(*e.children[0]), b = types.of(*e.children[1]);
  switch (e.op) {
    case ast::Op::And: case ast::Op::Or:
      if (!boolean(a) || !boolean(b))
        sink.error("T023", e.span, std::string("'and'/'or' need Boolean operands, not ") + TypeInference::name(boolean(a) ? b : a),
                   "compare numbers with a relation first, e.g. x > 0");
      return;
    case ast::Op::Less: case ast::Op::LessEq: case ast::Op::Greater: case ast::Op::GreaterEq: case ast::Op::Equal:
    case ast::Op::NotEqual:
      if (a != Kind::Unknown && b != Kind::Unknown && !TypeInference::compatible(a, b) && !TypeInference::compatible(b, a))
        sink.error("T023", e.span, std::string("cannot compare ") + TypeInference::name(a) + " with " + TypeInference::name(b), "");
      return;
    case ast::Op::Add:
      if (a == Kind::String && b == Kind::String) return;
      [[fallthrough]];
    default:
      if (!numeric(a) || !numeric(b))
        sink.error("T023", e.span, std::string("arithmetic needs numbers, not ") + TypeInference::name(numeric(a) ? b : a),
                   "Boolean and String values cannot be used in arithmetic (MLS 3.4)");
  }
}

// Names of the non-parameter variables an expression uses (time included).
// Names an expression uses whose variability is above `limit` (time counts as continuous).
void referencesAbove(const Expr& e, ast::Variability limit, const std::unordered_map<std::string, ast::Variability>& variability,
                     std::vector<std::string>& out) {
  if (e.kind == ExprKind::Ref) {
    const std::string& name = e.path[0].name;
    auto it = variability.find(name);
    // Variability order: Constant < Parameter < Discrete < Continuous (the enum runs the other way).
    auto rank = [](ast::Variability v) { return v == ast::Variability::Constant ? 0 : v == ast::Variability::Parameter ? 1 : 2; };
    if (name == "time" || (it != variability.end() && rank(it->second) > rank(limit))) out.push_back(name);
  }
  for (const auto& c : e.children) {
    if (c) referencesAbove(*c, limit, variability, out);
  }
  for (const auto& row : e.rows) {
    for (const auto& c : row) referencesAbove(*c, limit, variability, out);
  }
  for (const auto& a : e.namedArgs) referencesAbove(*a.value, limit, variability, out);
}

void checkBindings(const FlatModel& model, const TypeInference& types, const ShapeInference& shapes, DiagnosticSink& sink) {
  std::unordered_map<std::string, ast::Variability> variability;
  for (const Variable& v : model.variables) variability[v.name] = v.variability;
  for (const Variable& v : model.variables) {
    if (!v.binding) continue;
    checkOperands(*v.binding, types, shapes, sink);
    Span at = v.binding->span.valid() ? v.binding->span : v.span;
    if (auto shape = shapes.of(*v.binding); shape && *shape != v.dimensions) {
      sink.error("T012", at, "'" + v.name + "' has size " + shapeText(v.dimensions) + " but its declaration equation has size " + shapeText(*shape),
                 "a declaration equation must have the dimensions of its variable (MLS 10.6)");
    }
    if (v.variability == ast::Variability::Parameter || v.variability == ast::Variability::Constant) {
      std::vector<std::string> used;
      referencesAbove(*v.binding, v.variability, variability, used);
      if (!used.empty()) {
        bool constant = v.variability == ast::Variability::Constant;
        auto it = variability.find(used[0]);
        bool usesParameter = it != variability.end() && it->second == ast::Variability::Parameter;
        sink.error("T022", at, std::string(constant ? "constant" : "parameter") + " '" + v.name + "' depends on '" + used[0] +
                   (usesParameter ? "', a parameter" : "', which changes during simulation"),
                   constant ? "a constant's value may use only constants (MLS 3.8)"
                            : "a parameter's value may use only parameters and constants (MLS 3.8)");
      }
    }
  }
  for (const Variable& v : model.variables) {
    for (const Attribute& a : v.attributes) {
      if (a.each || v.dimensions.empty()) continue;
      if (auto shape = shapes.of(*a.value); shape && !shape->empty() && *shape != v.dimensions) {
        sink.error("T012", a.value->span.valid() ? a.value->span : v.span,
                   "attribute '" + a.name + "' of '" + v.name + "' has size " + shapeText(*shape) + " but the variable has size " + shapeText(v.dimensions),
                   "give one value per element, or write 'each " + a.name + " = ...'");
      }
    }
  }
  checkBindingTypes(model, types, sink);
  checkParameterCycles(model, sink);
}

void collectReferences(const Expr& e, std::vector<const Expr*>& out) {
  if (e.kind == ExprKind::Ref) out.push_back(&e);
  for (const auto& c : e.children) {
    if (c) collectReferences(*c, out);
  }
  for (const auto& row : e.rows) {
    for (const auto& c : row) collectReferences(*c, out);
  }
  for (const auto& a : e.namedArgs) collectReferences(*a.value, out);
}

// Parameter and constant bindings are evaluated in dependency order before simulation, so they
// must not depend on themselves (I002, as for structural values). Subscripted references are left
// out: the elements of one array may depend on each other without a cycle.
void checkParameterCycles(const FlatModel& model, DiagnosticSink& sink) {
  std::map<std::string, const Variable*> parameters;
  for (const Variable& v : model.variables) {
    if (v.binding && (v.variability == ast::Variability::Parameter || v.variability == ast::Variability::Constant)) parameters[v.name] = &v;
  }
  std::map<std::string, std::vector<std::string>> uses;
  for (const auto& [name, v] : parameters) {
    std::vector<const Expr*> references;
    collectReferences(*v->binding, references);
    for (const Expr* ref : references) {
      if (ref->path.size() == 1 && ref->path[0].subscripts.empty() && parameters.count(ref->path[0].name)) uses[name].push_back(ref->path[0].name);
    }
  }
  enum class Mark { New, Open, Done };
  std::map<std::string, Mark> marks;
  std::vector<std::string> stack;
  std::function<void(const std::string&)> visit = [&](const std::string& name) {
    marks[name] = Mark::Open;
    stack.push_back(name);
    for (const std::string& next : uses[name]) {
      if (marks[next] == Mark::Open) {
        std::string chain;
        for (auto it = std::find(stack.begin(), stack.end(), next); it != stack.end(); ++it) chain += *it + " -> ";
        const Variable& start = *parameters.at(next);
        sink.error("I002", start.binding->span.valid() ? start.binding->span : start.span,
                   "the value of '" + next + "' depends on itself: " + chain + next, "break the cycle of declaration equations");
      } else if (marks[next] == Mark::New) {
        visit(next);
      }
    }
    stack.pop_back();
    marks[name] = Mark::Done;
  };
  for (const auto& [name, v] : parameters) {
    if (marks[name] == Mark::New) visit(name);
  }
}

void checkBindingTypes(const FlatModel& model, const TypeInference& types, DiagnosticSink& sink) {
  for (const Variable& v : model.variables) {
    Kind target = TypeInference::kindOfType(v.typeName);
    if (v.binding && !TypeInference::compatible(target, types.of(*v.binding))) {
      sink.error("T020", v.binding->span.valid() ? v.binding->span : v.span,
                 "'" + v.name + "' is " + TypeInference::name(target) + " but is given a value of type " +
                     TypeInference::name(types.of(*v.binding)),
                 "give it a value of its own type (MLS 10.6.13 allows Integer where Real is expected, not the reverse)");
    }
    for (const Attribute& a : v.attributes) {
      Kind expected = a.name == "fixed" ? Kind::Boolean
                    : a.name == "unit" || a.name == "displayUnit" || a.name == "quantity" ? Kind::String
                    : a.name == "stateSelect" ? Kind::Enumeration : target;
      Kind actual = types.of(*a.value);
      if (!TypeInference::compatible(expected, actual)) {
        sink.error("T020", a.value->span.valid() ? a.value->span : v.span,
                   "attribute '" + a.name + "' of '" + v.name + "' must be " + TypeInference::name(expected) + ", not " +
                       TypeInference::name(actual), "");
      }
    }
  }
}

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

ModelCounts checkModel(const FlatModel& model, DiagnosticSink& sink) {
  ModelCounts counts;
  std::set<std::string> derivatives;
  collectDerivatives(model.equations, derivatives);
  std::unordered_map<std::string, long long> sizes;
  for (const Variable& v : model.variables) {
    long long n = v.scalarCount();
    sizes[v.name] = n;
    counts.variables += n;
    if (v.variability == ast::Variability::Parameter) counts.parameters += n;
    else if (v.variability == ast::Variability::Constant) counts.constants += n;
    else if (v.causality == ast::Causality::Input && !v.binding) counts.topLevelInputs += n;  // a bound input is a variable
    else counts.unknowns += n;
    if (v.flow && v.inTopLevelConnector) counts.topLevelFlows += n;
    if (derivatives.count(v.name)) counts.stateCandidates += n;
  }
  ShapeInference shapes(model);
  TypeInference types(model);
  checkBindings(model, types, shapes, sink);
  EquationCounter counter(model, shapes, types, sink);
  counts.equations = counter.count(model.equations, false);
  counts.initialEquations = counter.count(model.initialEquations, true);
  // An algorithm section is one equation per scalar of the variables it assigns (MLS 11.1.2).
  auto assignedScalars = [&](const Algorithm& algorithm) {
    std::set<std::string> assigned;
    collectAssigned(algorithm.statements, assigned);
    long long scalars = 0;
    for (const std::string& name : assigned) scalars += sizes.count(name) ? sizes[name] : 1;
    return scalars;
  };
  for (const auto& algorithm : model.algorithms) counts.algorithmOutputs += assignedScalars(algorithm);
  for (const auto& algorithm : model.initialAlgorithms) counts.initialEquations += assignedScalars(algorithm);
  // Bindings of non-parameters are equations too (MLS 4.4.3).
  for (const Variable& v : model.variables) {
    if (v.binding && v.variability != ast::Variability::Parameter && v.variability != ast::Variability::Constant)
      counts.equations += v.scalarCount();
  }
  return counts;
}

}  // namespace vmt::flat
