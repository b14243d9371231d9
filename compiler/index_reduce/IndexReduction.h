// Index reduction: Pantelides' algorithm, then dummy derivatives (Mattsson-Soederlind 1993).
//
// The system is seen as a bipartite graph between equations and variable nodes, one node per
// variable and derivative order (x, der(x), der(der(x)), ...). Only the highest-order node of each
// variable is an unknown for matching; lower orders are known by integration. Pantelides finds the
// equations whose time derivatives are needed for a complete matching and differentiates them
// symbolically. Dummy derivatives then choose which of the now over-constrained derivatives become
// algebraic ("dummy") so that the remaining states are independent. The result lives beside the
// DAE: nodes, the augmented equation list, and per node whether it is a state or a dummy.
#pragma once

#include <string>
#include <vector>

#include "alias/Alias.h"
#include "dae/Dae.h"

namespace vmt::index_reduce {

struct VariableNode {
  std::uint32_t variable = 0;
  std::uint32_t order = 0;
  int derivative = -1;  // node of order + 1, if it exists
  int integral = -1;    // node of order - 1
};

struct SystemEquation {
  dae::NodeId residual = dae::kNoNode;
  int source = -1;        // index into dae.equations of the equation it derives from
  int derivativeOf = -1;  // the equation this one is the time derivative of
  int derivative = -1;    // its own time derivative, if Pantelides needed it
  int differentiations = 0;
  std::vector<int> incidence;  // variable nodes whose partial derivative is not identically zero
};

struct IndexReduction {
  std::vector<VariableNode> nodes;
  std::vector<int> nodeOfVariable;  // per DAE variable: its node of order 0, or -1 (derivatives follow `derivative`)
  std::vector<SystemEquation> equations;
  std::vector<char> isState;  // per node: integrated by the solver (its derivative is the unknown)
  std::vector<char> isDummy;  // per node: a derivative made algebraic by the dummy-derivative method
  int index = 0;              // structural differential index
  int differentiatedEquations = 0;

  int node(std::uint32_t variable, std::uint32_t order) const;
  bool isUnknown(int node) const { return !isState[static_cast<std::size_t>(node)]; }
};

// Runs both algorithms on the equations alias elimination kept. Reports structurally singular
// systems (equations and variables named with their source lines) and stateSelect preferences
// that cannot be met; returns false on error.
bool reduceIndex(dae::Dae& dae, const alias::AliasResult& aliases, IndexReduction& result, DiagnosticSink& sink);

}  // namespace vmt::index_reduce
