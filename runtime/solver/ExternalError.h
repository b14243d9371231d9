// Errors raised by external functions (MLS 12.9): the runtime's side of vmt_external_error
// (external/ExternalFunctions.h, the counterpart of ModelicaError).
//
// An external function that cannot go on (a bad argument, a file that cannot be read) calls
// vmt_external_error(message), which does not return: it throws ExternalFunctionError, and the run
// ends as Failed (exit code 1) with the message, the result file keeping every point written so
// far, and every external object destroyed once. The function is callable from C++ code that is
// compiled with exceptions (the machining C API is); plain C code must not call it, since the
// exception cannot unwind through C frames without unwind tables.
//
// SUNDIALS calls the model from C: the callbacks (Simulator.cpp, InitialSystem.cpp) catch the
// exception with holdCallbackError(), return a fatal flag, and the runtime rethrows it with
// rethrowHeldCallbackError() once IDA or KINSOL has returned (IdaSession::check is the one place
// for IDA). A run is single-threaded, so one held error per thread is enough (a sweep runs one
// instance per thread).
#pragma once

#include <stdexcept>

#include "external/ExternalFunctions.h"

namespace vmt::runtime {

class ExternalFunctionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Inside a SUNDIALS callback's catch block: keeps the exception being handled (the first one) and
// returns the fatal flag -1 for the callback to return.
int holdCallbackError();
// Rethrows the exception held by holdCallbackError, if any, and forgets it.
void rethrowHeldCallbackError();

}  // namespace vmt::runtime
