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

struct ParameterInfo {
  const char* name;
  const char* description;
  const char* unit;
};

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
  // Start values of y and guesses of y' (the runtime then makes them consistent with IDACalcIC).
  virtual void startValues(const double* p, double* y, double* yp) const = 0;
  // r = F(t, y, y', p); returns 0, > 0 for a recoverable failure (IDA retries with a smaller
  // step), < 0 for a fatal one.
  virtual int residual(double t, const double* y, const double* yp, const double* p, double* r) const = 0;
  // Source location of residual row i ("file.mo:12"), for solver failure reports.
  virtual const char* equationSource(std::size_t i) const = 0;

  // Results: every model variable by its flat name.
  virtual std::size_t outputCount() const = 0;
  virtual const OutputInfo* outputInfo() const = 0;
  // Fills out[k] for every output k that is not an alias.
  virtual void outputs(double t, const double* y, const double* yp, const double* p, double* out) const = 0;

  // Time events (when sample(start, interval) ...). A model with discrete variables keeps their
  // values itself (they change only at events, never inside the solver's iterations).
  // Sets the discrete variables to their start values; called once before initialization.
  virtual void initializeDiscrete(const double* /*p*/) const {}
  // The first event time after t (or at t when `inclusive`), +infinity when there is none.
  virtual double nextTimeEvent(double /*t*/, bool /*inclusive*/, const double* /*p*/) const {
    return std::numeric_limits<double>::infinity();
  }
  // At an event time: evaluates the when-equations due at t from the values before the event and
  // updates the discrete variables; returns true when one of them changed.
  virtual bool timeEvent(double /*t*/, const double* /*y*/, const double* /*yp*/, const double* /*p*/) const { return false; }
};

}  // namespace vmt::runtime
