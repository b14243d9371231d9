// See ExternalError.h.
#include "solver/ExternalError.h"

#include <exception>

namespace vmt::runtime {
namespace {

// Per thread: the runs of a sweep (Sweep.h) each hold their own.
thread_local std::exception_ptr heldCallbackError;

}  // namespace

int holdCallbackError() {
  if (!heldCallbackError) heldCallbackError = std::current_exception();
  return -1;
}

void rethrowHeldCallbackError() {
  if (!heldCallbackError) return;
  std::exception_ptr error = heldCallbackError;
  heldCallbackError = nullptr;
  std::rethrow_exception(error);
}

}  // namespace vmt::runtime

extern "C" void vmt_external_error(const char* message) {
  throw vmt::runtime::ExternalFunctionError(message != nullptr ? message : "(no message)");
}
