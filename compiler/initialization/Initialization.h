// Initialization as its own structural problem (MLS 8.6).
//
// At the start time every variable node of the index-reduced system is unknown, the states
// included; the equations are the reduced system's (when-equations excepted: discrete variables
// keep their start values) plus the initial conditions: the initial equations and an equation
// v = start for every continuous variable with fixed = true. The pass, in steps:
//   1. Collects the initial conditions, each with its source line.
//   2. Matches the reduced equations to the unknowns other than the states (as the simulation
//      does), then each initial condition in source order by an augmenting path over all
//      unknowns (Duff's MC21 step, which never unmatches what is matched).
//   3. An initial condition left unmatched over-determines the problem: error S030 naming it and
//      the other initial conditions on the same variables (a warning for a fixed start value,
//      which is then left out).
//   4. Every state still unmatched gets the condition state = start (0 without a start value), as
//      Modelica tools do for states whose start is not fixed.
// The result says whether every condition merely fixes a state to an expression of parameters
// (then the solver's own consistent initialization, which keeps the states, suffices) or whether
// the runtime must solve the whole initialization system.
#pragma once

#include <string>
#include <vector>

#include "alias/Alias.h"
#include "blt/Blt.h"
#include "dae/Dae.h"
#include "index_reduce/IndexReduction.h"

namespace vmt::initialization {

struct InitialCondition {
  enum class Kind { InitialEquation, FixedStart, StateStart };
  Kind kind = Kind::InitialEquation;
  dae::NodeId residual = dae::kNoNode;  // 0 = residual at the start time
  Span span;
  std::string text;
  // When the condition is `state = value` with value an expression of parameters: the state node
  // (of IndexReduction) and the value; else -1.
  int state = -1;
  dae::NodeId value = dae::kNoNode;
  // Fixed start values: the variable (its node in the expression graph) and its start value.
  dae::NodeId variable = dae::kNoNode;
  dae::NodeId start = dae::kNoNode;
};

struct Initialization {
  std::vector<InitialCondition> conditions;
  // Fixed start values the other conditions already imply (S030 warning): left out of the
  // system, and checked against the solution at run time.
  std::vector<InitialCondition> leftOut;
  bool startValuesOnly = true;  // every condition is state = expression of parameters
  int defaultedStates = 0;      // states initialized from start values that are not fixed
};

bool analyzeInitialization(dae::Dae& dae, const alias::AliasResult& aliases, const index_reduce::IndexReduction& reduced,
                           Initialization& result, DiagnosticSink& sink);

}  // namespace vmt::initialization
