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
  // A constraint or selection equation of a dynamic state set: never solved explicitly for one
  // unknown, since the coefficient of a candidate may vanish during the simulation.
  bool inStateSet = false;
};

// A dynamic state set (Mattsson and Soederlind 1993, section 4.3, in the formulation of
// OpenModelica's state sets): where the Jacobian of one level of differentiated equations with
// respect to their candidate derivatives depends on the variables, no fixed choice of dummy
// derivatives stays valid for the whole simulation (the Cartesian pendulum passing the vertical).
// Then every candidate der(x) becomes a dummy, and new states s = A * x are integrated instead,
// with der(s) = A * der(x). The selection matrix A (parameters, one 1 per row) picks the states
// among the x; the runtime chooses it by pivoting that Jacobian and switches when the choice
// becomes ill-conditioned.
struct StateSet {
  std::vector<int> constraints;  // system equations of the level (m of them)
  std::vector<int> candidates;   // their candidate derivative nodes der(x) (n of them)
  std::vector<std::uint32_t> states;  // DAE variables s, n - m of them
  std::uint32_t firstSelection = 0;   // DAE parameter of A[1, 1]; A is (n - m) x n, row-major
  std::vector<int> selection;  // per state: the candidate index selected before the simulation
  std::vector<int> equations;  // system equations s = A * x, then der(s) = A * der(x)
};

struct IndexReduction {
  std::vector<VariableNode> nodes;
  std::vector<int> nodeOfVariable;  // per DAE variable: its node of order 0, or -1 (derivatives follow `derivative`)
  std::vector<SystemEquation> equations;
  std::vector<char> isState;  // per node: integrated by the solver (its derivative is the unknown)
  std::vector<char> isDummy;  // per node: a derivative made algebraic by the dummy-derivative method
  std::vector<StateSet> stateSets;
  int index = 0;              // structural differential index
  int differentiatedEquations = 0;

  int node(std::uint32_t variable, std::uint32_t order) const;
  bool isUnknown(int node) const { return !isState[static_cast<std::size_t>(node)]; }
};

// Runs both algorithms on the equations alias elimination kept. Reports structurally singular
// systems (equations and variables named with their source lines) and stateSelect preferences
// that cannot be met; returns false on error. Dynamic state sets add their variables, selection
// parameters and equations to the DAE (and to `aliases`, as kept variables and equations).
bool reduceIndex(dae::Dae& dae, alias::AliasResult& aliases, IndexReduction& result, DiagnosticSink& sink);

}  // namespace vmt::index_reduce
