// See IdaSession.h.
#include "solver/IdaSession.h"

#include "solver/ExternalError.h"
#include "solver/SerialVectorOperations.h"

#include <ida/ida_ls.h>

#include <cstdlib>

namespace vmt::runtime {

IdaSession::IdaSession(std::size_t size) {
  if (SUNContext_Create(nullptr, &context_) != 0) throw SolverError("SUNContext_Create failed");
  const auto n = static_cast<sunindextype>(size);
  for (N_Vector* v : {&y, &yp, &id, &yOut, &ypOut, &weights, &localErrors}) {
    *v = N_VNew_Serial(n, context_);
    if (*v == nullptr) throw SolverError("N_VNew_Serial failed (out of memory)");
    // IDA's internal vectors are clones of y and inherit its operation table.
    installSerialVectorOperations(*v);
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
