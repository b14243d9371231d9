#include "alias/Alias.h"

#include <algorithm>
#include <functional>
#include <span>
#include <set>

namespace vmt::alias {

using dae::kNoNode;
using dae::NodeId;
using symbolic::Node;
using symbolic::Op;

namespace {

struct Pattern {
  enum class Kind { None, Alias, Value } kind = Kind::None;
  std::uint32_t a = 0, b = 0;
  bool negated = false;  // a = -b
  NodeId value = kNoNode;  // a = value
};

bool isVariable(const symbolic::ExpressionGraph& g, NodeId id, std::uint32_t& index) {
  const Node& n = g.node(id);
  if (n.op != Op::Variable || n.order != 0) return false;
  index = n.index;
  return true;
}

bool hasVariables(const symbolic::ExpressionGraph& g, NodeId id) {
  bool any = false;
  g.variables(id, [&](std::uint32_t, std::uint32_t) { any = true; });
  const Node& n = g.node(id);
  return any || n.op == Op::Time || n.op == Op::Call;  // calls may be discrete (pre, sample): keep
}

Pattern match(symbolic::ExpressionGraph& g, NodeId residual) {
  Pattern p;
  const Node& n = g.node(residual);
  std::uint32_t a = 0, b = 0;
  if (n.op == Op::Sub || n.op == Op::Add) {
    NodeId left = n.args[0], right = n.args[1];
    bool leftNeg = g.node(left).op == Op::Neg;
    if (leftNeg) left = g.node(left).args[0];
    if (isVariable(g, left, a) && isVariable(g, right, b) && a != b) {
      p.kind = Pattern::Kind::Alias;
      p.a = a;
      p.b = b;
      // a - b, a + b, -a - b, -a + b(normalised to b - a)
      p.negated = (n.op == Op::Add) != leftNeg;
      return p;
    }
    if (!leftNeg && n.op == Op::Sub) {
      if (isVariable(g, left, a) && !hasVariables(g, right)) {
        p.kind = Pattern::Kind::Value;
        p.a = a;
        p.value = right;
        return p;
      }
      if (isVariable(g, right, a) && !hasVariables(g, left)) {
        p.kind = Pattern::Kind::Value;
        p.a = a;
        p.value = left;
        return p;
      }
    }
  }
  if (isVariable(g, residual, a)) {
    p.kind = Pattern::Kind::Value;
    p.a = a;
    p.value = g.constant(0);
  }
  return p;
}

class AliasSets {
 public:
  explicit AliasSets(std::size_t n) : parent_(n), sign_(n, false), value_(n, kNoNode) {
    for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::uint32_t>(i);
  }

  // Root of v and whether v = -root.
  std::pair<std::uint32_t, bool> find(std::uint32_t v) {
    bool negated = false;
    std::uint32_t r = v;
    while (parent_[r] != r) {
      negated ^= sign_[r];
      r = parent_[r];
    }
    // Path compression keeping signs.
    std::uint32_t x = v;
    bool xs = negated;
    while (parent_[x] != x) {
      std::uint32_t next = parent_[x];
      bool nextSign = xs ^ sign_[x];
      parent_[x] = r;
      sign_[x] = xs;
      x = next;
      xs = nextSign;
    }
    return {r, negated};
  }

  // a = (negated ? -b : b); false when a and b are already in one set (the equation is kept).
  bool unite(std::uint32_t a, std::uint32_t b, bool negated) {
    auto [ra, sa] = find(a);
    auto [rb, sb] = find(b);
    if (ra == rb) return false;
    if (value_[ra] != kNoNode && value_[rb] != kNoNode) return false;
    // a = sa*ra, b = sb*rb, a = n*b  ->  ra = sa*n*sb*rb
    parent_[ra] = rb;
    sign_[ra] = sa ^ negated ^ sb;
    if (value_[ra] != kNoNode) pendingValues_.push_back({rb, ra});
    return true;
  }

  NodeId& valueOfRoot(std::uint32_t root) { return value_[root]; }
  std::vector<std::pair<std::uint32_t, std::uint32_t>>& pendingValues() { return pendingValues_; }

 private:
  std::vector<std::uint32_t> parent_;
  std::vector<bool> sign_;
  std::vector<NodeId> value_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pendingValues_;  // (new root, old root with a value)
};

std::string location(const Span& span) { return std::to_string(span.begin.line) + ":" + std::to_string(span.begin.column); }

}  // namespace

AliasResult eliminateAliases(dae::Dae& dae, DiagnosticSink& sink) {
  auto& g = dae.graph;
  std::size_t n = dae.variables.size();
  AliasResult result;
  result.removedEquation.assign(dae.equations.size(), false);
  result.definedBy.assign(n, -1);
  for (const dae::Equation& eq : dae.equations) result.originalResidual.push_back(eq.residual);
  AliasSets sets(n);

  std::vector<bool> differentiated(n, false);
  for (const dae::Equation& eq : dae.equations) {
    g.variables(eq.residual, [&](std::uint32_t v, std::uint32_t order) {
      if (order > 0) differentiated[v] = true;
    });
  }

  for (std::size_t i = 0; i < dae.equations.size(); ++i) {
    const dae::Equation& eq = dae.equations[i];
    if (eq.inWhen) continue;
    Pattern p = match(g, eq.residual);
    if (p.kind == Pattern::Kind::None) continue;
    // Discrete variables change at events: leave them to the event logic.
    if (dae.variables[p.a].discrete || (p.kind == Pattern::Kind::Alias && dae.variables[p.b].discrete)) continue;
    if (p.kind == Pattern::Kind::Alias) {
      if (!sets.unite(p.a, p.b, p.negated)) continue;
    } else {
      auto [root, negated] = sets.find(p.a);
      if (sets.valueOfRoot(root) != kNoNode) continue;
      sets.valueOfRoot(root) = negated ? g.neg(p.value) : p.value;
    }
    result.removedEquation[i] = true;
    ++result.removedCount;
    if (result.definedBy[p.a] < 0) result.definedBy[p.a] = static_cast<int>(i);
    if (p.kind == Pattern::Kind::Alias && result.definedBy[p.b] < 0) result.definedBy[p.b] = static_cast<int>(i);
  }
  // A set whose old root had a value gives it to the new root, with the sign between them.
  for (auto [newRoot, oldRoot] : sets.pendingValues()) {
    auto [root, negated] = sets.find(oldRoot);
    NodeId value = sets.valueOfRoot(oldRoot);
    sets.valueOfRoot(oldRoot) = kNoNode;
    if (sets.valueOfRoot(root) == kNoNode) sets.valueOfRoot(root) = negated ? g.neg(value) : value;
  }

  // Choose each set's representative: differentiated first, then stateSelect, then a fixed start,
  // then the shortest (least nested) name, then declaration order.
  // The members of each set, sets in the order of their roots (a counting sort: roots are variables).
  std::vector<std::uint32_t> rootOf(n), firstMember(n + 1, 0), members(n);
  for (std::uint32_t v = 0; v < n; ++v) {
    rootOf[v] = sets.find(v).first;
    ++firstMember[rootOf[v] + 1];
  }
  for (std::size_t r = 0; r < n; ++r) firstMember[r + 1] += firstMember[r];
  std::vector<std::uint32_t> nextSlot(firstMember.begin(), firstMember.end() - 1);
  for (std::uint32_t v = 0; v < n; ++v) members[nextSlot[rootOf[v]]++] = v;
  result.representative.resize(n);
  result.negated.resize(n);
  result.value.assign(n, kNoNode);
  auto rank = [&](std::uint32_t v) {
    const dae::Variable& d = dae.variables[v];
    return std::make_tuple(!differentiated[v], -static_cast<int>(d.stateSelect), !d.fixed,
                           std::count(d.name.begin(), d.name.end(), '.'), d.name.size(), v);
  };
  for (std::uint32_t root = 0; root < n; ++root) {
    const std::span<const std::uint32_t> list(members.data() + firstMember[root], members.data() + firstMember[root + 1]);
    if (list.empty()) continue;
    std::uint32_t best = *std::min_element(list.begin(), list.end(), [&](std::uint32_t x, std::uint32_t y) { return rank(x) < rank(y); });
    bool bestNegated = sets.find(best).second;
    NodeId rootValue = sets.valueOfRoot(root);
    const dae::Variable* fixedStart = nullptr;
    NodeId fixedValue = kNoNode;
    for (std::uint32_t v : list) {
      bool negated = sets.find(v).second != bestNegated;
      result.representative[v] = best;
      result.negated[v] = negated;
      if (rootValue != kNoNode) result.value[v] = sets.find(v).second ? g.neg(rootValue) : rootValue;
      dae::Variable& d = dae.variables[v];
      if (d.fixed && d.start != kNoNode) {
        NodeId start = negated ? g.neg(d.start) : d.start;
        // Start values are parameters x.start bound to the attributes (dae/Lower): compare those.
        const NodeId value = dae.startValue(start), firstValue = fixedStart ? dae.startValue(fixedValue) : kNoNode;
        if (fixedStart && firstValue != value) {
          const Node &x = g.node(firstValue), &y = g.node(value);
          if (x.op == Op::Constant && y.op == Op::Constant) {
            sink.error("A001", d.span, "'" + d.name + "' and '" + fixedStart->name + "' are the same variable (connected or equated) but have different fixed start values (" +
                       dae.toString(value) + " and " + dae.toString(firstValue) + ")",
                       "'" + fixedStart->name + "' is declared at " + location(fixedStart->span) + "; keep fixed = true on one of them only");
          }
        } else if (!fixedStart) {
          fixedStart = &d;
          fixedValue = start;
        }
      }
    }
    // The representative inherits start/fixed/nominal from the set.
    dae::Variable& kept = dae.variables[best];
    if (fixedStart && !kept.fixed) {
      kept.fixed = true;
      kept.start = fixedValue;
    }
    for (std::uint32_t v : list) {
      const dae::Variable& d = dae.variables[v];
      if (kept.start == kNoNode && d.start != kNoNode) kept.start = result.negated[v] ? g.neg(d.start) : d.start;
      if (kept.nominal == kNoNode && d.nominal != kNoNode) kept.nominal = d.nominal;
    }
  }

  // Rewrite every equation in terms of representatives and values.
  auto replace = [&](std::uint32_t v, std::uint32_t order) -> NodeId {
    if (result.value[v] != kNoNode) {
      NodeId x = result.value[v];
      for (std::uint32_t k = 0; k < order; ++k) x = g.timeDerivative(x);
      return x;
    }
    if (result.representative[v] == v) return symbolic::ExpressionGraph::kKeepVariable;
    NodeId rep = g.variable(result.representative[v], order);
    return result.negated[v] ? g.neg(rep) : rep;
  };
  for (std::size_t i = 0; i < dae.equations.size(); ++i) {
    if (!result.removedEquation[i]) dae.equations[i].residual = g.substitute(dae.equations[i].residual, replace);
  }
  for (auto& eq : dae.initialEquations) eq.residual = g.substitute(eq.residual, replace);
  for (auto& assertion : dae.assertions) assertion.condition = g.substitute(assertion.condition, replace);
  // When-equations: what they assign (or reinit) becomes the representative, v = -rep flips the value.
  auto retarget = [&](std::pair<std::uint32_t, NodeId>& target) {
    NodeId value = g.substitute(target.second, replace);
    std::uint32_t v = target.first;
    if (result.value[v] == kNoNode && result.representative[v] != v) {
      target.first = result.representative[v];
      if (result.negated[v]) value = g.neg(value);
    }
    target.second = value;
  };
  for (auto& clause : dae.whenClauses) {
    for (auto& branch : clause.branches) {
      for (NodeId& c : branch.conditions) c = g.substitute(c, replace);
      for (auto& assignment : branch.assignments) retarget(assignment);
      for (auto& reinit : branch.reinits) retarget(reinit);
    }
  }
  for (auto& eq : dae.equations) {
    if (eq.assigned >= 0 && result.value[static_cast<std::size_t>(eq.assigned)] == kNoNode)
      eq.assigned = static_cast<int>(result.representative[static_cast<std::size_t>(eq.assigned)]);
  }
  return result;
}

}  // namespace vmt::alias
