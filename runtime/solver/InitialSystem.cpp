// See InitialSystem.h.
#include "solver/InitialSystem.h"

#include "solver/ExternalError.h"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace vmt::runtime {
namespace {

// Called from KINSOL's C code: an external function's error is held and rethrown after KINSol.
int systemCallback(N_Vector z, N_Vector g, void* user) try {
  return static_cast<InitialSystem*>(user)->evaluate(N_VGetArrayPointer(z), N_VGetArrayPointer(g));
} catch (...) {
  return holdCallbackError();
}

// KINSOL's objects, freed in reverse order of creation whatever happens.
struct KinsolObjects {
  void* kinsol = nullptr;
  N_Vector z = nullptr, scale = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  ~KinsolObjects() {
    if (kinsol) KINFree(&kinsol);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (scale) N_VDestroy(scale);
    if (z) N_VDestroy(z);
  }
};

// A residual this small (max norm) counts as solved when KINSOL stops on a tiny step.
constexpr double kAcceptedResidual = 1e-6;

}  // namespace

InitialSystem::InitialSystem(const Model& model, const double* p, double t0, SUNContext context)
    : model_(model), p_(p), t0_(t0), context_(context), y_(model.size()), yp_(model.size()) {
  std::vector<double> id(model.size());
  model.differentialIds(id.data());
  for (std::size_t i = 0; i < id.size(); ++i)
    if (id[i] != 0) states_.push_back(i);
}

void InitialSystem::unpack(const double* z) {
  std::copy(z, z + model_.size(), y_.begin());
  for (std::size_t k = 0; k < states_.size(); ++k) yp_[states_[k]] = z[model_.size() + k];
}

int InitialSystem::evaluate(const double* z, double* g) {
  unpack(z);
  ++evaluations_;
  const int flag = model_.residual(t0_, y_.data(), yp_.data(), p_, g);
  if (flag != 0) return flag;
  model_.initialConditions(t0_, y_.data(), yp_.data(), p_, g + model_.size());
  for (std::size_t i = 0; i < size(); ++i)
    if (!std::isfinite(g[i])) return 1;  // KINSOL's line search backs off
  return 0;
}

std::string InitialSystem::solve(double* y, double* yp, long* residualEvaluations) {
  const std::size_t n = size();
  const auto length = static_cast<sunindextype>(n);
  KinsolObjects k;
  k.kinsol = KINCreate(context_);
  k.z = N_VNew_Serial(length, context_);
  k.scale = N_VNew_Serial(length, context_);
  k.matrix = SUNDenseMatrix(length, length, context_);
  k.solver = SUNLinSol_Dense(k.z, k.matrix, context_);
  if (!k.kinsol || !k.z || !k.scale || !k.matrix || !k.solver) return report("KINSOL could not allocate its memory");
  double* z = N_VGetArrayPointer(k.z);
  std::copy(y, y + model_.size(), z);
  for (std::size_t i = 0; i < states_.size(); ++i) z[model_.size() + i] = yp[states_[i]];
  N_VConst(1.0, k.scale);
  int flag = KINInit(k.kinsol, systemCallback, k.z);
  if (flag >= 0) flag = KINSetUserData(k.kinsol, this);
  if (flag >= 0) flag = KINSetLinearSolver(k.kinsol, k.solver, k.matrix);
  if (flag >= 0) flag = KINSetFuncNormTol(k.kinsol, 1e-12);
  if (flag >= 0) flag = KINSetScaledStepTol(k.kinsol, 1e-15);
  if (flag >= 0) flag = KINSetMaxSetupCalls(k.kinsol, 1);  // a fresh Jacobian every iteration: plain Newton
  if (flag >= 0) flag = KINSetNumMaxIters(k.kinsol, 100);
  // KINSOL limits a Newton step to 1000 |u0| (at least 1): from start values of 0 that would stall
  // an initialization whose derivatives are of order 100. The line search is the safeguard.
  if (flag >= 0) flag = KINSetMaxNewtonStep(k.kinsol, 1e300);
  if (flag >= 0) flag = KINSetErrHandlerFn(k.kinsol, [](int, const char*, const char*, char*, void*) {}, nullptr);
  if (flag < 0) return report("KINSOL set-up failed (flag " + std::to_string(flag) + ")");
  flag = KINSol(k.kinsol, k.z, KIN_LINESEARCH, k.scale, k.scale);
  rethrowHeldCallbackError();
  *residualEvaluations += evaluations_;
  std::vector<double> g(n);
  const bool evaluable = evaluate(z, g.data()) == 0;
  double largest = 0;
  for (double r : g) largest = std::max(largest, std::fabs(r));
  if (flag < 0 || !evaluable || (flag == KIN_STEP_LT_STPTOL && largest > kAcceptedResidual))
    return report(std::string("Newton's method (KINSOL) did not converge: ") + KINGetReturnFlagName(flag));
  unpack(z);
  std::copy(y_.begin(), y_.end(), y);
  for (std::size_t i : states_) yp[i] = yp_[i];
  return "";
}

std::string InitialSystem::report(const std::string& error) {
  // The rows that stay largest at the last point KINSOL reached (or the start values).
  std::vector<double> g(size());
  std::vector<double> z(size());
  std::copy(y_.begin(), y_.end(), z.begin());
  for (std::size_t k = 0; k < states_.size(); ++k) z[model_.size() + k] = yp_[states_[k]];
  std::string text = error;
  if (evaluate(z.data(), g.data()) != 0) return text + "\n  the equations cannot be evaluated at the last iterate";
  std::vector<std::size_t> rows(size());
  std::iota(rows.begin(), rows.end(), 0);
  const std::size_t shown = std::min<std::size_t>(5, rows.size());
  std::partial_sort(rows.begin(), rows.begin() + static_cast<long>(shown), rows.end(),
                    [&](std::size_t a, std::size_t b) { return std::fabs(g[a]) > std::fabs(g[b]); });
  text += "\n  largest residuals of the initialization system:";
  for (std::size_t k = 0; k < shown && g[rows[k]] != 0; ++k) {
    const std::size_t row = rows[k];
    const char* source = row < model_.size() ? model_.equationSource(row) : model_.initialConditionSource(row - model_.size());
    char value[32];
    std::snprintf(value, sizeof value, "%.6g", g[row]);
    text += std::string("\n    ") + source + ": residual " + value + (row < model_.size() ? "" : " (initial condition)");
  }
  return text;
}

}  // namespace vmt::runtime
