#include "blt/Blt.h"

#include <algorithm>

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
                 "the chosen states over-constrain this equation; the model may need dynamic state selection, which vmtc does not do yet");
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
    if (component.size() == 1) {
      const auto& node = reduced.nodes[static_cast<std::size_t>(block.unknowns[0])];
      dae::NodeId residual = reduced.equations[static_cast<std::size_t>(component[0])].residual;
      dae::NodeId slope = g.constant(0);
      try {
        slope = g.partial(residual, node.variable, node.order);
      } catch (const symbolic::DifferentiationError&) {
        // Through a function without a derivative: not solved explicitly, left to the solver.
      }
      bool freeOfUnknown = true;
      g.variables(slope, [&](std::uint32_t v, std::uint32_t order) {
        if (v == node.variable && order == node.order) freeOfUnknown = false;
      });
      if (freeOfUnknown && !g.isConstant(slope, 0)) {
        // residual = slope * u + rest  ->  u = -rest / slope
        dae::NodeId rest = g.substitute(
            residual,
            [&](std::uint32_t v, std::uint32_t order) {
              return v == node.variable && order == node.order ? g.constant(0) : symbolic::ExpressionGraph::kKeepVariable;
            },
            false);
        block.isExplicit = true;
        block.solution = g.div(g.neg(rest), slope);
      }
    }
    if (block.isExplicit) {
      ++result.explicitCount;
    } else {
      result.implicitSize += static_cast<int>(component.size());
      if (component.size() > 1) {
        ++result.algebraicLoops;
        result.largestLoop = std::max(result.largestLoop, static_cast<int>(component.size()));
      }
    }
    result.blocks.push_back(std::move(block));
  }
  return true;
}

}  // namespace vmt::blt
