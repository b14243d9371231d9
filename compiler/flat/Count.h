// Counting a flat model for `vmtc check`: scalar unknowns and equations, balance (MLS 4.7).
//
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
  bool balanced() const { return equations + algorithmOutputs == unknowns; }
};

ModelCounts countModel(const FlatModel& model, DiagnosticSink& sink);

}  // namespace vmt::flat
