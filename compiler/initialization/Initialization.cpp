#include "initialization/Initialization.h"

#include <algorithm>
#include <set>

#include "match/Matching.h"

namespace vmt::initialization {

namespace {

using dae::NodeId;
using symbolic::Node;
using symbolic::Op;

class Analysis {
 public:
  Analysis(dae::Dae& dae, const alias::AliasResult& aliases, const index_reduce::IndexReduction& reduced, Initialization& result,
           DiagnosticSink& sink)
      : d_(dae), aliases_(aliases), r_(reduced), result_(result), sink_(sink) {}

  bool run() {
    known_.assign(r_.nodes.size(), 0);
    for (const dae::Equation& eq : d_.equations) {
      if (eq.inWhen && eq.assigned >= 0) {
        int u = r_.node(static_cast<std::uint32_t>(eq.assigned), 0);
        if (u >= 0) known_[static_cast<std::size_t>(u)] = 1;
      }
    }
    collect();
    if (sink_.hasErrors()) return false;
    match();
    return !sink_.hasErrors();
  }

 private:
  std::string location(const Span& span) const { return "line " + std::to_string(span.begin.line); }

  // Step 1: the initial equations, then v = start for every fixed continuous variable.
  void collect() {
    for (const dae::Equation& eq : d_.initialEquations) add(InitialCondition::Kind::InitialEquation, eq.residual, eq.span, eq.text);
    for (std::uint32_t v = 0; v < d_.variables.size(); ++v) {
      const dae::Variable& var = d_.variables[v];
      if (!var.fixed || var.start == dae::kNoNode || !aliases_.kept(v)) continue;
      int u = r_.node(v, 0);
      if (u < 0 || known_[static_cast<std::size_t>(u)]) continue;  // discrete: its start is its value before the first event
      add(InitialCondition::Kind::FixedStart, d_.graph.sub(d_.graph.variable(v), var.start), var.span,
          var.name + " = " + d_.toString(d_.startValue(var.start)) + " (fixed start value)");
      result_.conditions.back().variable = d_.graph.variable(v);
      result_.conditions.back().start = var.start;
    }
    aliasedFixedStarts();
  }

  // A fixed start of a variable that alias elimination removed, other than the one its
  // representative took: equal when compiled (else A001), but `-p b.start=...` may change it, so
  // it is checked when the simulation starts, like a redundant fixed start.
  void aliasedFixedStarts() {
    for (std::uint32_t v = 0; v < d_.variables.size(); ++v) {
      const dae::Variable& var = d_.variables[v];
      const std::uint32_t kept = aliases_.representative[v];
      if (!var.fixed || var.start == dae::kNoNode || aliases_.kept(v) || aliases_.value[v] != dae::kNoNode || !aliases_.kept(kept)) continue;
      const NodeId start = aliases_.negated[v] ? d_.graph.neg(var.start) : var.start;
      if (start == d_.variables[kept].start) continue;
      InitialCondition c{InitialCondition::Kind::FixedStart, d_.graph.sub(d_.graph.variable(kept), start), var.span,
                         var.name + " = " + d_.toString(d_.startValue(var.start)) + " (fixed start value of an alias of " + d_.variables[kept].name + ")"};
      c.variable = aliases_.negated[v] ? d_.graph.neg(d_.graph.variable(kept)) : d_.graph.variable(kept);
      c.start = var.start;
      result_.leftOut.push_back(std::move(c));
    }
  }

  void add(InitialCondition::Kind kind, NodeId residual, const Span& span, const std::string& text) {
    InitialCondition c{kind, residual, span, text};
    // state = value with value free of variables and time: a start value in all but name.
    const Node& n = d_.graph.node(residual);
    // v - value, or v alone (v - 0 simplified)
    const bool difference = n.op == Op::Sub;
    const Node& lhs = difference ? d_.graph.node(n.args[0]) : n;
    const NodeId value = difference ? n.args[1] : d_.graph.constant(0);
    const bool constant = d_.graph.isParametric(value);
    const int u = lhs.op == Op::Variable ? r_.node(lhs.index, lhs.order) : -1;
    if (constant && u >= 0 && r_.isState[static_cast<std::size_t>(u)]) {
      c.state = u;
      c.value = value;
    }
    std::vector<int> row;
    d_.graph.variables(residual, [&](std::uint32_t v, std::uint32_t order) {
      int u = r_.node(v, order);
      if (u >= 0) {
        if (!known_[static_cast<std::size_t>(u)]) row.push_back(u);
        return;
      }
      sink_.error("S031", span, "the initial condition " + text + " uses " + d_.variableName(v, order) + ", which the equations do not contain",
                  "initial conditions can use the variables of the model and the derivatives its equations contain");
    });
    std::sort(row.begin(), row.end());
    rows_.push_back(std::move(row));
    result_.conditions.push_back(std::move(c));
  }

  // Steps 2-4.
  void match() {
    match::BipartiteGraph graph;
    graph.unknownCount = static_cast<int>(r_.nodes.size());
    std::vector<int> systemEquations;
    for (std::size_t e = 0; e < r_.equations.size(); ++e) {
      const auto& eq = r_.equations[e];
      if (d_.equations[static_cast<std::size_t>(eq.source)].inWhen) continue;
      std::vector<int> row;
      for (int u : eq.incidence) {
        if (!known_[static_cast<std::size_t>(u)]) row.push_back(u);
      }
      systemEquations.push_back(graph.equationCount());
      graph.adjacency.push_back(std::move(row));
    }
    const int firstCondition = graph.equationCount();
    for (auto& row : rows_) graph.adjacency.push_back(row);

    match::Matching matching;
    matching.unknownOfEquation.assign(static_cast<std::size_t>(graph.equationCount()), match::kUnmatched);
    matching.equationOfUnknown.assign(static_cast<std::size_t>(graph.unknownCount), match::kUnmatched);
    match::SearchMarks marks;
    // As in the simulation, the equations first determine everything but the states; the
    // conditions' augmenting paths may then move them onto states.
    std::vector<char> nonStates(r_.nodes.size());
    for (std::size_t u = 0; u < r_.nodes.size(); ++u) nonStates[u] = !r_.isState[u];
    for (int e : systemEquations) match::augment(graph, matching, e, nonStates, marks);
    std::vector<char> redundant(rows_.size(), 0);
    for (std::size_t c = 0; c < rows_.size(); ++c) {
      if (match::augment(graph, matching, firstCondition + static_cast<int>(c), {}, marks)) continue;
      std::vector<int> involved;
      for (int e : marks.visitedEquations) {
        if (e >= firstCondition) involved.push_back(e - firstCondition);
      }
      overdetermined(c, involved);
      redundant[c] = 1;
    }
    // Redundant fixed start values (warned about) leave the system.
    std::size_t kept = 0;
    for (std::size_t c = 0; c < rows_.size(); ++c) {
      if (redundant[c]) {
        result_.leftOut.push_back(std::move(result_.conditions[c]));
        continue;
      }
      if (kept != c) result_.conditions[kept] = std::move(result_.conditions[c]);
      ++kept;
    }
    result_.conditions.resize(kept);
    // Step 4: states nothing else determines keep their start values.
    for (std::size_t u = 0; u < r_.nodes.size(); ++u) {
      if (!r_.isState[u] || matching.equationOfUnknown[u] != match::kUnmatched || known_[u]) continue;
      const auto& node = r_.nodes[u];
      const dae::Variable& var = d_.variables[node.variable];
      NodeId start = node.order == 0 && var.start != dae::kNoNode ? var.start : d_.graph.constant(0);
      InitialCondition c{InitialCondition::Kind::StateStart, d_.graph.sub(d_.graph.variable(node.variable, node.order), start), var.span,
                         d_.variableName(node.variable, node.order) + " = " + d_.toString(d_.startValue(start)) + " (start value)"};
      if (d_.graph.isParametric(start)) {
        c.state = static_cast<int>(u);
        c.value = start;
      }
      result_.conditions.push_back(std::move(c));
      ++result_.defaultedStates;
    }
    // The solver's consistent initialization keeps every state at its value: enough when each
    // condition fixes a different state to a known value.
    std::vector<char> fixedState(r_.nodes.size(), 0);
    for (const auto& c : result_.conditions) {
      if (c.state < 0 || fixedState[static_cast<std::size_t>(c.state)]) result_.startValuesOnly = false;
      else fixedState[static_cast<std::size_t>(c.state)] = 1;
    }
  }

  // `involved`: the other initial conditions the failed augmenting search reached, i.e. those
  // that together with the equations already determine the variables of condition c.
  void overdetermined(std::size_t c, const std::vector<int>& involved) {
    const InitialCondition& condition = result_.conditions[c];
    std::string others;
    for (int k : involved) {
      if (k == static_cast<int>(c)) continue;
      const InitialCondition& other = result_.conditions[static_cast<std::size_t>(k)];
      others += (others.empty() ? "" : ", ") + other.text + " at " + location(other.span);
    }
    const std::string message = "the initial condition " + condition.text + " over-determines the initialization: the equations" +
                                (others.empty() ? "" : " and the other initial conditions") + " already determine what it involves";
    const std::string help = others.empty() ? "remove it; the model's equations fix these variables at the start"
                                            : "remove it or one of: " + others;
    // A fixed start value that the others already imply is common (fixed = true on every state of
    // a drive train) and usually consistent: it is left out with a warning. An initial equation
    // the user wrote is an error.
    if (condition.kind == InitialCondition::Kind::FixedStart)
      sink_.warning("S030", condition.span, message + "; it is left out, and checked when the simulation starts", help);
    else
      sink_.error("S030", condition.span, message, help);
  }

  dae::Dae& d_;
  const alias::AliasResult& aliases_;
  const index_reduce::IndexReduction& r_;
  Initialization& result_;
  DiagnosticSink& sink_;
  std::vector<char> known_;            // per node: discrete, its start value holds at the start
  std::vector<std::vector<int>> rows_;  // per condition: the unknown nodes it contains, sorted
};

}  // namespace

bool analyzeInitialization(dae::Dae& dae, const alias::AliasResult& aliases, const index_reduce::IndexReduction& reduced,
                           Initialization& result, DiagnosticSink& sink) {
  return Analysis(dae, aliases, reduced, result, sink).run();
}

}  // namespace vmt::initialization
