// See FunctionDerivatives.h.
#include "differentiate/FunctionDerivatives.h"

#include <functional>
#include <map>
#include <set>

#include "ast/Printer.h"
#include "symbolic/ExpressionGraph.h"

namespace vmt::differentiate {

namespace {

using ast::Expr;
using ast::ExprKind;
using ast::ExprPtr;
using symbolic::NodeId;
using symbolic::Op;

struct NotDifferentiable {
  std::string reason;
};

ExprPtr literal(double value, const Span& span) {
  auto e = std::make_shared<Expr>();
  e->kind = ExprKind::Real;
  e->realValue = value;
  e->text = ast::formatReal(value);
  e->span = span;
  return e;
}

ExprPtr reference(const std::string& name, const Span& span) {
  auto e = std::make_shared<Expr>();
  e->kind = ExprKind::Ref;
  e->path.push_back({name, {}});
  e->span = span;
  return e;
}

ExprPtr node(ExprKind kind, ast::Op op, std::vector<ExprPtr> children, const Span& span) {
  auto e = std::make_shared<Expr>();
  e->kind = kind;
  e->op = op;
  e->children = std::move(children);
  e->span = span;
  return e;
}

// One function's differentiation. The expressions of the body go through a graph of their own,
// whose variables are the function's variables (index = position in names_), so that d(e) comes
// from the symbolic core's rules (chain rule through calls included) and back.
class BodyDifferentiator {
 public:
  BodyDifferentiator(const flat::Function& f, const std::map<std::string, const flat::Function*>& functions)
      : f_(f), functions_(functions) {}

  flat::Function run() {
    if (f_.external) throw NotDifferentiable{"it is an external function"};
    if (f_.outputs.size() != 1) throw NotDifferentiable{"it has " + std::to_string(f_.outputs.size()) + " outputs"};
    if (f_.outputs[0].typeName != "Real") throw NotDifferentiable{"its output is not Real"};
    for (const auto* list : {&f_.inputs, &f_.outputs, &f_.locals}) {
      for (const flat::Variable& v : *list) declare(v.name, v.typeName, v);
    }
    flat::Function d;
    d.name = f_.name + "$der";
    d.description = "derivative of " + f_.name + " (generated from its algorithm)";
    d.span = f_.span;
    d.inputs = f_.inputs;
    for (const flat::Variable& v : f_.inputs) {
      if (v.typeName == "Real") d.inputs.push_back(companion(v, nullptr));
    }
    for (flat::Variable& v : d.inputs) v.binding = nullptr;  // called with every argument
    d.outputs.push_back(companion(f_.outputs[0], f_.outputs[0].binding));
    d.locals = f_.locals;
    flat::Variable output = f_.outputs[0];
    output.isProtected = true;
    output.causality = ast::Causality::None;
    d.locals.push_back(output);
    for (const flat::Variable& v : f_.locals) {
      if (v.typeName == "Real") d.locals.push_back(companion(v, v.binding));
    }
    for (const auto& algorithm : f_.algorithms) d.algorithms.push_back(statements(algorithm));
    return d;
  }

 private:
  void declare(const std::string& name, const std::string& type, const flat::Variable& v) {
    if (!v.dimensions.empty() || !v.dimensionExpressions.empty()) throw NotDifferentiable{"'" + name + "' is an array"};
    if (type != "Real" && type != "Integer" && type != "Boolean") throw NotDifferentiable{"'" + name + "' is a " + type};
    index_[name] = static_cast<std::uint32_t>(names_.size());
    names_.push_back(name);
    real_.push_back(type == "Real");
  }

  // der_v, unique among the function's names.
  std::string derivativeName(const std::string& name) {
    if (auto it = derivativeNames_.find(name); it != derivativeNames_.end()) return it->second;
    std::string candidate = "der_" + name;
    while (index_.count(candidate) || taken_.count(candidate)) candidate += "_";
    taken_.insert(candidate);
    return derivativeNames_[name] = candidate;
  }

  flat::Variable companion(const flat::Variable& v, const ExprPtr& binding) {
    flat::Variable d = v;
    d.name = derivativeName(v.name);
    d.binding = binding ? derivative(*binding) : nullptr;
    d.description = "derivative of " + v.name;
    return d;
  }

  NodeId toGraph(const Expr& e) {
    switch (e.kind) {
      case ExprKind::Real: return graph_.constant(e.realValue);
      case ExprKind::Integer: return graph_.constant(static_cast<double>(e.intValue));
      case ExprKind::Boolean: return graph_.constant(e.boolValue ? 1 : 0);
      case ExprKind::Ref:
        if (e.path.size() == 1 && e.path[0].subscripts.empty()) {
          if (auto it = index_.find(e.path[0].name); it != index_.end()) return graph_.variable(it->second);
        }
        break;
      case ExprKind::Unary: {
        const NodeId a = toGraph(*e.children[0]);
        if (e.op == ast::Op::Neg) return graph_.neg(a);
        if (e.op == ast::Op::Not) return graph_.logicalNot(a);
        return a;
      }
      case ExprKind::Binary: {
        const NodeId a = toGraph(*e.children[0]), b = toGraph(*e.children[1]);
        switch (e.op) {
          case ast::Op::Add: case ast::Op::ElemAdd: return graph_.add(a, b);
          case ast::Op::Sub: case ast::Op::ElemSub: return graph_.sub(a, b);
          case ast::Op::Mul: case ast::Op::ElemMul: return graph_.mul(a, b);
          case ast::Op::Div: case ast::Op::ElemDiv: return graph_.div(a, b);
          case ast::Op::Pow: case ast::Op::ElemPow: return graph_.pow(a, b);
          case ast::Op::Less: return graph_.relation(Op::Less, a, b);
          case ast::Op::LessEq: return graph_.relation(Op::LessEq, a, b);
          case ast::Op::Greater: return graph_.relation(Op::Greater, a, b);
          case ast::Op::GreaterEq: return graph_.relation(Op::GreaterEq, a, b);
          case ast::Op::Equal: return graph_.relation(Op::Equal, a, b);
          case ast::Op::NotEqual: return graph_.relation(Op::NotEqual, a, b);
          case ast::Op::And: return graph_.logical(Op::And, a, b);
          case ast::Op::Or: return graph_.logical(Op::Or, a, b);
          default: break;
        }
        break;
      }
      case ExprKind::If: {
        NodeId result = toGraph(*e.children.back());
        for (std::size_t i = e.children.size() - 1; i >= 2; i -= 2) result = graph_.ifThenElse(toGraph(*e.children[i - 2]), toGraph(*e.children[i - 1]), result);
        return result;
      }
      case ExprKind::Call: {
        if (!e.namedArgs.empty() || !e.iterators.empty() || e.path.size() != 1) break;
        std::vector<NodeId> args;
        for (const auto& c : e.children) args.push_back(toGraph(*c));
        const std::string& name = e.path[0].name;
        if (auto it = functions_.find(name); it != functions_.end()) return graph_.call(userFunction(*it->second), std::move(args));
        const std::uint32_t builtin = symbolic::builtinByName(name);
        if (builtin < symbolic::BuiltinCount) return graph_.call(builtin, std::move(args));
        break;
      }
      default: break;
    }
    throw NotDifferentiable{"it contains " + ast::toString(e)};
  }

  // The callee in this graph, with its derivative (if it has one) registered.
  std::uint32_t userFunction(const flat::Function& callee) {
    const std::uint32_t id = graph_.userFunction(callee.name);
    if (!callee.noDerivative.empty()) graph_.setNoDerivativeReason(id, callee.noDerivative);
    if (!callee.derivative.empty()) {
      std::vector<bool> differentiated;
      for (const flat::Variable& input : callee.inputs) differentiated.push_back(input.typeName == "Real");
      graph_.setDerivative(id, graph_.userFunction(callee.derivative), std::move(differentiated));
    }
    return id;
  }

  ExprPtr fromGraph(NodeId id, const Span& span) {
    const symbolic::Node& n = graph_.node(id);
    auto child = [&](std::size_t k) { return fromGraph(n.args[k], span); };
    auto binary = [&](ast::Op op) { return node(ExprKind::Binary, op, {child(0), child(1)}, span); };
    switch (n.op) {
      case Op::Constant: return n.value < 0 ? node(ExprKind::Unary, ast::Op::Neg, {literal(-n.value, span)}, span) : literal(n.value, span);
      case Op::Variable: return reference(n.order == 0 ? names_[n.index] : derivativeName(names_[n.index]), span);
      case Op::Add: return binary(ast::Op::Add);
      case Op::Sub: return binary(ast::Op::Sub);
      case Op::Mul: return binary(ast::Op::Mul);
      case Op::Div: return binary(ast::Op::Div);
      case Op::Pow: return binary(ast::Op::Pow);
      case Op::Neg: return node(ExprKind::Unary, ast::Op::Neg, {child(0)}, span);
      case Op::Not: return node(ExprKind::Unary, ast::Op::Not, {child(0)}, span);
      case Op::Less: return binary(ast::Op::Less);
      case Op::LessEq: return binary(ast::Op::LessEq);
      case Op::Greater: return binary(ast::Op::Greater);
      case Op::GreaterEq: return binary(ast::Op::GreaterEq);
      case Op::Equal: return binary(ast::Op::Equal);
      case Op::NotEqual: return binary(ast::Op::NotEqual);
      case Op::And: return binary(ast::Op::And);
      case Op::Or: return binary(ast::Op::Or);
      case Op::If: return node(ExprKind::If, ast::Op::None, {child(0), child(1), child(2)}, span);
      case Op::Call: {
        auto e = std::make_shared<Expr>();
        e->kind = ExprKind::Call;
        e->span = span;
        e->path.push_back({graph_.functionName(n.index), {}});
        for (std::size_t k = 0; k < n.args.size(); ++k) e->children.push_back(child(k));
        return e;
      }
      default: break;
    }
    throw NotDifferentiable{"its derivative needs " + graph_.toString(id, [](std::uint32_t, std::uint32_t) { return std::string("x"); },
                                                                   [](std::uint32_t) { return std::string("p"); })};
  }

  ExprPtr derivative(const Expr& e) {
    try {
      // Integer and Boolean variables are piecewise constant: their derivatives vanish (and
      // simplify away) before the result goes back to statements.
      const NodeId d = graph_.substitute(graph_.timeDerivative(toGraph(e)), [&](std::uint32_t v, std::uint32_t order) {
        return order == 1 && !real_[v] ? graph_.constant(0) : symbolic::ExpressionGraph::kKeepVariable;
      });
      return fromGraph(d, e.span);
    } catch (const symbolic::DifferentiationError& error) {
      throw NotDifferentiable{error.message};
    }
  }

  bool dependsOnReal(const Expr& e) const {
    if (e.kind == ExprKind::Ref && e.path.size() == 1) {
      auto it = index_.find(e.path[0].name);
      if (it != index_.end() && real_[it->second]) return true;
    }
    for (const auto& c : e.children) {
      if (c && dependsOnReal(*c)) return true;
    }
    return false;
  }

  std::vector<ast::Statement> statements(const std::vector<ast::Statement>& list) {
    std::vector<ast::Statement> out;
    for (const ast::Statement& s : list) {
      ast::Statement copy = s;
      switch (s.kind) {
        case ast::StatementKind::Assign: {
          if (s.lhs->kind != ExprKind::Ref || s.lhs->path.size() != 1 || !s.lhs->path[0].subscripts.empty() || !index_.count(s.lhs->path[0].name))
            throw NotDifferentiable{"it assigns to " + ast::toString(*s.lhs)};
          const std::uint32_t v = index_.at(s.lhs->path[0].name);
          if (real_[v]) {
            ast::Statement d = s;
            d.lhs = reference(derivativeName(names_[v]), s.lhs->span);
            d.rhs = derivative(*s.rhs);
            out.push_back(std::move(d));
          }
          break;
        }
        case ast::StatementKind::If:
        case ast::StatementKind::While:
          for (auto& branch : copy.branches) branch.body = statements(branch.body);
          break;
        case ast::StatementKind::For:
          for (const ast::ForIterator& it : s.iterators) {
            if (dependsOnReal(*it.range)) throw NotDifferentiable{"the range of its for-loop over '" + it.name + "' depends on Real variables"};
            if (index_.count(it.name)) throw NotDifferentiable{"its for-loop variable '" + it.name + "' hides another variable"};
            index_[it.name] = static_cast<std::uint32_t>(names_.size());
            names_.push_back(it.name);
            real_.push_back(false);
          }
          copy.body = statements(s.body);
          break;
        case ast::StatementKind::Return:
        case ast::StatementKind::Break:
        case ast::StatementKind::Call:
          break;
        case ast::StatementKind::When:
          throw NotDifferentiable{"it contains a when-statement"};
      }
      out.push_back(std::move(copy));
    }
    return out;
  }

  const flat::Function& f_;
  const std::map<std::string, const flat::Function*>& functions_;
  symbolic::ExpressionGraph graph_;
  std::map<std::string, std::uint32_t> index_;
  std::vector<std::string> names_;
  std::vector<char> real_;
  std::map<std::string, std::string> derivativeNames_;
  std::set<std::string> taken_;
};

// The user functions that `statements` call (directly).
void callees(const std::vector<ast::Statement>& statements, const std::map<std::string, std::size_t>& byName, std::set<std::size_t>& out);

void callees(const Expr& e, const std::map<std::string, std::size_t>& byName, std::set<std::size_t>& out) {
  if (e.kind == ExprKind::Call && e.path.size() == 1) {
    if (auto it = byName.find(e.path[0].name); it != byName.end()) out.insert(it->second);
  }
  for (const auto& c : e.children) {
    if (c) callees(*c, byName, out);
  }
}

void callees(const std::vector<ast::Statement>& statements, const std::map<std::string, std::size_t>& byName, std::set<std::size_t>& out) {
  for (const ast::Statement& s : statements) {
    for (const ExprPtr& e : {s.lhs, s.rhs, s.call}) {
      if (e) callees(*e, byName, out);
    }
    for (const auto& it : s.iterators) callees(*it.range, byName, out);
    callees(s.body, byName, out);
    for (const auto& branch : s.branches) {
      if (branch.condition) callees(*branch.condition, byName, out);
      callees(branch.body, byName, out);
    }
  }
}

}  // namespace

void addFunctionDerivatives(flat::FlatModel& model) {
  // Callees before callers (depth first over the call graph), so that a caller's derivative can
  // call its callees' derivatives; a function on a cycle has none.
  std::map<std::string, std::size_t> byName;
  for (std::size_t i = 0; i < model.functions.size(); ++i) byName[model.functions[i].name] = i;
  std::vector<int> state(model.functions.size(), 0);
  std::vector<std::size_t> order;
  std::set<std::size_t> recursive;
  std::function<void(std::size_t)> visit = [&](std::size_t i) {
    if (state[i] == 2) return;
    if (state[i] == 1) {
      recursive.insert(i);
      return;
    }
    state[i] = 1;
    std::set<std::size_t> called;
    for (const auto& algorithm : model.functions[i].algorithms) callees(algorithm, byName, called);
    for (std::size_t c : called) visit(c);
    state[i] = 2;
    order.push_back(i);
  };
  for (std::size_t i = 0; i < model.functions.size(); ++i) visit(i);

  // Each round differentiates the newest functions: the originals, then their derivatives, ...
  // The new functions join model.functions after each round, so that the pointers of `functions`
  // stay valid within it (a caller sees the `derivative` its callees got earlier in the round).
  std::vector<std::size_t> round = order;
  for (int depth = 0; depth < kDepth && !round.empty(); ++depth) {
    std::map<std::string, const flat::Function*> functions;
    for (const flat::Function& f : model.functions) functions[f.name] = &f;
    std::vector<flat::Function> created;
    std::vector<std::size_t> next;
    for (std::size_t i : round) {
      if (!model.functions[i].derivative.empty()) continue;
      if (recursive.count(i)) {
        model.functions[i].noDerivative = "it calls itself";
        continue;
      }
      try {
        flat::Function derivative = BodyDifferentiator(model.functions[i], functions).run();
        if (byName.count(derivative.name)) throw NotDifferentiable{"a function named " + derivative.name + " exists"};
        model.functions[i].derivative = derivative.name;
        const std::size_t index = model.functions.size() + created.size();
        byName[derivative.name] = index;
        next.push_back(index);
        created.push_back(std::move(derivative));
      } catch (const NotDifferentiable& reason) {
        model.functions[i].noDerivative = reason.reason;
      }
    }
    for (flat::Function& f : created) model.functions.push_back(std::move(f));
    round = std::move(next);
  }
}

}  // namespace vmt::differentiate
