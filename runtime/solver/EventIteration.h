// The event iteration of MLS 8.6, once for every model: the model gives its pieces (zero-crossing
// functions, when-conditions, the bodies of the branches that fire; Model.h), this drives them.
//
// At an event, repeated until nothing changes (at most kMaxEventIterations times):
//   1. the held relations are recomputed from the zero-crossing functions (a crossing's direction
//      decides a function that sits exactly on zero);
//   2. the when-conditions are evaluated; the branch of each clause that fires is the first whose
//      condition rises (false at the last event, true now). At the initial event only conditions
//      with initial() or sample() fire; the others take their values, so that a condition true at
//      the start does not fire (MLS 8.6);
//   3. the branches that fire assign the discrete variables (pre() reads the values before this
//      iteration), reinit() writes states, terminate() is reported;
//   4. the iteration has settled when no relation, discrete variable or state changed.
#pragma once

#include "solver/Model.h"

#include <vector>

namespace vmt::runtime {

constexpr int kMaxEventIterations = 100;

struct EventOutcome {
  bool changed = false;      // a discrete variable, a held relation or (by reinit) a state changed
  bool terminate = false;    // terminate() was called
  const char* message = "";  // terminate()'s message
  bool converged = true;     // false: the iteration did not settle within kMaxEventIterations
};

// The buffers of one instance's event handling, allocated once, so that events allocate nothing.
class EventIteration {
 public:
  explicit EventIteration(const Model& model);

  // Clears the held relations and condition values, then gives the discrete variables their start values.
  void start(ModelData& data) const;
  // Recomputes the held relations at (t, y, yp); `crossed` (or null) gives IDA's root directions
  // for functions that are exactly zero. True when one changed.
  bool updateRelations(ModelData& data, double t, const double* y, const double* yp, const int* crossed);
  // Handles an event at t: the initial event, a time event or the zero crossings in `crossed`, or
  // the terminal event (steps above). The solver must restart when the outcome says `changed`.
  EventOutcome iterate(ModelData& data, double t, double* y, const double* yp, const int* crossed, EventKind kind);
  // Ends an event once the solver has consistent values again: conditions with sample() or
  // initial() go back to false, so that the next sample instant rises again.
  void finish(ModelData& data, double t, const double* y, const double* yp);

 private:
  const Model& model_;
  const Relation* relations_;
  const WhenConditionInfo* conditionInfo_;
  std::vector<double> crossings_;   // zero-crossing function values
  std::vector<double> conditions_;  // the when-conditions now
  std::vector<int> fired_;          // per clause: the branch that fires, or -1
  std::vector<double> next_;        // the discrete variables' new values
};

}  // namespace vmt::runtime
