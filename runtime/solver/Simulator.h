// Simulates a Model with SUNDIALS IDA, from the start time to the stop time, writing every output
// point to a ResultWriter.
//
// The Model is constant (MuJoCo's mjModel) and the instance's values are in its ModelData (with
// the parameters, Model::parameters already applied, and the external objects constructed); the
// run holds the rest that is mutable (IDA's state, the output buffer), allocated in run() before
// the first step, so that the step loop allocates nothing. run() does, in order:
//   1. IDA set-up: IDAInit, tolerances, IDASetId from Model::differentialIds, IDASetSuppressAlg
//      (algebraic unknowns out of the error test, as idaSlCrank_dns does for index-2 mechanics;
//      an option, on by default), max step, IDASetStopTime(stop) so the model is never evaluated
//      beyond the stop time, and a linear solver: dense LU up to `denseLimit` unknowns, KLU
//      above. The Jacobian is the model's own (generated from the symbolic core); for models
//      without one, or with SimulationOptions::differenceJacobian, DifferenceJacobian's (a probed
//      sparsity pattern, colored for KLU). A model without unknowns skips IDA and advances from
//      event to event.
//   2. Consistent initialization: IDACalcIC(IDA_YA_YDP_INIT) computes the algebraic unknowns and
//      the derivatives of the states from the start values, retried with a closer tout1 if it
//      fails. A final failure names the residual rows that stay largest, by equationSource.
//   3. Integration in IDA_ONE_STEP mode: every output point t0 + k*interval (and the stop time
//      exactly) inside a step is interpolated with IDAGetDky, so output costs no extra steps and
//      the stop request and the progress callback are checked after every step.
//   4. On a solver failure: a report with the time and the five unknowns with the largest
//      weighted local error (|ele_i| * ewt_i): name, value, and equationSource of their row.
// Whatever happens, the points reached so far are in the writer, flushed.
#pragma once

#include "solver/Model.h"
#include "solver/ModelData.h"
#include "solver/ResultWriter.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace vmt::runtime {

struct SimulationOptions {
  double startTime = 0;             // [s]
  double stopTime = 1;              // [s]
  double interval = 0.002;          // output spacing [s]; the stop time is always an output point
  double relativeTolerance = 1e-6;
  // Empty: relativeTolerance for every unknown (nominal value 1, as OpenModelica); one entry: for
  // every unknown; size() entries: per unknown.
  std::vector<double> absoluteTolerance;
  double maxStep = 0;               // [s]; 0: no limit
  // IDASetSuppressAlg: algebraic unknowns out of the local error test. IDA's guide discourages it
  // for index-1 systems and encourages it from index 2 on; generated systems are index 1 after
  // index reduction, but it is what makes the index-reduced pendulum work (Simulator.cpp).
  bool suppressAlgebraic = true;
  std::size_t denseLimit = 50;      // dense LU up to this many unknowns, KLU above
  // Difference the residual even when the model has its own Jacobian (Model::hasJacobian), and
  // the initialization system with KINSOL's dense difference quotients (Model::hasInitialJacobian).
  bool differenceJacobian = false;

  bool IsValid(std::string* error) const;
};

struct SimulationStatistics {
  long steps = 0;
  long residualEvaluations = 0;  // every call of Model::residual, Jacobians and initialization included
  long initializationResidualEvaluations = 0;  // of those, the set-up's (sparsity probing) and IDACalcIC's
  long jacobianEvaluations = 0;
  long errorTestFailures = 0;
  long nonlinearConvergenceFailures = 0;
  long outputPoints = 0;
  long events = 0;                   // events handled: the initial one, time (sample) and state events
  long stateSetSwitches = 0;         // dynamic state selection: new selections, the first included
  double initializationSeconds = 0;  // wall time: set-up, sparsity probing, IDACalcIC
  double integrationSeconds = 0;     // wall time in IDASolve
  double outputSeconds = 0;          // wall time: interpolation (IDAGetDky), Model::outputs, writer
  std::string linearSolver;          // "dense" or "KLU (nnz, colors)"
  // The initialization system (InitialSystem), when the model has one: how it was solved and the
  // wall time of its solves (part of initializationSeconds).
  std::string initializationSolver;
  double initializationSystemSeconds = 0;
};

enum class SimulationStatus { Completed, Failed, Interrupted };

struct SimulationResult {
  SimulationStatus status = SimulationStatus::Completed;
  double time = 0;      // the last time reached
  std::string message;  // the failure report; for a completed run, terminate()'s message or empty
  std::vector<std::string> warnings;  // warning-level assertions violated (each reported once)
  SimulationStatistics statistics;
  // The unknowns and their derivatives where the run ended (at the stop time when completed).
  std::vector<double> finalY, finalYp;
};

class Simulator {
 public:
  // `data` is the instance's (ModelData(model.dataSizes())), used by one run at a time.
  Simulator(const Model& model, ModelData& data, SimulationOptions options);

  // Called after every step with the time reached and the step count.
  using StepCallback = std::function<void(double time, long steps)>;

  // Throws std::invalid_argument for invalid options; every solver problem is a Failed result.
  // Setting *stop (from a signal handler) ends the run after the current step, as Interrupted.
  SimulationResult run(ResultWriter& writer, const std::atomic<bool>* stop = nullptr,
                       const StepCallback& onStep = {});

  // The consistent values at the start time, initialized as run() does (initialization system or
  // IDACalcIC, the initial event), without integrating: the operating point of a linearization.
  // Throws SolverError with the initialization report when initialization fails.
  struct State {
    std::vector<double> y, yp;
  };
  State initialState();

 private:
  const Model& model_;
  ModelData& data_;
  SimulationOptions options_;
};

}  // namespace vmt::runtime
