// Block lower triangular ordering (Tarjan 1972) of the index-reduced system.
//
// Equations are matched to the unknowns of the reduced system (every variable node that is not a
// state), then sorted into strongly connected components in evaluation order. A one-equation block
// whose equation is linear in its unknown with a coefficient free of it becomes an explicit
// assignment computed inside the residual; the rest (algebraic loops and nonlinear scalar
// equations) stay implicit and are what the solver iterates on.
#pragma once

#include <vector>

#include "index_reduce/IndexReduction.h"

namespace vmt::blt {

struct Block {
  std::vector<int> equations;  // indices into IndexReduction::equations
  std::vector<int> unknowns;   // variable nodes, matched pairwise with `equations`
  bool isExplicit = false;
  dae::NodeId solution = dae::kNoNode;  // explicit blocks: the value of the unknown
};

struct Blt {
  std::vector<Block> blocks;  // in evaluation order
  int explicitCount = 0;
  int implicitSize = 0;       // scalar equations left for the solver to iterate on
  int algebraicLoops = 0;     // implicit blocks with more than one equation
  int largestLoop = 0;
};

bool sortBlocks(dae::Dae& dae, const index_reduce::IndexReduction& reduced, Blt& result, DiagnosticSink& sink);

}  // namespace vmt::blt
