// The SUNDIALS objects of one simulation run, owned in one place.
//
// IDA needs a context, the solution vectors, the integrator memory, a matrix and a linear solver,
// each created and freed by its own C function and each freed before the context. IdaSession
// creates the context and vectors in its constructor and frees everything in reverse order in its
// destructor (the RAII shape of sundials::Context), so an exception anywhere in the simulator
// leaks nothing. checkIda() is the single place where a SUNDIALS return flag becomes an error:
// it names the call, IDA's flag name and the last message IDA reported, which IdaSession captures
// instead of letting SUNDIALS print it to stderr. The vectors get faster operations than the
// packaged ones (SerialVectorOperations.h), which IDA's internal clones inherit.
#pragma once

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace vmt::runtime {

class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class IdaSession {
 public:
  explicit IdaSession(std::size_t size);
  ~IdaSession();
  IdaSession(const IdaSession&) = delete;
  IdaSession& operator=(const IdaSession&) = delete;

  // Throws SolverError when flag < 0 (IDA's convention for errors; > 0 are warnings); first
  // rethrows an exception a callback held (ExternalError.h).
  void check(int flag, const char* call) const;

  SUNContext context() const { return context_; }
  void* ida() const { return ida_; }
  // Takes ownership of both; IDASetLinearSolver is called here.
  void attachLinearSolver(SUNMatrix matrix, SUNLinearSolver solver);

  // Solution vectors and scratch space, each of the session's size.
  // yOut, ypOut receive interpolated output points; weights, localErrors the failure report's data.
  N_Vector y = nullptr, yp = nullptr, id = nullptr, yOut = nullptr, ypOut = nullptr, weights = nullptr,
           localErrors = nullptr;

 private:
  static void recordError(int code, const char* module, const char* function, char* message, void* session);

  SUNContext context_ = nullptr;
  void* ida_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  std::string lastMessage_;
};

}  // namespace vmt::runtime
