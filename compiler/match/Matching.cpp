#include "match/Matching.h"

namespace vmt::match {

void SearchMarks::begin(const BipartiteGraph& graph) {
  equationStamp.resize(graph.adjacency.size(), 0);
  unknownStamp.resize(static_cast<std::size_t>(graph.unknownCount), 0);
  ++stamp;
  visitedEquations.clear();
  visitedUnknowns.clear();
}

bool SearchMarks::visitEquation(int e) {
  if (equationStamp[static_cast<std::size_t>(e)] == stamp) return false;
  equationStamp[static_cast<std::size_t>(e)] = stamp;
  visitedEquations.push_back(e);
  return true;
}

bool SearchMarks::visitUnknown(int u) {
  if (unknownStamp[static_cast<std::size_t>(u)] == stamp) return false;
  unknownStamp[static_cast<std::size_t>(u)] = stamp;
  visitedUnknowns.push_back(u);
  return true;
}

bool augment(const BipartiteGraph& graph, Matching& matching, int equation, const std::vector<char>& allowed,
             SearchMarks& marks) {
  marks.begin(graph);
  // Depth-first search for an augmenting path, with an explicit stack of (equation, next edge).
  // A cheap look-ahead first takes any free unknown of the current equation.
  struct Frame {
    int equation;
    std::size_t edge;
    int via;  // the unknown through which this equation was reached
  };
  std::vector<Frame> stack{{equation, 0, kUnmatched}};
  marks.visitEquation(equation);
  while (!stack.empty()) {
    Frame& top = stack.back();
    const auto& edges = graph.adjacency[static_cast<std::size_t>(top.equation)];
    int freeUnknown = kUnmatched;
    for (int u : edges) {
      if (allowed.empty() || allowed[static_cast<std::size_t>(u)]) {
        if (matching.equationOfUnknown[static_cast<std::size_t>(u)] == kUnmatched) {
          freeUnknown = u;
          break;
        }
      }
    }
    if (freeUnknown != kUnmatched) {
      marks.visitUnknown(freeUnknown);
      // Flip the path: each equation on the stack takes the unknown that led to the next one.
      int unknown = freeUnknown;
      for (std::size_t k = stack.size(); k-- > 0;) {
        int e = stack[k].equation;
        matching.unknownOfEquation[static_cast<std::size_t>(e)] = unknown;
        matching.equationOfUnknown[static_cast<std::size_t>(unknown)] = e;
        unknown = stack[k].via;
      }
      ++matching.size;
      return true;
    }
    bool descended = false;
    while (top.edge < edges.size()) {
      int u = edges[top.edge++];
      if (!allowed.empty() && !allowed[static_cast<std::size_t>(u)]) continue;
      if (!marks.visitUnknown(u)) continue;
      int next = matching.equationOfUnknown[static_cast<std::size_t>(u)];
      if (next == kUnmatched || !marks.visitEquation(next)) continue;
      stack.push_back({next, 0, u});
      descended = true;
      break;
    }
    if (!descended) stack.pop_back();
  }
  return false;
}

Matching maximumMatching(const BipartiteGraph& graph) {
  Matching matching;
  matching.unknownOfEquation.assign(graph.adjacency.size(), kUnmatched);
  matching.equationOfUnknown.assign(static_cast<std::size_t>(graph.unknownCount), kUnmatched);
  // Greedy start: most equations of a model match their first free unknown.
  for (std::size_t e = 0; e < graph.adjacency.size(); ++e) {
    for (int u : graph.adjacency[e]) {
      if (matching.equationOfUnknown[static_cast<std::size_t>(u)] == kUnmatched) {
        matching.unknownOfEquation[e] = u;
        matching.equationOfUnknown[static_cast<std::size_t>(u)] = static_cast<int>(e);
        ++matching.size;
        break;
      }
    }
  }
  SearchMarks marks;
  for (std::size_t e = 0; e < graph.adjacency.size(); ++e) {
    if (matching.unknownOfEquation[e] == kUnmatched) augment(graph, matching, static_cast<int>(e), {}, marks);
  }
  return matching;
}

}  // namespace vmt::match
