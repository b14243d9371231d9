// Bipartite matching of equations to unknowns.
//
// The graph is kept as adjacency lists (equation -> unknowns it contains). Matching starts with a
// cheap greedy pass and then searches augmenting paths depth first (MC21, Duff 1981), iteratively
// so that chains of 10^5 equations do not exhaust the stack. Adjacency order decides between
// equally good matchings, so the result is deterministic; callers order adjacency by preference
// (e.g. stateSelect) to steer the choice.
#pragma once

#include <cstdint>
#include <vector>

namespace vmt::match {

constexpr int kUnmatched = -1;

struct BipartiteGraph {
  int unknownCount = 0;
  std::vector<std::vector<int>> adjacency;  // equation -> unknowns
  int equationCount() const { return static_cast<int>(adjacency.size()); }
};

struct Matching {
  std::vector<int> unknownOfEquation;  // equation -> unknown or kUnmatched
  std::vector<int> equationOfUnknown;  // unknown -> equation or kUnmatched
  int size = 0;
};

// A maximum matching of `graph`.
Matching maximumMatching(const BipartiteGraph& graph);

// What one augmenting-path search visited. Stamps make starting a new search O(1), so that n
// searches cost the size of the paths, not n times the size of the graph.
struct SearchMarks {
  std::vector<int> equationStamp;
  std::vector<int> unknownStamp;
  int stamp = 0;
  std::vector<int> visitedEquations;  // in visiting order (Pantelides differentiates these)
  std::vector<int> visitedUnknowns;

  void begin(const BipartiteGraph& graph);
  bool visitEquation(int e);
  bool visitUnknown(int u);
};

// Tries to match `equation` by an augmenting path; unknowns for which `allowed` is false (when
// `allowed` is not empty) are not used. `marks` tells afterwards what the search visited.
bool augment(const BipartiteGraph& graph, Matching& matching, int equation, const std::vector<char>& allowed,
             SearchMarks& marks);

}  // namespace vmt::match
