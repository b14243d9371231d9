#include "blt/Blt.h"

#include <algorithm>
#include <queue>
#include <set>

#include "match/Matching.h"

namespace vmt::blt {

using index_reduce::IndexReduction;

namespace {

// Tarjan's strongly connected components, iteratively. Successors of an equation are the
// equations that compute the unknowns it uses; components come out dependencies first.
std::vector<std::vector<int>> stronglyConnected(const std::vector<std::vector<int>>& successors) {
  int n = static_cast<int>(successors.size());
  std::vector<int> index(static_cast<std::size_t>(n), -1), low(static_cast<std::size_t>(n), 0);
  std::vector<char> onStack(static_cast<std::size_t>(n), 0);
  std::vector<int> stack;
  std::vector<std::vector<int>> components;
  int counter = 0;
  struct Frame {
    int node;
    std::size_t edge;
  };
  for (int start = 0; start < n; ++start) {
    if (index[static_cast<std::size_t>(start)] >= 0) continue;
    std::vector<Frame> calls{{start, 0}};
    index[static_cast<std::size_t>(start)] = low[static_cast<std::size_t>(start)] = counter++;
    stack.push_back(start);
    onStack[static_cast<std::size_t>(start)] = 1;
    while (!calls.empty()) {
      Frame& f = calls.back();
      const auto& edges = successors[static_cast<std::size_t>(f.node)];
      if (f.edge < edges.size()) {
        int w = edges[f.edge++];
        if (index[static_cast<std::size_t>(w)] < 0) {
          index[static_cast<std::size_t>(w)] = low[static_cast<std::size_t>(w)] = counter++;
          stack.push_back(w);
          onStack[static_cast<std::size_t>(w)] = 1;
          calls.push_back({w, 0});
        } else if (onStack[static_cast<std::size_t>(w)]) {
          low[static_cast<std::size_t>(f.node)] = std::min(low[static_cast<std::size_t>(f.node)], index[static_cast<std::size_t>(w)]);
        }
        continue;
      }
      int v = f.node;
      if (low[static_cast<std::size_t>(v)] == index[static_cast<std::size_t>(v)]) {
        std::vector<int> component;
        int w;
        do {
          w = stack.back();
          stack.pop_back();
          onStack[static_cast<std::size_t>(w)] = 0;
          component.push_back(w);
        } while (w != v);
        std::sort(component.begin(), component.end());
        components.push_back(std::move(component));
      }
      calls.pop_back();
      if (!calls.empty()) {
        int parent = calls.back().node;
        low[static_cast<std::size_t>(parent)] = std::min(low[static_cast<std::size_t>(parent)], low[static_cast<std::size_t>(v)]);
      }
    }
  }
  return components;
}

// The solution of residual = 0 for `node` when the residual is linear in it with a coefficient
// free of it (residual = slope * u + rest -> u = -rest / slope), else kNoNode.
// Whether Variable(v, order) occurs in `id` where the derivative rules see a constant although
// the value depends on it: in a relation or an if-condition, or in a piecewise or
// non-differentiable built-in (floor, sign, mod, ...). There, "linear with a slope free of
// u" does not make `residual = slope * u + residual(u = 0)`.
bool hiddenIn(const symbolic::ExpressionGraph& g, dae::NodeId id, std::uint32_t v, std::uint32_t order, bool hidden) {
  using symbolic::Op;
  const symbolic::Node& n = g.node(id);
  if (n.op == Op::Variable) return hidden && n.index == v && n.order == order;
  const bool relation = n.op == Op::Less || n.op == Op::LessEq || n.op == Op::Greater || n.op == Op::GreaterEq || n.op == Op::Equal ||
                        n.op == Op::NotEqual || n.op == Op::And || n.op == Op::Or || n.op == Op::Not;
  const bool piecewise = n.op == Op::Call && (n.index == symbolic::Sign || n.index == symbolic::Floor || n.index == symbolic::Ceil ||
                                              n.index == symbolic::Integer || n.index == symbolic::Div_ || n.index == symbolic::Mod ||
                                              n.index == symbolic::Rem || n.index == symbolic::Edge || n.index == symbolic::Change);
  // pre(u) is another quantity than u (the value before the event): not a hiding place.
  if (n.op == Op::Call && n.index == symbolic::Pre) return false;
  for (std::size_t k = 0; k < n.args.size(); ++k) {
    const bool condition = n.op == Op::If && k == 0;
    if (hiddenIn(g, n.args[k], v, order, hidden || relation || piecewise || condition)) return true;
  }
  return false;
}

dae::NodeId solveFor(symbolic::ExpressionGraph& g, dae::NodeId residual, const index_reduce::VariableNode& node) {
  if (hiddenIn(g, residual, node.variable, node.order, false)) return dae::kNoNode;
  dae::NodeId slope = g.constant(0);
  try {
    slope = g.partial(residual, node.variable, node.order);
  } catch (const symbolic::DifferentiationError&) {
    return dae::kNoNode;  // through a function without a derivative: left to the solver
  }
  bool freeOfUnknown = true;
  g.variables(slope, [&](std::uint32_t v, std::uint32_t order) {
    if (v == node.variable && order == node.order) freeOfUnknown = false;
  });
  if (!freeOfUnknown || g.isConstant(slope, 0)) return dae::kNoNode;
  dae::NodeId rest = g.substitute(
      residual,
      [&](std::uint32_t v, std::uint32_t order) {
        return v == node.variable && order == node.order ? g.constant(0) : symbolic::ExpressionGraph::kKeepVariable;
      },
      false);
  return g.div(g.neg(rest), slope);
}

// Tearing of an algebraic loop, Cellier's heuristic (Cellier and Kofman, Continuous System
// Simulation, 2006, ch. 7), in steps:
//   1. An equation with exactly one unknown of the loop not yet known, linear in it, is solved for
//      it (an inner assignment); repeat while one exists.
//   2. Otherwise the unknown not yet known that occurs in the most remaining equations becomes a
//      tear unknown (known from then on: the solver iterates on it); back to 1.
//   3. The equations left over are the residuals, as many as there are tear unknowns.
// A loop without any inner assignment stays as it is. Equations of dynamic state sets are never
// solved for one unknown (see index_reduce::StateSet): they stay residuals.
void tear(Block& block, const IndexReduction& reduced, const match::BipartiteGraph& graph, symbolic::ExpressionGraph& g) {
  // Work lists keep it near-linear in the loop's size (a rigid chain of 10^5 masses is one loop):
  // per equation the count of its unknowns not yet known, per unknown the count of the unused
  // equations that contain it; the equations with one open unknown wait in `ready`, the tear
  // candidates in a heap by that count (entries go stale as counts fall, and are skipped).
  std::vector<int> unknowns = block.unknowns;
  std::sort(unknowns.begin(), unknowns.end());
  auto local = [&](int u) {
    auto it = std::lower_bound(unknowns.begin(), unknowns.end(), u);
    return it != unknowns.end() && *it == u ? static_cast<int>(it - unknowns.begin()) : -1;
  };
  const std::size_t equationCount = block.equations.size();
  std::vector<std::vector<int>> unknownsOf(equationCount), equationsOf(unknowns.size());
  for (std::size_t k = 0; k < equationCount; ++k) {
    for (int u : graph.adjacency[static_cast<std::size_t>(block.equations[k])]) {
      if (int j = local(u); j >= 0) {
        unknownsOf[k].push_back(j);
        equationsOf[static_cast<std::size_t>(j)].push_back(static_cast<int>(k));
      }
    }
  }
  std::vector<int> open(equationCount), remaining(unknowns.size());
  std::vector<char> used(equationCount, 0), unsolvable(equationCount, 0), known(unknowns.size(), 0);
  std::set<int> ready;
  for (std::size_t k = 0; k < equationCount; ++k) {
    open[k] = static_cast<int>(unknownsOf[k].size());
    if (open[k] == 1) ready.insert(static_cast<int>(k));
    unsolvable[k] = reduced.equations[static_cast<std::size_t>(block.equations[k])].inStateSet;
  }
  // Position of each unknown in block.unknowns: ties go to the earlier one.
  std::vector<int> position(unknowns.size());
  for (std::size_t i = 0; i < block.unknowns.size(); ++i) position[static_cast<std::size_t>(local(block.unknowns[i]))] = static_cast<int>(i);
  std::priority_queue<std::pair<int, int>> candidates;  // (remaining count, -position)
  for (std::size_t j = 0; j < unknowns.size(); ++j) {
    remaining[j] = static_cast<int>(equationsOf[j].size());
    candidates.push({remaining[j], -position[j]});
  }
  std::vector<int> unknownAt(block.unknowns.size());
  for (std::size_t j = 0; j < unknowns.size(); ++j) unknownAt[static_cast<std::size_t>(position[j])] = static_cast<int>(j);
  std::size_t knownCount = 0;
  auto learn = [&](int j) {
    known[static_cast<std::size_t>(j)] = 1;
    ++knownCount;
    for (int k : equationsOf[static_cast<std::size_t>(j)]) {
      if (--open[static_cast<std::size_t>(k)] == 1 && !used[static_cast<std::size_t>(k)]) ready.insert(k);
    }
  };
  std::vector<int> tears;
  std::vector<InnerAssignment> inner;
  while (knownCount < unknowns.size()) {
    // Step 1.
    while (!ready.empty()) {
      const int k = *ready.begin();
      ready.erase(ready.begin());
      if (used[static_cast<std::size_t>(k)] || unsolvable[static_cast<std::size_t>(k)] || open[static_cast<std::size_t>(k)] != 1) continue;
      int openUnknown = -1;
      for (int j : unknownsOf[static_cast<std::size_t>(k)]) {
        if (!known[static_cast<std::size_t>(j)]) openUnknown = j;
      }
      const int e = block.equations[static_cast<std::size_t>(k)];
      const int u = unknowns[static_cast<std::size_t>(openUnknown)];
      const dae::NodeId solution = solveFor(g, reduced.equations[static_cast<std::size_t>(e)].residual, reduced.nodes[static_cast<std::size_t>(u)]);
      if (solution == dae::kNoNode) {
        unsolvable[static_cast<std::size_t>(k)] = 1;
        continue;
      }
      inner.push_back({e, u, solution});
      used[static_cast<std::size_t>(k)] = 1;
      for (int j : unknownsOf[static_cast<std::size_t>(k)]) {
        --remaining[static_cast<std::size_t>(j)];
        if (!known[static_cast<std::size_t>(j)]) candidates.push({remaining[static_cast<std::size_t>(j)], -position[static_cast<std::size_t>(j)]});
      }
      learn(openUnknown);
    }
    if (knownCount == unknowns.size()) break;
    // Step 2.
    int best = -1;
    while (!candidates.empty()) {
      const auto [count, negativePosition] = candidates.top();
      candidates.pop();
      const int j = unknownAt[static_cast<std::size_t>(-negativePosition)];
      if (!known[static_cast<std::size_t>(j)] && remaining[static_cast<std::size_t>(j)] == count) {
        best = j;
        break;
      }
    }
    tears.push_back(unknowns[static_cast<std::size_t>(best)]);
    learn(best);
  }
  if (inner.empty()) return;
  block.tearUnknowns = std::move(tears);
  block.inner = std::move(inner);
  for (std::size_t k = 0; k < equationCount; ++k) {
    if (!used[k]) block.residualEquations.push_back(block.equations[k]);
  }
}

}  // namespace

bool sortBlocks(dae::Dae& dae, const IndexReduction& reduced, Blt& result, DiagnosticSink& sink) {
  auto& g = dae.graph;
  match::BipartiteGraph graph;
  graph.unknownCount = static_cast<int>(reduced.nodes.size());
  for (const auto& eq : reduced.equations) {
    std::vector<int> row;
    for (int u : eq.incidence) {
      if (reduced.isUnknown(u)) row.push_back(u);
    }
    // A when-equation determines the variable on its left (MLS 8.3.5): offer that one first.
    int assigned = dae.equations[static_cast<std::size_t>(eq.source)].assigned;
    int own = assigned >= 0 ? reduced.node(static_cast<std::uint32_t>(assigned), 0) : -1;
    auto it = std::find(row.begin(), row.end(), own);
    if (it != row.end()) std::rotate(row.begin(), it, it + 1);
    graph.adjacency.push_back(std::move(row));
  }
  match::Matching matching = match::maximumMatching(graph);
  if (matching.size != graph.equationCount()) {
    for (int e = 0; e < graph.equationCount(); ++e) {
      if (matching.unknownOfEquation[static_cast<std::size_t>(e)] != match::kUnmatched) continue;
      const dae::Equation& source = dae.equations[static_cast<std::size_t>(reduced.equations[static_cast<std::size_t>(e)].source)];
      sink.error("S013", source.span, "after index reduction the equation " + source.text +
                 (reduced.equations[static_cast<std::size_t>(e)].derivativeOf >= 0 ? " (differentiated)" : "") + " has no unknown left to determine",
                 "the chosen states over-constrain this equation; if its variables have stateSelect = prefer or always, which fix the choice of states, try removing it");
    }
    return false;
  }
  std::vector<std::vector<int>> successors(reduced.equations.size());
  for (std::size_t e = 0; e < reduced.equations.size(); ++e) {
    int own = matching.unknownOfEquation[e];
    for (int u : graph.adjacency[e]) {
      if (u != own) successors[e].push_back(matching.equationOfUnknown[static_cast<std::size_t>(u)]);
    }
  }
  for (std::vector<int>& component : stronglyConnected(successors)) {
    Block block;
    block.equations = component;
    for (int e : component) block.unknowns.push_back(matching.unknownOfEquation[static_cast<std::size_t>(e)]);
    if (component.size() == 1 && !reduced.equations[static_cast<std::size_t>(component[0])].inStateSet) {
      block.solution = solveFor(g, reduced.equations[static_cast<std::size_t>(component[0])].residual,
                                reduced.nodes[static_cast<std::size_t>(block.unknowns[0])]);
      block.isExplicit = block.solution != dae::kNoNode;
    }
    if (block.isExplicit) {
      ++result.explicitCount;
    } else {
      result.implicitSize += static_cast<int>(component.size());
      if (component.size() > 1) {
        ++result.algebraicLoops;
        result.largestLoop = std::max(result.largestLoop, static_cast<int>(component.size()));
        tear(block, reduced, graph, g);
      }
      result.tornSize += static_cast<int>(block.inner.empty() ? component.size() : block.tearUnknowns.size());
    }
    result.blocks.push_back(std::move(block));
  }
  return true;
}

}  // namespace vmt::blt
