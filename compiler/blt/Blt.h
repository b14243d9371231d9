// Block lower triangular ordering (Tarjan 1972) of the index-reduced system.
//
// Equations are matched to the unknowns of the reduced system (every variable node that is not a
// state), then sorted into strongly connected components in evaluation order. A one-equation block
// whose equation is linear in its unknown with a coefficient free of it becomes an explicit
// assignment computed inside the residual; the rest (algebraic loops and nonlinear scalar
// equations) stay implicit and are what the solver iterates on. Algebraic loops are torn
// (Cellier's heuristic, see tear() in Blt.cpp): the solver iterates only on the tear unknowns.
#pragma once

#include <vector>

#include "index_reduce/IndexReduction.h"

namespace vmt::blt {

// One equation of a torn algebraic loop solved for one unknown, given the tear unknowns and the
// assignments before it.
struct InnerAssignment {
  int equation;
  int unknown;
  dae::NodeId solution;
};

struct Block {
  std::vector<int> equations;  // indices into IndexReduction::equations
  std::vector<int> unknowns;   // variable nodes, matched pairwise with `equations`
  bool isExplicit = false;
  dae::NodeId solution = dae::kNoNode;  // explicit blocks: the value of the unknown
  // Torn algebraic loops (empty `inner` when not torn): the solver iterates on the tear unknowns
  // with the residual equations; the inner assignments compute the rest, in order.
  std::vector<int> tearUnknowns;
  std::vector<int> residualEquations;
  std::vector<InnerAssignment> inner;
};

struct Blt {
  std::vector<Block> blocks;  // in evaluation order
  int explicitCount = 0;
  int implicitSize = 0;       // scalar equations left for the solver to iterate on
  int algebraicLoops = 0;     // implicit blocks with more than one equation
  int largestLoop = 0;
  int tornSize = 0;           // what the implicit system shrinks to with tearing
};

bool sortBlocks(dae::Dae& dae, const index_reduce::IndexReduction& reduced, Blt& result, DiagnosticSink& sink);

}  // namespace vmt::blt
