// See AlgorithmSections.h.
#include "flatten/AlgorithmSections.h"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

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

ExprPtr reference(const std::string& name, const Span& span) {
  auto ref = std::make_shared<Expr>();
  ref->kind = ExprKind::Ref;
  ref->path = {ast::RefPart{name, {}}};
  ref->span = span;
  return ref;
}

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

void forEachRead(const std::vector<Statement>& list, const std::function<void(const Expr&)>& visit) {
  for (const Statement& st : list) {
    if (st.lhs) forEachTargetRead(*st.lhs, visit);
    for (const auto* e : {&st.rhs, &st.call}) {
      if (*e) forEachRead(**e, visit);
    }
    for (const auto& it : st.iterators) forEachRead(*it.range, visit);
    forEachRead(st.body, visit);
    for (const auto& b : st.branches) {
      if (b.condition) forEachRead(*b.condition, visit);
      forEachRead(b.body, visit);
    }
  }
}

// The variables a statement list assigns, in the order of their first assignment. MLS 11.1.2: an
// assigned array element makes the whole array an output; arrays are not supported here.
void collectAssigned(const std::vector<Statement>& list, const std::unordered_map<std::string, const flat::Variable*>& variables,
                     std::vector<std::string>& out) {
  for (const Statement& st : list) {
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
        auto found = variables.find(name);
        if (found != variables.end() && !found->second->dimensions.empty())
          throw Unsupported{target->span, "not supported: assigning the array '" + name + "' (or its elements) in an algorithm section"};
        if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
      }
    }
    collectAssigned(st.body, variables, out);
    for (const auto& b : st.branches) collectAssigned(b.body, variables, out);
  }
}

bool isCallStatement(const Statement& st, const char* name) {
  return st.kind == StatementKind::Call && st.call->path.size() == 1 && st.call->path[0].name == name;
}

// What an output starts from (MLS 11.1.2): by its variability (start, or pre() for a discrete
// one); pre() in a when-statement, whose outputs are discrete; its start value in an initial
// algorithm, where pre(v) is v's start value.
enum class StartFrom { Variability, Pre, Start };

// The value an assigned variable starts the section from.
ExprPtr startValue(const flat::Variable& v, StartFrom from) {
  const bool fromPre = from == StartFrom::Variability ? v.typeName != "Real" || v.variability == ast::Variability::Discrete
                                                      : from == StartFrom::Pre;
  return call(fromPre ? "pre" : flat::kStartValue, {reference(v.name, v.span)}, v.span);
}

// `e` with every read of the variable `name` (not those under pre()) replaced by `value`.
ExprPtr replaceReads(const ExprPtr& e, const std::string& name, const ExprPtr& value) {
  if (isEarlierValue(*e)) return e;
  if (e->kind == ExprKind::Ref && e->path[0].name == name) return value;
  auto copy = std::make_shared<Expr>(*e);
  for (auto& part : copy->path) {
    for (auto& s : part.subscripts) s = replaceReads(s, name, value);
  }
  for (auto& c : copy->children) {
    if (c) c = replaceReads(c, name, value);
  }
  for (auto& row : copy->rows) {
    for (auto& c : row) c = replaceReads(c, name, value);
  }
  for (auto& a : copy->namedArgs) a.value = replaceReads(a.value, name, value);
  return copy;
}

void replaceReads(Statement& st, const std::string& name, const ExprPtr& value) {
  for (auto* e : {&st.rhs, &st.call}) {
    if (*e) *e = replaceReads(*e, name, value);
  }
  for (auto& it : st.iterators) it.range = replaceReads(it.range, name, value);
  for (Statement& s : st.body) replaceReads(s, name, value);
  for (auto& b : st.branches) {
    if (b.condition) b.condition = replaceReads(b.condition, name, value);
    for (Statement& s : b.body) replaceReads(s, name, value);
  }
}

// One generated function: the statements of (a part of) a section with its outputs renamed y1..yn,
// its for-iterators k1.., and everything it reads from the model as inputs u1.. (all names its own,
// so nothing in the body can collide with them).
class FunctionBuilder {
 public:
  FunctionBuilder(const std::unordered_map<std::string, const flat::Variable*>& variables, const std::vector<std::string>& outputs,
                  StartFrom startFrom)
      : variables_(variables), outputs_(outputs), startFrom_(startFrom) {
    for (std::size_t k = 0; k < outputs.size(); ++k) outputNames_[outputs[k]] = "y" + std::to_string(k + 1);
  }

  flat::Function build(const std::string& name, const std::vector<Statement>& statements, const Span& span) {
    std::vector<Statement> body = this->statements(statements);
    flat::Function f;
    f.name = name;
    f.description = "algorithm section";
    f.span = span;
    f.inputs = inputs_;
    std::vector<Statement> initialization;
    for (const std::string& output : outputs_) {
      const flat::Variable& v = *variables_.at(output);
      flat::Variable y;
      y.name = outputNames_.at(output);
      y.typeName = v.typeName;
      y.causality = ast::Causality::Output;
      y.span = v.span;
      f.outputs.push_back(y);
      if (assigned_.count(output) && !readBeforeAssigned_.count(output)) continue;
      // MLS 11.1.2: the value the section starts from.
      flat::Variable initial = y;
      initial.name = y.name + "_initial";
      initial.causality = ast::Causality::Input;
      f.inputs.push_back(initial);
      arguments_.push_back(startValue(v, startFrom_));
      Statement assign;
      assign.kind = StatementKind::Assign;
      assign.span = span;
      assign.lhs = reference(y.name, span);
      assign.rhs = reference(initial.name, span);
      initialization.push_back(std::move(assign));
    }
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
      if ((outputs && outputNames_.count(name)) || (ref.path.size() == 1 && iterator(name))) found = true;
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
        if (auto output = outputNames_.find(part.name); output != outputNames_.end()) {
          if (!assigned_.count(part.name)) readBeforeAssigned_.insert(part.name);
          return reference(output->second, e->span);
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
        if (name == "noEvent" && e->children.size() == 1) return expression(e->children[0]);  // a function has no events
        if (!e->iterators.empty()) throw Unsupported{e->span, "not supported: a reduction in an algorithm section"};
        break;
      }
      case ExprKind::Binary:
        if (isRelation(*e) && !local(*e)) return input(e, "Boolean");  // evaluated by the model, so it has its event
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
    const std::string& name = lhs->path[0].name;
    assigned_.insert(name);
    return reference(outputNames_.at(name), lhs->span);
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
        out.body = statements(st.body);
        iterators_.resize(scope);
        assigned_ = before;
        break;
      }
      case StatementKind::While: {
        const std::set<std::string> before = assigned_;
        out.branches[0].condition = expression(st.branches[0].condition);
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
  const std::vector<std::string>& outputs_;
  const StartFrom startFrom_;
  std::map<std::string, std::string> outputNames_;
  std::vector<std::pair<std::string, std::string>> iterators_;  // in scope: name as written, name in the body
  int iteratorCount_ = 0;
  std::map<std::string, std::string> inputByText_;
  std::vector<flat::Variable> inputs_;
  std::vector<ExprPtr> arguments_;
  std::set<std::string> assigned_;            // outputs assigned on every path so far
  std::set<std::string> readBeforeAssigned_;  // outputs read where they may not be assigned yet
};

class SectionLowering {
 public:
  SectionLowering(flat::FlatModel& model) : model_(model) {
    for (const flat::Variable& v : model.variables) variables_[v.name] = &v;
  }

  // The equations of `section`; its functions go to the model.
  std::vector<ast::Equation> lower(const flat::Algorithm& section, const std::string& name, bool initial) {
    // One part for the statements outside when-statements (part 0), one per when-statement.
    std::vector<Statement> statements = section.statements;
    std::vector<std::size_t> partOf;
    std::size_t parts = 1;
    for (const Statement& st : statements) partOf.push_back(st.kind == StatementKind::When ? parts++ : 0);
    std::vector<std::vector<std::string>> assigned(parts);
    for (std::size_t i = 0; i < statements.size(); ++i) collectAssigned({statements[i]}, variables_, assigned[partOf[i]]);
    requireDisjointParts(statements, partOf, assigned);
    readStartValuesAcrossParts(statements, partOf, initial);
    std::vector<Statement> continuous;
    std::vector<ast::Equation> equations;
    for (std::size_t i = 0; i < statements.size(); ++i) {
      const Statement& st = statements[i];
      if (st.kind == StatementKind::When)
        equations.push_back(whenEquation(st, assigned[partOf[i]], name + "$when" + std::to_string(partOf[i])));
      else if (isCallStatement(st, "assert")) equations.push_back(liftedCall(st, statements));
      else continuous.push_back(st);
    }
    if (!continuous.empty()) {
      FunctionBuilder builder(variables_, assigned[0], initial ? StartFrom::Start : StartFrom::Variability);
      model_.functions.push_back(builder.build(name, continuous, section.span));
      equations.push_back(assignment(assigned[0], name, builder.arguments(), section.span));
    }
    return equations;
  }

 private:
  // A top-level assert() of the section as an equation: exact when it reads nothing the section
  // computes (it then sees the same values wherever it stands).
  ast::Equation liftedCall(const Statement& st, const std::vector<Statement>& section) {
    std::vector<std::string> assigned;
    collectAssigned(section, variables_, assigned);
    forEachRead(*st.call, [&](const Expr& ref) {
      if (std::find(assigned.begin(), assigned.end(), ref.path[0].name) != assigned.end())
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
  void readStartValuesAcrossParts(std::vector<Statement>& statements, const std::vector<std::size_t>& partOf, bool initial) const {
    for (std::size_t i = 0; i < statements.size(); ++i) {
      std::map<std::string, bool> startValues;  // read before another part assigns it: whether a when-statement does
      for (std::size_t j = i + 1; j < statements.size(); ++j) {
        if (partOf[j] == partOf[i]) continue;
        std::vector<std::string> later;
        collectAssigned({statements[j]}, variables_, later);
        forEachRead({statements[i]}, [&](const Expr& ref) {
          const std::string& name = ref.path[0].name;
          if (std::find(later.begin(), later.end(), name) == later.end()) return;
          for (std::size_t k = 0; k < i; ++k) {
            std::vector<std::string> earlier;
            if (partOf[k] == partOf[j]) collectAssigned({statements[k]}, variables_, earlier);
            if (std::find(earlier.begin(), earlier.end(), name) != earlier.end())
              throw Unsupported{ref.span, "not supported: '" + name + "' is read here between the statements at lines " +
                                std::to_string(statements[k].span.begin.line) + " and " + std::to_string(statements[j].span.begin.line) +
                                " that assign it (a when-statement and the statements around it are computed separately)"};
          }
          startValues[name] = partOf[j] != 0;
        });
      }
      for (const auto& [name, byWhen] : startValues)
        replaceReads(statements[i], name, startValue(*variables_.at(name), initial ? StartFrom::Start : byWhen ? StartFrom::Pre : StartFrom::Variability));
    }
  }

  static ast::Equation assignment(const std::vector<std::string>& targets, const std::string& function, const std::vector<ExprPtr>& arguments,
                                  const Span& span) {
    ast::Equation eq;
    eq.kind = ast::EquationKind::Simple;
    eq.span = span;
    if (targets.size() == 1) {
      eq.lhs = reference(targets[0], span);
    } else {
      auto tuple = std::make_shared<Expr>();
      tuple->kind = ExprKind::Tuple;
      tuple->span = span;
      for (const std::string& t : targets) tuple->children.push_back(reference(t, span));
      eq.lhs = tuple;
    }
    eq.rhs = call(function, arguments, span);
    return eq;
  }

  // Every branch computes all the variables the statement assigns, from their pre() values.
  ast::Equation whenEquation(const Statement& st, const std::vector<std::string>& targets, const std::string& name) {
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
