// Unit tests of bipartite matching: maximum size against small graphs whose maximum matching is
// known by inspection, and a long chain that needs one augmenting path through every equation.
#include <gtest/gtest.h>

#include "match/Matching.h"

namespace vmt::match {
namespace {

TEST(Matching, FindsAPerfectMatchingThatGreedyMisses) {
  // e0: {u0, u1}, e1: {u0}: greedy gives e0-u0 and leaves e1; augmenting moves e0 to u1.
  BipartiteGraph g;
  g.unknownCount = 2;
  g.adjacency = {{0, 1}, {0}};
  Matching m = maximumMatching(g);
  EXPECT_EQ(m.size, 2);
  EXPECT_EQ(m.unknownOfEquation[0], 1);
  EXPECT_EQ(m.unknownOfEquation[1], 0);
}

TEST(Matching, ReportsTheDeficiencyOfASingularGraph) {
  // Two equations over the single unknown u0, u1 never appears: the maximum is 1.
  BipartiteGraph g;
  g.unknownCount = 2;
  g.adjacency = {{0}, {0}};
  Matching m = maximumMatching(g);
  EXPECT_EQ(m.size, 1);
  EXPECT_EQ(m.equationOfUnknown[1], kUnmatched);
}

TEST(Matching, LongAugmentingChainDoesNotRecurse) {
  // e_i: {u_i, u_{i+1}} for i < n-1 and e_{n-1}: {u_0}: the greedy pass matches e_i to u_i, and the
  // last equation needs a path through all of them (depth n; a recursive search would overflow).
  const int n = 200000;
  BipartiteGraph g;
  g.unknownCount = n;
  for (int i = 0; i + 1 < n; ++i) g.adjacency.push_back({i, i + 1});
  g.adjacency.push_back({0});
  Matching m = maximumMatching(g);
  EXPECT_EQ(m.size, n);
}

TEST(Matching, AugmentRespectsAllowedUnknownsAndRecordsTheSearch) {
  BipartiteGraph g;
  g.unknownCount = 2;
  g.adjacency = {{0, 1}};
  Matching m;
  m.unknownOfEquation = {kUnmatched};
  m.equationOfUnknown = {kUnmatched, kUnmatched};
  SearchMarks marks;
  std::vector<char> allowed = {0, 0};
  EXPECT_FALSE(augment(g, m, 0, allowed, marks));
  EXPECT_EQ(marks.visitedEquations, std::vector<int>{0});
  allowed[1] = 1;
  EXPECT_TRUE(augment(g, m, 0, allowed, marks));
  EXPECT_EQ(m.unknownOfEquation[0], 1);
}

}  // namespace
}  // namespace vmt::match
