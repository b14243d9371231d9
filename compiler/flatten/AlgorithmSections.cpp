// See AlgorithmSections.h.
#include "flatten/AlgorithmSections.h"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include "ast/ArrayIndices.h"
#include "ast/Printer.h"

namespace vmt::flatten {

using ast::Expr;
using ast::ExprKind;
using ast::ExprPtr;
using ast::Statement;
using ast::StatementKind;

namespace {

struct Unsupported {
  Span span;
  std::string message;
};

using ast::integerLiteral;

ExprPtr reference(const std::string& name, const Span& span) { return ast::flatRef(name, {}, span); }

ExprPtr call(const std::string& function, std::vector<ExprPtr> arguments, const Span& span) {
  auto c = std::make_shared<Expr>();
  c->kind = ExprKind::Call;
  c->path = {ast::RefPart{function, {}}};
  c->children = std::move(arguments);
  c->span = span;
  return c;
}

bool isRelation(const Expr& e) {
  return e.kind == ExprKind::Binary && (e.op == ast::Op::Less || e.op == ast::Op::LessEq || e.op == ast::Op::Greater || e.op == ast::Op::GreaterEq);
}

// Whether `e` is a Boolean expression by its form (relations, logic, literals).
bool isBoolean(const Expr& e) {
  if (e.kind == ExprKind::Boolean || isRelation(e)) return true;
  if (e.kind == ExprKind::Binary) return e.op == ast::Op::And || e.op == ast::Op::Or || e.op == ast::Op::Equal || e.op == ast::Op::NotEqual;
  return e.kind == ExprKind::Unary && e.op == ast::Op::Not;
}

// Operators that only a model can evaluate (MLS 3.7.4, 3.7.5): the body gets their values as inputs.
bool isModelOperator(const std::string& name) {
  static const std::set<std::string> names = {"der", "pre", "edge", "change", "initial", "terminal", "sample", "delay", flat::kStartValue};
  return names.count(name) != 0;
}

// pre(v) and $start(v): a value of v other than its current one, known before the section runs.
bool isEarlierValue(const Expr& e) {
  return e.kind == ExprKind::Call && e.path.size() == 1 && (e.path[0].name == "pre" || e.path[0].name == flat::kStartValue);
}

// Calls `visit` for every reference an expression reads (not the variable of a pre() or $start()).
void forEachRead(const Expr& e, const std::function<void(const Expr&)>& visit) {
  if (isEarlierValue(e)) return;
  if (e.kind == ExprKind::Ref) visit(e);
  for (const auto& part : e.path) {
    for (const auto& s : part.subscripts) forEachRead(*s, visit);
  }
  for (const auto& c : e.children) {
    if (c) forEachRead(*c, visit);
  }
  for (const auto& row : e.rows) {
    for (const auto& c : row) forEachRead(*c, visit);
  }
  for (const auto& a : e.namedArgs) forEachRead(*a.value, visit);
}

// The subscripts of an assigned variable are read, the variable itself is not.
void forEachTargetRead(const Expr& target, const std::function<void(const Expr&)>& visit) {
  for (const auto& c : target.children) {
    if (c) forEachTargetRead(*c, visit);
  }
  for (const auto& part : target.path) {
    for (const auto& s : part.subscripts) forEachRead(*s, visit);
  }
}

// With `targets`, the assigned references too.
void forEachRead(const std::vector<Statement>& list, const std::function<void(const Expr&)>& visit, bool targets = false) {
  for (const Statement& st : list) {
    if (st.lhs && targets) forEachRead(*st.lhs, visit);
    else if (st.lhs) forEachTargetRead(*st.lhs, visit);
    for (const auto* e : {&st.rhs, &st.call}) {
      if (*e) forEachRead(**e, visit);
    }
    for (const auto& it : st.iterators) forEachRead(*it.range, visit);
    forEachRead(st.body, visit, targets);
    for (const auto& b : st.branches) {
      if (b.condition) forEachRead(*b.condition, visit);
      forEachRead(b.body, visit, targets);
    }
  }
}

// The variables a statement (list) assigns, in the order of their first assignment. MLS 11.1.2:
// an assigned array element makes the whole array an output.
void collectAssigned(const std::vector<Statement>& list, std::vector<std::string>& out);

void collectAssigned(const Statement& st, std::vector<std::string>& out) {
  if (st.kind == StatementKind::Assign) {
    std::vector<const Expr*> targets;
    if (st.lhs->kind == ExprKind::Tuple) {
      for (const auto& c : st.lhs->children) {
        if (c) targets.push_back(c.get());
      }
    } else {
      targets.push_back(st.lhs.get());
    }
    for (const Expr* target : targets) {
      const std::string& name = target->path[0].name;
      if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
    }
  }
  collectAssigned(st.body, out);
  for (const auto& b : st.branches) collectAssigned(b.body, out);
}

void collectAssigned(const std::vector<Statement>& list, std::vector<std::string>& out) {
  for (const Statement& st : list) collectAssigned(st, out);
}

bool assigns(const std::vector<std::string>& assigned, const std::string& name) {
  return std::find(assigned.begin(), assigned.end(), name) != assigned.end();
}

bool isCallStatement(const Statement& st, const char* name) {
  return st.kind == StatementKind::Call && st.call->path.size() == 1 && st.call->path[0].name == name;
}

// What an output starts from (MLS 11.1.2): by its variability (start, or pre() for a discrete
// one); pre() in a when-statement, whose outputs are discrete; its start value in an initial
// algorithm, where pre(v) is v's start value.
enum class StartFrom { Variability, Pre, Start };

// The value an assigned variable (or element, `element`) starts the section from.
ExprPtr startValue(const flat::Variable& v, const ExprPtr& element, StartFrom from) {
  const bool fromPre = from == StartFrom::Variability ? v.typeName != "Real" || v.variability == ast::Variability::Discrete
                                                      : from == StartFrom::Pre;
  return call(fromPre ? "pre" : flat::kStartValue, {element}, element->span);
}

// Every element of a variable as a reference with literal subscripts (the variable itself if scalar).
std::vector<ExprPtr> elementsOf(const flat::Variable& v) {
  std::vector<ExprPtr> elements;
  ast::forEachIndex(v.dimensions, [&](const std::vector<long long>& index) {
    std::vector<ExprPtr> subscripts;
    for (long long i : index) subscripts.push_back(integerLiteral(i, v.span));
    elements.push_back(ast::flatRef(v.name, std::move(subscripts), v.span));
  });
  return elements;
}

// Reads: the reads of a variable (not under pre() or $start(), not assignment targets);
// Everywhere: an iterator, also in subscripts of targets and under pre().
enum class Replace { Reads, Everywhere };

// `e` with the variable `name` replaced by `value` and integer arithmetic of literals folded (so
// that a subscript i + 1 becomes a literal once i is one).
ExprPtr replace(const ExprPtr& e, const std::string& name, const ExprPtr& value, Replace where) {
  if (where == Replace::Reads && isEarlierValue(*e)) return e;
  if (e->kind == ExprKind::Ref && e->path.size() == 1 && e->path[0].name == name) return value;
  auto copy = std::make_shared<Expr>(*e);
  for (auto& part : copy->path) {
    for (auto& s : part.subscripts) s = replace(s, name, value, where);
  }
  for (auto& c : copy->children) {
    if (c) c = replace(c, name, value, where);
  }
  for (auto& row : copy->rows) {
    for (auto& c : row) c = replace(c, name, value, where);
  }
  for (auto& a : copy->namedArgs) a.value = replace(a.value, name, value, where);
  const auto literal = [](const ExprPtr& c) { return c && c->kind == ExprKind::Integer; };
  if (copy->kind == ExprKind::Unary && copy->op == ast::Op::Neg && literal(copy->children[0]))
    return integerLiteral(-copy->children[0]->intValue, e->span);
  if (copy->kind == ExprKind::Binary && literal(copy->children[0]) && literal(copy->children[1])) {
    const long long a = copy->children[0]->intValue, b = copy->children[1]->intValue;
    if (copy->op == ast::Op::Add) return integerLiteral(a + b, e->span);
    if (copy->op == ast::Op::Sub) return integerLiteral(a - b, e->span);
    if (copy->op == ast::Op::Mul) return integerLiteral(a * b, e->span);
  }
  return copy;
}

void replace(Statement& st, const std::string& name, const ExprPtr& value, Replace where) {
  if (st.lhs && where == Replace::Everywhere) st.lhs = replace(st.lhs, name, value, where);
  for (auto* e : {&st.rhs, &st.call}) {
    if (*e) *e = replace(*e, name, value, where);
  }
  for (auto& it : st.iterators) it.range = replace(it.range, name, value, where);
  // An inner for-statement with an iterator of this name hides it.
  const bool hidden = std::any_of(st.iterators.begin(), st.iterators.end(), [&](const ast::ForIterator& it) { return it.name == name; });
  if (!hidden) {
    for (Statement& s : st.body) replace(s, name, value, where);
  }
  for (auto& b : st.branches) {
    if (b.condition) b.condition = replace(b.condition, name, value, where);
    for (Statement& s : b.body) replace(s, name, value, where);
  }
}

// The values of a literal range (a:b, a:s:b) or array of Integer literals.
std::optional<std::vector<long long>> literalRange(const Expr& range) {
  const bool literals = std::all_of(range.children.begin(), range.children.end(), [](const ExprPtr& c) { return c->kind == ExprKind::Integer; });
  if (!literals) return std::nullopt;
  std::vector<long long> values;
  if (range.kind == ExprKind::Array && range.iterators.empty()) {
    for (const auto& c : range.children) values.push_back(c->intValue);
    return values;
  }
  if (range.kind != ExprKind::Range) return std::nullopt;
  const long long start = range.children.front()->intValue, stop = range.children.back()->intValue;
  const long long step = range.children.size() == 3 ? range.children[1]->intValue : 1;
  if (step == 0) return std::nullopt;
  for (long long v = start; step > 0 ? v <= stop : v >= stop; v += step) values.push_back(v);
  return values;
}

// Whether a subscript of a reference in `body`, assigned ones included, reads `name`.
bool subscriptsMention(const std::vector<Statement>& body, const std::string& name) {
  bool found = false;
  forEachRead(body, [&](const Expr& ref) {
    for (const auto& part : ref.path) {
      for (const auto& s : part.subscripts) {
        forEachRead(*s, [&](const Expr& inner) { found = found || inner.path[0].name == name; });
      }
    }
  }, true);
  return found;
}

bool containsBreak(const std::vector<Statement>& body) {
  return std::any_of(body.begin(), body.end(), [](const Statement& st) {
    return st.kind == StatementKind::Break ||
           (st.kind == StatementKind::If && std::any_of(st.branches.begin(), st.branches.end(), [](const auto& b) { return containsBreak(b.body); }));
  });
}

// A for-statement whose iterator subscripts an array becomes one copy of its body per value, so
// that every element it touches has literal subscripts (the generated functions have scalars only).
void unrollIndexingLoops(std::vector<Statement>& list) {
  std::vector<Statement> out;
  for (Statement& st : list) {
    unrollIndexingLoops(st.body);
    for (auto& b : st.branches) unrollIndexingLoops(b.body);
    const bool indexes = st.kind == StatementKind::For && std::any_of(st.iterators.begin(), st.iterators.end(), [&](const ast::ForIterator& it) {
      return subscriptsMention(st.body, it.name);
    });
    if (!indexes) {
      out.push_back(std::move(st));
      continue;
    }
    if (containsBreak(st.body)) throw Unsupported{st.span, "not supported: break in a for-statement that indexes an array with its iterator"};
    std::vector<Statement> copies = st.body;
    for (auto it = st.iterators.rbegin(); it != st.iterators.rend(); ++it) {
      auto values = literalRange(*it->range);
      if (!values)
        throw Unsupported{it->range->span, "not supported: an array indexed by the iterator of a for-statement whose range is not known "
                                           "before simulation"};
      std::vector<Statement> expanded;
      for (long long v : *values) {
        for (Statement copy : copies) {
          replace(copy, it->name, integerLiteral(v, it->span), Replace::Everywhere);
          expanded.push_back(std::move(copy));
        }
      }
      copies = std::move(expanded);
    }
    out.insert(out.end(), std::make_move_iterator(copies.begin()), std::make_move_iterator(copies.end()));
  }
  list = std::move(out);
}

// One generated function: the statements of (a part of) a section with its outputs renamed y1..yn,
// its for-iterators k1.., and everything it reads from the model as inputs u1.. (all names its own,
// so nothing in the body can collide with them).
class FunctionBuilder {
 public:
  // `outputs`: one reference per assigned scalar (elementsOf).
  FunctionBuilder(const std::unordered_map<std::string, const flat::Variable*>& variables, const std::vector<ExprPtr>& outputs,
                  StartFrom startFrom)
      : variables_(variables), outputs_(outputs), startFrom_(startFrom) {
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      outputNames_[ast::toString(*outputs[k])] = "y" + std::to_string(k + 1);
      assignedVariables_.insert(outputs[k]->path[0].name);
    }
  }

  flat::Function build(const std::string& name, const std::vector<Statement>& statements, const Span& span) {
    std::vector<Statement> body = this->statements(statements);
    flat::Function f;
    f.name = name;
    f.description = "algorithm section";
    f.span = span;
    std::vector<Statement> initialization;
    for (const ExprPtr& element : outputs_) {
      const std::string output = ast::toString(*element);
      const flat::Variable& v = *variables_.at(element->path[0].name);
      flat::Variable y;
      y.name = outputNames_.at(output);
      y.typeName = v.typeName;
      y.causality = ast::Causality::Output;
      y.span = v.span;
      f.outputs.push_back(y);
      if (assigned_.count(output) && !readBeforeAssigned_.count(output)) continue;
      Statement assign;  // MLS 11.1.2: from the value the section starts it from
      assign.kind = StatementKind::Assign;
      assign.span = span;
      assign.lhs = reference(y.name, span);
      assign.rhs = input(startValue(v, element, startFrom_), v.typeName);
      initialization.push_back(std::move(assign));
    }
    f.inputs = inputs_;
    f.algorithms.push_back(std::move(initialization));
    f.algorithms.back().insert(f.algorithms.back().end(), body.begin(), body.end());
    return f;
  }

  // The arguments of the call, in input order (valid after build()).
  const std::vector<ExprPtr>& arguments() const { return arguments_; }

 private:
  const std::string* iterator(const std::string& name) const {
    for (auto it = iterators_.rbegin(); it != iterators_.rend(); ++it) {
      if (it->first == name) return &it->second;
    }
    return nullptr;
  }

  // Whether `e` depends on what the body computes: a for-iterator, or (with `outputs`) an output.
  bool local(const Expr& e, bool outputs = true) const {
    bool found = false;
    forEachRead(e, [&](const Expr& ref) {
      const std::string& name = ref.path[0].name;
      if ((outputs && assignedVariables_.count(name)) || (ref.path.size() == 1 && iterator(name))) found = true;
    });
    return found;
  }

  // The input u<k> that passes `e`, evaluated by the model, to the body.
  ExprPtr input(const ExprPtr& e, const std::string& typeName) {
    const std::string text = ast::toString(*e);
    auto known = inputByText_.find(text);
    if (known == inputByText_.end()) {
      flat::Variable u;
      u.name = "u" + std::to_string(inputs_.size() + 1);
      u.typeName = typeName;
      u.causality = ast::Causality::Input;
      u.span = e->span;
      inputs_.push_back(u);
      arguments_.push_back(e);
      known = inputByText_.emplace(text, u.name).first;
    }
    return reference(known->second, e->span);
  }

  ExprPtr expression(const ExprPtr& e) {
    switch (e->kind) {
      case ExprKind::Ref: {
        const ast::RefPart& part = e->path[0];
        if (e->path.size() == 1 && part.subscripts.empty()) {
          if (const std::string* renamed = iterator(part.name)) return reference(*renamed, e->span);
        }
        if (assignedVariables_.count(part.name)) {
          const std::string element = ast::toString(*e);
          if (!assigned_.count(element)) readBeforeAssigned_.insert(element);
          return reference(output(*e), e->span);
        }
        if (part.name == "time" && part.subscripts.empty()) return input(e, "Real");
        auto found = variables_.find(part.name);
        if (found == variables_.end()) return e;  // a literal
        const flat::Variable& v = *found->second;
        const bool literalElement = part.subscripts.size() == v.dimensions.size() &&
            std::all_of(part.subscripts.begin(), part.subscripts.end(), [](const ExprPtr& s) { return s->kind == ExprKind::Integer; });
        if (!literalElement)
          throw Unsupported{e->span, "not supported: the array '" + ast::toString(*e) +
                            "' in an algorithm section (only its elements, with literal subscripts)"};
        if (v.typeName == "String") throw Unsupported{e->span, "not supported: the String variable '" + v.name + "' in an algorithm section"};
        return input(e, v.typeName);
      }
      case ExprKind::Call: {
        const std::string& name = e->path[0].name;
        if (isModelOperator(name)) {
          // pre(y) of an output is the value before the event, known to the model (MLS 3.7.5).
          const bool dependsOnBody = isEarlierValue(*e) ? std::any_of(e->children.begin(), e->children.end(),
                                                                      [&](const ExprPtr& c) { return local(*c, false); })
                                                        : local(*e);
          if (dependsOnBody)
            throw Unsupported{e->span, "not supported: '" + ast::toString(*e) +
                              "' of a variable the algorithm section assigns, or of a for-iterator"};
          const bool boolean = name != "der" && name != "delay" && !isEarlierValue(*e);
          std::string typeName = "Real";
          if (boolean) typeName = "Boolean";
          else if (isEarlierValue(*e) && !e->children.empty() && e->children[0]->kind == ExprKind::Ref)
            if (auto v = variables_.find(e->children[0]->path[0].name); v != variables_.end()) typeName = v->second->typeName;
          return input(e, typeName);
        }
        if (name == "noEvent" && e->children.size() == 1) {
          // No event: the model evaluates it as it is, or the body (where there are none) does.
          if (!local(*e)) return input(e, isBoolean(*e->children[0]) ? "Boolean" : "Real");
          const bool outer = withoutEvents_;
          withoutEvents_ = true;
          ExprPtr inner = expression(e->children[0]);
          withoutEvents_ = outer;
          return inner;
        }
        if (!e->iterators.empty()) throw Unsupported{e->span, "not supported: a reduction in an algorithm section"};
        break;
      }
      case ExprKind::Binary:
        // Evaluated by the model, so that it has its event (MLS 8.5).
        if (isRelation(*e) && !withoutEvents_ && !local(*e)) return input(e, "Boolean");
        if (isRelation(*e) && !withoutEvents_) {
          if (ExprPtr value = modelValue(e)) return input(value, "Boolean");
        }
        break;
      case ExprKind::Array:
        if (!e->iterators.empty()) throw Unsupported{e->span, "not supported: an array constructor with iterators in an algorithm section"};
        break;
      default: break;
    }
    auto copy = std::make_shared<Expr>(*e);
    for (auto& c : copy->children) {
      if (c) c = expression(c);
    }
    for (auto& row : copy->rows) {
      for (auto& c : row) c = expression(c);
    }
    for (auto& a : copy->namedArgs) a.value = expression(a.value);
    return copy;
  }

  ExprPtr target(const ExprPtr& lhs) {
    if (lhs->kind == ExprKind::Tuple) {
      auto tuple = std::make_shared<Expr>(*lhs);
      for (auto& c : tuple->children) {
        if (c) c = target(c);
      }
      return tuple;
    }
    assigned_.insert(ast::toString(*lhs));
    return reference(output(*lhs), lhs->span);
  }

  // Relations on outputs get their events too where the output's value there is an expression of
  // the model: after an unconditional assignment at the top of the body (y := 2 * x; if y > 1
  // then ... is the relation 2 * x > 1), until a nested statement may assign it again.
  struct ScopedNesting {
    explicit ScopedNesting(int& depth) : depth_(depth) { ++depth_; }
    ~ScopedNesting() { --depth_; }
    int& depth_;
  };

  void remember(const Expr& lhs, const ExprPtr& rhs) {
    if (lhs.kind == ExprKind::Tuple) {
      for (const auto& c : lhs.children) {
        if (c) known_.erase(c->path[0].name);
      }
      return;
    }
    const std::string& name = lhs.path[0].name;
    ExprPtr value = lhs.path[0].subscripts.empty() && nesting_ == 0 ? modelValue(rhs) : nullptr;
    if (value) known_[name] = value;
    else known_.erase(name);
  }

  void forgetAssignedIn(const std::vector<Statement>& body) {
    std::vector<std::string> assigned;
    collectAssigned(body, assigned);
    for (const std::string& name : assigned) known_.erase(name);
  }

  // `e` with the outputs of known value replaced by it, if that leaves nothing the body computes.
  ExprPtr modelValue(const ExprPtr& e) const {
    ExprPtr value = e;
    for (const auto& [name, known] : known_) value = replace(value, name, known, Replace::Reads);
    return local(*value) ? nullptr : value;
  }

  // The output that is the element `ref` of an assigned variable.
  const std::string& output(const Expr& ref) const {
    auto found = outputNames_.find(ast::toString(ref));
    if (found == outputNames_.end())
      throw Unsupported{ref.span, "not supported: '" + ast::toString(ref) + "' of an array that the algorithm section assigns (only its "
                                  "elements, with subscripts known before simulation: literals or for-iterators over literal ranges)"};
    return found->second;
  }

  std::vector<Statement> statements(const std::vector<Statement>& list) {
    std::vector<Statement> out;
    for (const Statement& st : list) out.push_back(statement(st));
    return out;
  }

  // Definite assignment (for the initialization) follows the control flow: a variable assigned
  // in every branch of an if-statement with an else is assigned after it; one assigned in a loop
  // body is not (the body may not run).
  Statement statement(const Statement& st) {
    Statement out = st;
    switch (st.kind) {
      case StatementKind::Assign:
        out.rhs = expression(st.rhs);
        remember(*st.lhs, st.rhs);
        out.lhs = target(st.lhs);
        break;
      case StatementKind::If: {
        for (auto& branch : out.branches) {
          if (branch.condition) branch.condition = expression(branch.condition);
        }
        const std::set<std::string> before = assigned_;
        std::optional<std::set<std::string>> everyBranch;
        for (auto& branch : out.branches) {
          assigned_ = before;
          ScopedNesting nested(nesting_);
          branch.body = statements(branch.body);
          if (!everyBranch) {
            everyBranch = assigned_;
          } else {
            std::set<std::string> both;
            std::set_intersection(everyBranch->begin(), everyBranch->end(), assigned_.begin(), assigned_.end(), std::inserter(both, both.end()));
            everyBranch = std::move(both);
          }
        }
        assigned_ = out.branches.back().condition ? before : *everyBranch;
        break;
      }
      case StatementKind::For: {
        const std::set<std::string> before = assigned_;
        const std::size_t scope = iterators_.size();
        for (auto& it : out.iterators) {
          it.range = expression(it.range);
          iterators_.emplace_back(it.name, "k" + std::to_string(++iteratorCount_));
          it.name = iterators_.back().second;
        }
        forgetAssignedIn(st.body);  // a later iteration reads what an earlier one assigned
        ScopedNesting nested(nesting_);
        out.body = statements(st.body);
        iterators_.resize(scope);
        assigned_ = before;
        break;
      }
      case StatementKind::While: {
        const std::set<std::string> before = assigned_;
        forgetAssignedIn(st.branches[0].body);
        out.branches[0].condition = expression(st.branches[0].condition);
        ScopedNesting nested(nesting_);
        out.branches[0].body = statements(st.branches[0].body);
        assigned_ = before;
        break;
      }
      case StatementKind::Break: break;
      case StatementKind::Call:
        throw Unsupported{st.span, "not supported: the call statement '" + ast::toString(*st.call) +
                          "' here in an algorithm section (assert() only at the top level of the section, terminate() only at the "
                          "top level of a when-statement)"};
      case StatementKind::When: case StatementKind::Return:  // rejected by flatten (F019, F020)
        throw Unsupported{st.span, "not supported: this statement in an algorithm section"};
    }
    return out;
  }

  const std::unordered_map<std::string, const flat::Variable*>& variables_;
  const std::vector<ExprPtr>& outputs_;
  const StartFrom startFrom_;
  std::map<std::string, std::string> outputNames_;  // assigned element as printed -> its output
  std::set<std::string> assignedVariables_;
  std::vector<std::pair<std::string, std::string>> iterators_;  // in scope: name as written, name in the body
  int iteratorCount_ = 0;
  std::map<std::string, std::string> inputByText_;
  std::vector<flat::Variable> inputs_;
  std::vector<ExprPtr> arguments_;
  int nesting_ = 0;                           // if-, for- and while-statements around the statement
  bool withoutEvents_ = false;                // inside noEvent()
  std::map<std::string, ExprPtr> known_;      // scalar outputs whose value here is this model expression
  std::set<std::string> assigned_;            // elements assigned on every path so far
  std::set<std::string> readBeforeAssigned_;  // elements read where they may not be assigned yet
};

class SectionLowering {
 public:
  explicit SectionLowering(flat::FlatModel& model) : model_(model) {
    for (const flat::Variable& v : model.variables) variables_[v.name] = &v;
  }

  // The equations of `section`; its functions go to the model.
  std::vector<ast::Equation> lower(const flat::Algorithm& section, const std::string& name, bool initial) {
    // One part for the statements outside when-statements (part 0), one per when-statement.
    std::vector<Statement> statements = section.statements;
    unrollIndexingLoops(statements);
    std::vector<std::size_t> partOf;
    std::size_t parts = 1;
    for (const Statement& st : statements) partOf.push_back(st.kind == StatementKind::When ? parts++ : 0);
    // What each statement assigns, once: reads are rewritten below, assignments never.
    std::vector<std::vector<std::string>> assignedBy(statements.size()), assigned(parts);
    std::vector<std::string> all;
    for (std::size_t i = 0; i < statements.size(); ++i) {
      collectAssigned(statements[i], assignedBy[i]);
      collectAssigned(statements[i], assigned[partOf[i]]);
      collectAssigned(statements[i], all);
    }
    requireDisjointParts(statements, partOf, assigned);
    readStartValuesAcrossParts(statements, partOf, assignedBy, initial);
    std::vector<Statement> continuous;
    std::vector<ast::Equation> equations;
    for (std::size_t i = 0; i < statements.size(); ++i) {
      const Statement& st = statements[i];
      if (st.kind == StatementKind::When)
        equations.push_back(whenEquation(st, assigned[partOf[i]], name + "$when" + std::to_string(partOf[i])));
      else if (isCallStatement(st, "assert")) equations.push_back(liftedCall(st, all));
      else continuous.push_back(st);
    }
    if (!assigned[0].empty()) {  // statements that assign nothing compute nothing
      const std::vector<ExprPtr> outputs = elements(assigned[0]);
      FunctionBuilder builder(variables_, outputs, initial ? StartFrom::Start : StartFrom::Variability);
      model_.functions.push_back(builder.build(name, continuous, section.span));
      equations.push_back(assignment(outputs, name, builder.arguments(), section.span));
    }
    return equations;
  }

 private:
  // A top-level assert() of the section as an equation: exact when it reads nothing the section
  // computes (it then sees the same values wherever it stands).
  ast::Equation liftedCall(const Statement& st, const std::vector<std::string>& assigned) {
    forEachRead(*st.call, [&](const Expr& ref) {
      if (assigns(assigned, ref.path[0].name))
        throw Unsupported{st.span, "not supported: an assert() in an algorithm section that reads '" + ref.path[0].name +
                          "', which the section assigns"};
    });
    ast::Equation eq;
    eq.kind = ast::EquationKind::Call;
    eq.span = st.span;
    eq.call = st.call;
    return eq;
  }

  // Each part becomes equations of its own, so no two may assign one variable.
  static void requireDisjointParts(const std::vector<Statement>& statements, const std::vector<std::size_t>& partOf,
                                   const std::vector<std::vector<std::string>>& assignedByPart) {
    for (std::size_t p = 0; p < assignedByPart.size(); ++p) {
      for (std::size_t q = p + 1; q < assignedByPart.size(); ++q) {
        for (const std::string& name : assignedByPart[q]) {
          if (std::find(assignedByPart[p].begin(), assignedByPart[p].end(), name) == assignedByPart[p].end()) continue;
          const auto first = std::find(partOf.begin(), partOf.end(), q) - partOf.begin();
          throw Unsupported{statements[static_cast<std::size_t>(first)].span,
                            "not supported: this when-statement assigns '" + name +
                                "', which another part of its algorithm section assigns too (give each when-statement the variables of its own)"};
        }
      }
    }
  }

  // A statement that reads a variable which only a later statement of another part assigns reads
  // the value the section started it from (MLS 11.1.2): its start value, pre(v) if it is
  // discrete (every variable of a when-statement is). Computed apart, the part would read the value
  // the other part computes, so such reads become that starting value. A variable that the other
  // part also assigns before the read has a value in between, which the parts cannot give: U001.
  void readStartValuesAcrossParts(std::vector<Statement>& statements, const std::vector<std::size_t>& partOf,
                                  const std::vector<std::vector<std::string>>& assignedBy, bool initial) const {
    for (std::size_t i = 0; i < statements.size(); ++i) {
      std::map<std::string, bool> startValues;  // read before another part assigns it: whether a when-statement does
      const std::vector<Statement> reading{statements[i]};
      for (std::size_t j = i + 1; j < statements.size(); ++j) {
        if (partOf[j] == partOf[i]) continue;
        forEachRead(reading, [&](const Expr& ref) {
          const std::string& name = ref.path[0].name;
          if (!assigns(assignedBy[j], name)) return;
          for (std::size_t k = 0; k < i; ++k) {
            if (partOf[k] == partOf[j] && assigns(assignedBy[k], name))
              throw Unsupported{ref.span, "not supported: '" + name + "' is read here between the statements at lines " +
                                std::to_string(statements[k].span.begin.line) + " and " + std::to_string(statements[j].span.begin.line) +
                                " that assign it (a when-statement and the statements around it are computed separately)"};
          }
          startValues[name] = partOf[j] != 0;
        });
      }
      for (const auto& [name, byWhen] : startValues) {
        const flat::Variable& v = *variables_.at(name);
        if (!v.dimensions.empty())
          throw Unsupported{statements[i].span, "not supported: this statement reads the array '" + name +
                            "' before another part of its algorithm section assigns it"};
        replace(statements[i], name, startValue(v, reference(name, v.span), initial ? StartFrom::Start : byWhen ? StartFrom::Pre : StartFrom::Variability),
                Replace::Reads);
      }
    }
  }

  // Every element of the variables `names`, in order.
  std::vector<ExprPtr> elements(const std::vector<std::string>& names) const {
    std::vector<ExprPtr> all;
    for (const std::string& name : names) {
      std::vector<ExprPtr> of = elementsOf(*variables_.at(name));
      all.insert(all.end(), of.begin(), of.end());
    }
    return all;
  }

  static ast::Equation assignment(const std::vector<ExprPtr>& targets, const std::string& function, const std::vector<ExprPtr>& arguments,
                                  const Span& span) {
    ast::Equation eq;
    eq.kind = ast::EquationKind::Simple;
    eq.span = span;
    if (targets.size() == 1) {
      eq.lhs = targets[0];
    } else {
      auto tuple = std::make_shared<Expr>();
      tuple->kind = ExprKind::Tuple;
      tuple->span = span;
      tuple->children = targets;
      eq.lhs = tuple;
    }
    eq.rhs = call(function, arguments, span);
    return eq;
  }

  // Every branch computes all the variables the statement assigns, from their pre() values.
  ast::Equation whenEquation(const Statement& st, const std::vector<std::string>& assigned, const std::string& name) {
    const std::vector<ExprPtr> targets = elements(assigned);
    ast::Equation eq;
    eq.kind = ast::EquationKind::When;
    eq.span = st.span;
    for (std::size_t b = 0; b < st.branches.size(); ++b) {
      const auto& source = st.branches[b];
      ast::Equation::Branch branch;
      branch.condition = source.condition;
      branch.span = source.span;
      std::vector<Statement> body;
      std::vector<ast::Equation> terminations;
      for (const Statement& s : source.body) {
        if (!isCallStatement(s, "terminate")) {
          body.push_back(s);
          continue;
        }
        ast::Equation terminate;
        terminate.kind = ast::EquationKind::Call;
        terminate.span = s.span;
        terminate.call = s.call;
        terminations.push_back(std::move(terminate));
      }
      if (!targets.empty()) {
        const std::string function = name + "$branch" + std::to_string(b + 1);
        FunctionBuilder builder(variables_, targets, StartFrom::Pre);
        model_.functions.push_back(builder.build(function, body, source.condition->span));
        branch.body.push_back(assignment(targets, function, builder.arguments(), source.condition->span));
      }
      branch.body.insert(branch.body.end(), terminations.begin(), terminations.end());
      eq.branches.push_back(std::move(branch));
    }
    return eq;
  }

  flat::FlatModel& model_;
  std::unordered_map<std::string, const flat::Variable*> variables_;
};

}  // namespace

void algorithmsAsEquations(flat::FlatModel& model) {
  SectionLowering lowering(model);
  auto convert = [&](std::vector<flat::Algorithm>& sections, std::vector<ast::Equation>& into, bool initial) {
    std::vector<flat::Algorithm> unsupported;
    for (std::size_t n = 0; n < sections.size(); ++n) {
      try {
        std::vector<ast::Equation> equations = lowering.lower(sections[n], model.name + (initial ? "$initialAlgorithm" : "$algorithm") + std::to_string(n + 1), initial);
        into.insert(into.end(), equations.begin(), equations.end());
      } catch (const Unsupported& u) {
        sections[n].unsupported = u.message;
        sections[n].unsupportedAt = u.span.valid() ? u.span : sections[n].span;
        unsupported.push_back(std::move(sections[n]));
      }
    }
    sections = std::move(unsupported);
  };
  convert(model.algorithms, model.equations, false);
  convert(model.initialAlgorithms, model.initialEquations, true);
}

}  // namespace vmt::flatten
