// Checking a flat model: types and sizes of equations and bindings, and the counts of `vmtc check`:
// scalar unknowns and equations, balance (MLS 4.7).
//
// Types: both sides of an equation, and a declaration equation and its variable, must agree in
// kind (numeric, Boolean, String, one enumeration; Integer widens to Real, MLS 10.6.13), and
// conditions of if/when/assert must be Boolean (T020).
// Equations count as scalars: an array equation counts its elements, a for-equation its range
// times its body, an if-equation its branches (which must agree), a when-equation the equations it
// contains, assert/terminate/reinit nothing. Sizes come from a small shape inference over the flat
// expressions; an equation whose two sides have different shapes is reported (T012).
#pragma once

#include <string>
#include <vector>

#include "flat/FlatModel.h"

namespace vmt::flat {

struct ModelCounts {
  long long variables = 0;           // all scalar variables, parameters and constants included
  long long unknowns = 0;            // continuous and discrete variables that equations must determine
  long long topLevelInputs = 0;      // known from outside
  long long parameters = 0;
  long long constants = 0;
  long long stateCandidates = 0;     // scalar variables that appear in der()
  long long equations = 0;
  long long initialEquations = 0;
  long long algorithmOutputs = 0;    // scalars assigned in algorithm sections (count as equations)
  long long topLevelFlows = 0;       // flows of public top-level connectors: set by the model's user (MLS 4.7)
  long long determined() const { return equations + algorithmOutputs + topLevelFlows; }
  bool balanced() const { return determined() == unknowns; }
};

// Reports type and size errors into `sink` and returns the counts.
ModelCounts checkModel(const FlatModel& model, DiagnosticSink& sink);

}  // namespace vmt::flat
