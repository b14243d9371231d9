// The interface between a compiled model and the solver runtime (libvmtrt).
//
// vmtc generates one class implementing Model per simulated model; the runtime (IDA driver,
// result writers, command line) only ever sees this interface. Following MuJoCo's split of a
// constant mjModel from a mutable mjData, a Model is immutable: every call takes the parameter
// vector and the solver vectors, and nothing allocates.
//
// The DAE is F(t, y, y', p) = 0 with N = size() unknowns. Entries flagged differential (id = 1)
// are states whose y' is their time derivative; algebraic entries (id = 0) have no derivative in
// F (their y' is ignored). Residual rows are equations; there is one per unknown.
#pragma once

#include <cstddef>
#include <limits>

namespace vmt::runtime {

// A name in the result file. A variable that is an alias of another output (or of its negation)
// stores no values of its own (MAT v4 dataInfo with a shared, possibly negative, row).
struct OutputInfo {
  const char* name;
  const char* description;  // may end in " [unit]" in the result file; unit given separately
  const char* unit;         // "" when none
  int aliasOf;              // -1, or the index of the output it equals
  bool negated;             // with aliasOf: this = -that
};

// A dynamic state set (see compiler/index_reduce StateSet): states s = A x, der(s) = A der(x),
// with the selection matrix A in the parameters; the runtime picks A so that the constraints'
// Jacobian with respect to the der(x) not selected is well-conditioned.
struct StateSetInfo {
  std::size_t candidates;          // n: the x
  std::size_t constraints;         // m: the equations whose Jacobian is pivoted
  std::size_t firstSelection;      // parameter index of A[0][0]; A is (n - m) x n, row-major
  const std::size_t* stateSlots;   // n - m: the y (and yp) index of each s
  const char* const* candidateNames;  // n: the names of the x
  // n: how much more each der(x) should be a dummy than a state, from the compiler: 1 for a
  // declared variable, more for derivatives (der(x) beside v in der(x) = v) and stateSelect = avoid.
  const double* candidateWeights;
};

struct ParameterInfo {
  const char* name;
  const char* description;
  const char* unit;
};

struct EventOutcome {
  bool changed = false;     // a discrete variable, a held relation or (by reinit) a state changed
  bool terminate = false;   // terminate() was called
  const char* message = "";  // terminate()'s message
  bool converged = true;    // false: the event iteration did not settle within kMaxEventIterations
};
constexpr int kMaxEventIterations = 100;

// Initial: at the start (initial() is true); Ordinary: a time or state event; Terminal: at the
// end of a successful run (terminal() is true).
enum class EventKind { Initial, Ordinary, Terminal };

struct AssertionInfo {
  const char* message;
  const char* source;  // "file.mo:12"
  bool warning;        // AssertionLevel.warning: reported, the run goes on
};

// The relations that generate state events, and their value from the zero-crossing function
// g = lhs - rhs. Where g is exactly zero at a root, IDA's crossing direction decides: the value is
// the one the relation takes just after the root.
enum class Relation { Less, LessEq, Greater, GreaterEq };

// `direction` (from a crossing, or the trend of a function at zero after an event) decides when
// given: the function's value is then rounding noise around its root.
inline double relationValue(Relation relation, double g, int direction) {
  if (direction != 0) g = direction;
  switch (relation) {
    case Relation::Less: return g < 0 ? 1.0 : 0.0;
    case Relation::LessEq: return g <= 0 ? 1.0 : 0.0;
    case Relation::Greater: return g > 0 ? 1.0 : 0.0;
    case Relation::GreaterEq: return g >= 0 ? 1.0 : 0.0;
  }
  return 0.0;
}

struct Experiment {
  double startTime = 0;
  double stopTime = 1;
  double interval = 0;     // 0: stopTime-startTime divided by 500
  double tolerance = 1e-6;
};

class Model {
 public:
  virtual ~Model() = default;

  virtual const char* name() const = 0;
  virtual Experiment experiment() const = 0;

  // Parameters: p has parameterCount() entries. parameters() fills every entry in dependency order
  // (so p2 = 2 * p1 follows an override of p1); `overridden[i]` true means p[i] already holds a
  // value given by the user, which is kept.
  virtual std::size_t parameterCount() const = 0;
  virtual const ParameterInfo* parameterInfo() const = 0;
  virtual void parameters(double* p, const bool* overridden) const = 0;

  // The DAE.
  virtual std::size_t size() const = 0;
  virtual void differentialIds(double* id) const = 0;
  // Nominal magnitudes of y (the `nominal` attributes): the absolute tolerance of y_i is
  // rtol * |nominal_i|, as OpenModelica does. False when the model gives none (all 1).
  virtual bool nominalValues(const double* /*p*/, double* /*nominal*/) const { return false; }
  // Start values of y and guesses of y' (the runtime then makes them consistent with IDACalcIC).
  virtual void startValues(const double* p, double* y, double* yp) const = 0;
  // r = F(t, y, y', p); returns 0, > 0 for a recoverable failure (IDA retries with a smaller
  // step), < 0 for a fatal one.
  virtual int residual(double t, const double* y, const double* yp, const double* p, double* r) const = 0;
  // The iteration matrix J = dF/dy + cj dF/dy' in compressed sparse columns: the rows of column j
  // are jacobianRows()[jacobianColumnStarts()[j] .. jacobianColumnStarts()[j + 1]), and jacobian()
  // fills `values` in that order. Without it (hasJacobian() false) the runtime differences F.
  virtual bool hasJacobian() const { return false; }
  virtual std::size_t jacobianNonZeros() const { return 0; }
  virtual const int* jacobianColumnStarts() const { return nullptr; }
  virtual const int* jacobianRows() const { return nullptr; }
  virtual int jacobian(double /*t*/, const double* /*y*/, const double* /*yp*/, const double* /*p*/, double /*cj*/,
                       double* /*values*/) const {
    return -1;
  }
  // Whether IDA should leave the algebraic unknowns out of its error test (IDASetSuppressAlg):
  // what index-reduced mechanics needs (docs/runtime.md); an index-1 model is better off with
  // them in, since its algebraic unknowns are then accurate between steps too.
  virtual bool suppressAlgebraicErrors() const { return true; }
  // Source location of residual row i ("file.mo:12"), for solver failure reports.
  virtual const char* equationSource(std::size_t i) const = 0;

  // Initialization (MLS 8.6). 0: every initial condition fixes a state to its start value, which
  // the solver's consistent initialization keeps. Otherwise one condition per state, and the
  // runtime solves residual() and initialConditions() together for y and the states' y'.
  virtual std::size_t initialConditionCount() const { return 0; }
  virtual void initialConditions(double /*t*/, const double* /*y*/, const double* /*yp*/, const double* /*p*/,
                                 double* /*r*/) const {}
  // Source of initial condition i ("file.mo:12 (initial equation)"), for failure reports.
  virtual const char* initialConditionSource(std::size_t /*i*/) const { return ""; }
  // The Jacobian of the initialization system [F; C] with respect to its unknowns z = (y, then
  // y' of the differential entries in index order), in compressed sparse columns: column j <
  // size() is d/dy_j, column size() + k is d/dy'_s for the k-th differential entry s; rows are
  // the residual rows, then the initial conditions (size() + i). Without it
  // (hasInitialJacobian() false) the runtime differences [F; C].
  virtual bool hasInitialJacobian() const { return false; }
  virtual std::size_t initialJacobianNonZeros() const { return 0; }
  virtual const int* initialJacobianColumnStarts() const { return nullptr; }
  virtual const int* initialJacobianRows() const { return nullptr; }
  virtual int initialJacobian(double /*t*/, const double* /*y*/, const double* /*yp*/, const double* /*p*/,
                              double* /*values*/) const {
    return -1;
  }
  // Fixed start values that the other initial conditions already imply, left out of the system:
  // after initialization the runtime checks that each variable (`actual`) has its start value
  // (`expected`).
  virtual std::size_t redundantStartCount() const { return 0; }
  virtual const char* redundantStartSource(std::size_t /*i*/) const { return ""; }
  virtual void redundantStarts(double /*t*/, const double* /*y*/, const double* /*yp*/, const double* /*p*/,
                               double* /*actual*/, double* /*expected*/) const {}

  // Results: every model variable by its flat name.
  virtual std::size_t outputCount() const = 0;
  virtual const OutputInfo* outputInfo() const = 0;
  // Fills out[k] for every output k that is not an alias.
  virtual void outputs(double t, const double* y, const double* yp, const double* p, double* out) const = 0;

  // ---- Events (MLS 8.5, 8.6) ----------------------------------------------------------------
  // Between events the model holds still, in itself: its discrete variables, the values of the
  // relations that generate state events, and the values of its when-conditions. Only the three
  // calls below change them, never the solver's iterations, so the residual stays smooth.

  // Sets the discrete variables to their start values; called once before initialization.
  virtual void initializeDiscrete(const double* /*p*/) const {}
  // The first time event (a sample() instant) after t, or at t when `inclusive`; +infinity when none.
  virtual double nextTimeEvent(double /*t*/, bool /*inclusive*/, const double* /*p*/) const {
    return std::numeric_limits<double>::infinity();
  }
  // Zero-crossing functions, one per held relation: the relation can change its value only where
  // its function changes sign (IDARootInit).
  virtual std::size_t zeroCrossingCount() const { return 0; }
  virtual void zeroCrossings(double /*t*/, const double* /*y*/, const double* /*yp*/, const double* /*p*/,
                             double* /*g*/) const {}
  // Recomputes the held relations from the zero-crossing functions at (t, y, yp); `crossed` (or
  // null) gives IDA's root directions for functions that are exactly zero. True when one changed.
  virtual bool updateRelations(double /*t*/, const double* /*y*/, const double* /*yp*/, const double* /*p*/,
                               const int* /*crossed*/) const {
    return false;
  }
  // Handles an event at t: the initial event (when-equations with initial() or a sample() due
  // now fire, the others only take the values of their conditions), a time event or the zero
  // crossings in `crossed`, or the terminal event. Iterates until relations and discrete
  // variables no longer change; reinit() writes into y. The solver must restart when the outcome
  // says `changed`.
  virtual EventOutcome event(double /*t*/, double* /*y*/, const double* /*yp*/, const double* /*p*/,
                             const int* /*crossed*/, EventKind /*kind*/) const {
    return {};
  }
  // Ends an event once the solver has consistent values again: conditions with sample() or
  // initial() go back to false, so that the next sample instant rises again.
  virtual void finishEvent(double /*t*/, const double* /*y*/, const double* /*yp*/, const double* /*p*/) const {}

  // ---- Dynamic state selection ---------------------------------------------------------------
  virtual std::size_t stateSetCount() const { return 0; }
  virtual const StateSetInfo* stateSets() const { return nullptr; }
  // jacobian (constraints x candidates, row-major): d constraint / d der(x) at (t, y, yp).
  virtual void stateSetJacobian(std::size_t /*set*/, double /*t*/, const double* /*y*/, const double* /*yp*/,
                                const double* /*p*/, double* /*jacobian*/) const {}
  // The candidates x and their derivatives der(x) at (t, y, yp).
  virtual void stateSetCandidates(std::size_t /*set*/, double /*t*/, const double* /*y*/, const double* /*yp*/,
                                  const double* /*p*/, double* /*x*/, double* /*dx*/) const {}

  // ---- Assertions (MLS 8.3.7), checked at every output point and after every solver step -----
  virtual std::size_t assertionCount() const { return 0; }
  virtual const AssertionInfo* assertionInfo() const { return nullptr; }
  // holds[i]: whether the condition of assertion i is true at (t, y, yp).
  virtual void checkAssertions(double /*t*/, const double* /*y*/, const double* /*yp*/, const double* /*p*/,
                               bool* /*holds*/) const {}

  // ---- External objects (MLS 12.9.7) -----------------------------------------------------------
  // Handles made by the constructors of ExternalObject classes, held in the model like its discrete
  // variables. constructExternalObjects(p) calls every constructor once, in declaration order,
  // after the parameters are known; destructExternalObjects() calls the destructor of every
  // object constructed and not yet destroyed, last first, forgetting each handle before its call,
  // so a second call (after a destructor threw) goes on with the others and destroys none twice.
  // runModel calls both around the run, whatever its outcome.
  virtual std::size_t externalObjectCount() const { return 0; }
  virtual void constructExternalObjects(const double* /*p*/) const {}
  virtual void destructExternalObjects() const {}
};

}  // namespace vmt::runtime
