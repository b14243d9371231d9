// See IdaSession.h.
#include "solver/IdaSession.h"

#include "solver/ExternalError.h"

#include <ida/ida_ls.h>

#include <cmath>
#include <cstdlib>

namespace vmt::runtime {
namespace {

// Weighted RMS norms, which IDA computes several times per step (error test, Newton convergence):
// N_VWrmsNorm_Serial as Debian builds it sums into one accumulator, a chain of dependent additions
// (87 us for 25600 entries, measured), a third of a step of the benchmark cascade. Four partial
// sums let the compiler pipeline and vectorize (5 us). `mask` null: every entry; else entries with
// mask > 0 (N_VWrmsNormMask), still divided by the full length.
double weightedRms(N_Vector x, N_Vector w, N_Vector mask) {
  const double* xs = N_VGetArrayPointer(x);
  const double* ws = N_VGetArrayPointer(w);
  const double* ms = mask == nullptr ? nullptr : N_VGetArrayPointer(mask);
  const auto n = static_cast<std::size_t>(N_VGetLength_Serial(x));
  double sums[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const double p = ms == nullptr || ms[i] > 0 ? xs[i] * ws[i] : 0.0;
    sums[i % 4] += p * p;
  }
  return std::sqrt(((sums[0] + sums[1]) + (sums[2] + sums[3])) / static_cast<double>(n));
}

double wrmsNorm(N_Vector x, N_Vector w) { return weightedRms(x, w, nullptr); }
double wrmsNormMask(N_Vector x, N_Vector w, N_Vector mask) { return weightedRms(x, w, mask); }

}  // namespace

IdaSession::IdaSession(std::size_t size) {
  if (SUNContext_Create(nullptr, &context_) != 0) throw SolverError("SUNContext_Create failed");
  const auto n = static_cast<sunindextype>(size);
  for (N_Vector* v : {&y, &yp, &id, &yOut, &ypOut, &weights, &localErrors}) {
    *v = N_VNew_Serial(n, context_);
    if (*v == nullptr) throw SolverError("N_VNew_Serial failed (out of memory)");
    // IDA's internal vectors are clones of y and inherit its operation table.
    (*v)->ops->nvwrmsnorm = wrmsNorm;
    (*v)->ops->nvwrmsnormmask = wrmsNormMask;
  }
  ida_ = IDACreate(context_);
  if (ida_ == nullptr) throw SolverError("IDACreate failed (out of memory)");
  check(IDASetErrHandlerFn(ida_, &IdaSession::recordError, this), "IDASetErrHandlerFn");
}

IdaSession::~IdaSession() {
  if (solver_ != nullptr) SUNLinSolFree(solver_);
  if (matrix_ != nullptr) SUNMatDestroy(matrix_);
  if (ida_ != nullptr) IDAFree(&ida_);
  for (N_Vector v : {localErrors, weights, ypOut, yOut, id, yp, y})
    if (v != nullptr) N_VDestroy(v);
  if (context_ != nullptr) SUNContext_Free(&context_);
}

void IdaSession::check(int flag, const char* call) const {
  // An external function's error ends the run even when IDA recovered from it (IDACalcIC is
  // retried), and is the reason of IDA's failure when it did not.
  rethrowHeldCallbackError();
  if (flag >= 0) return;
  char* flagName = IDAGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string message = std::string(call) + " failed: " + flagName;
  std::free(flagName);
  if (!lastMessage_.empty()) message += " (" + lastMessage_ + ")";
  throw SolverError(message);
}

void IdaSession::attachLinearSolver(SUNMatrix matrix, SUNLinearSolver solver) {
  matrix_ = matrix;
  solver_ = solver;
  if (matrix_ == nullptr || solver_ == nullptr) throw SolverError("cannot create the linear solver (out of memory)");
  check(IDASetLinearSolver(ida_, solver_, matrix_), "IDASetLinearSolver");
}

void IdaSession::recordError(int, const char*, const char* function, char* message, void* session) {
  static_cast<IdaSession*>(session)->lastMessage_ = std::string(function) + ": " + message;
}

}  // namespace vmt::runtime
