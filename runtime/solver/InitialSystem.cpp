// See InitialSystem.h.
#include "solver/InitialSystem.h"

#include "solver/CscMatrix.h"
#include "solver/ExternalError.h"
#include "solver/RowScales.h"

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace vmt::runtime {
namespace {

// Called from KINSOL's C code (both callbacks): an external function's error is held and rethrown
// after KINSol.
int systemCallback(N_Vector z, N_Vector g, void* user) try {
  return static_cast<InitialSystem*>(user)->evaluate(N_VGetArrayPointer(z), N_VGetArrayPointer(g));
} catch (...) {
  return holdCallbackError();
}

int jacobianCallback(N_Vector z, N_Vector, SUNMatrix jacobian, void* user, N_Vector, N_Vector) try {
  return static_cast<InitialSystem*>(user)->evaluateJacobian(N_VGetArrayPointer(z), jacobian);
} catch (...) {
  return holdCallbackError();
}

// KINSOL's objects, freed in reverse order of creation whatever happens.
struct KinsolObjects {
  void* kinsol = nullptr;
  N_Vector z = nullptr, unknownScale = nullptr, rowScale = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  ~KinsolObjects() {
    if (kinsol) KINFree(&kinsol);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (rowScale) N_VDestroy(rowScale);
    if (unknownScale) N_VDestroy(unknownScale);
    if (z) N_VDestroy(z);
  }
};

// Stopping tests on scaled quantities (InitialSystem.h): converged when every scaled residual is
// below kScaledResidualTolerance (a change of 1e-10 nominal units), or when the Newton step is
// below kScaledStepTolerance relative to max(|z_j|, nominal_j) (rounding) and every scaled
// residual below kAcceptedScaledResidual. The last also accepts a run that ends otherwise (line
// search or iteration limit) with residuals that small.
constexpr double kScaledResidualTolerance = 1e-10;
constexpr double kScaledStepTolerance = 1e-13;
constexpr double kAcceptedScaledResidual = 1e-6;

}  // namespace

InitialSystem::InitialSystem(const Model& model, ModelData& data, double t0, SUNContext context, bool differenceJacobian,
                             std::size_t denseLimit)
    : model_(model), data_(data), t0_(t0), context_(context), y_(model.size()), yp_(model.size()) {
  std::vector<double> id(model.size());
  model.differentialIds(id.data());
  for (std::size_t i = 0; i < id.size(); ++i)
    if (id[i] != 0) states_.push_back(i);
  unknownScale_.assign(size(), 1.0);
  rowScale_.assign(size(), 1.0);
  analytic_ = model.hasInitialJacobian() && !differenceJacobian;
  // KINSOL differences dense matrices only: without the model's Jacobian the system stays dense.
  dense_ = !analytic_ || size() <= denseLimit;
  if (analytic_) jacobianValues_.assign(model.initialJacobianNonZeros(), 0.0);
  const std::string jacobian = analytic_ ? "analytic Jacobian" : "difference quotients";
  linearSolver_ = dense_ ? "dense (" + jacobian + ")"
                         : "KLU (" + std::to_string(jacobianValues_.size()) + " nonzeros, " + jacobian + ")";
}

void InitialSystem::unpack(const double* z) {
  std::copy(z, z + model_.size(), y_.begin());
  for (std::size_t k = 0; k < states_.size(); ++k) yp_[states_[k]] = z[model_.size() + k];
}

int InitialSystem::evaluate(const double* z, double* g) {
  unpack(z);
  ++evaluations_;
  const int flag = model_.residual(data_, t0_, y_.data(), yp_.data(), g);
  if (flag != 0) return flag;
  model_.initialConditions(data_, t0_, y_.data(), yp_.data(), g + model_.size());
  for (std::size_t i = 0; i < size(); ++i)
    if (!std::isfinite(g[i])) return 1;  // KINSOL's line search backs off
  return 0;
}

int InitialSystem::evaluateJacobian(const double* z, SUNMatrix jacobian) {
  unpack(z);
  const int flag = model_.initialJacobian(data_, t0_, y_.data(), yp_.data(), jacobianValues_.data());
  if (flag != 0) return flag;
  copyCompressedColumns(size(), model_.initialJacobianColumnStarts(), model_.initialJacobianRows(), jacobianValues_.data(), jacobian);
  return 0;
}

void InitialSystem::computeScales(const double* z) {
  const std::size_t n = size();
  const std::size_t m = model_.size();
  const std::vector<double> nominal = nominalMagnitudes(model_, data_);
  std::vector<double> columnNominal(n);
  for (std::size_t j = 0; j < m; ++j) columnNominal[j] = nominal[j];
  for (std::size_t k = 0; k < states_.size(); ++k) columnNominal[m + k] = 1.0;  // derivatives have no nominal
  for (std::size_t j = 0; j < n; ++j) unknownScale_[j] = 1 / columnNominal[j];

  std::vector<double> g(n), largest(n, 0.0);
  if (evaluate(z, g.data()) != 0) return;  // KINSOL reports the failure; unscaled rows meanwhile
  if (analytic_) {
    unpack(z);
    if (model_.initialJacobian(data_, t0_, y_.data(), yp_.data(), jacobianValues_.data()) == 0)
      raiseToLargestEntries(n, model_.initialJacobianColumnStarts(), model_.initialJacobianRows(), jacobianValues_.data(), columnNominal,
                            largest);
  } else {
    // One sweep of forward differences: the dense path costs O(n^2) per Jacobian anyway.
    raiseToLargestDifferences(std::vector<double>(z, z + n), g, columnNominal,
                              [&](const double* at, double* out) { return evaluate(at, out); }, largest);
  }
  rowScale_ = rowScales(largest, g);
}

std::string InitialSystem::solve(double* y, double* yp, long* residualEvaluations) {
  const std::size_t n = size();
  const auto length = static_cast<sunindextype>(n);
  KinsolObjects k;
  k.kinsol = KINCreate(context_);
  k.z = N_VNew_Serial(length, context_);
  k.unknownScale = N_VNew_Serial(length, context_);
  k.rowScale = N_VNew_Serial(length, context_);
  if (dense_) {
    k.matrix = SUNDenseMatrix(length, length, context_);
    if (k.matrix && k.z) k.solver = SUNLinSol_Dense(k.z, k.matrix, context_);
  } else {
    // KLU needs at least one entry to factor: a Jacobian without entries is singular anyway.
    const auto nonZeros = static_cast<sunindextype>(std::max<std::size_t>(1, jacobianValues_.size()));
    k.matrix = SUNSparseMatrix(length, length, nonZeros, CSC_MAT, context_);
    if (k.matrix && k.z) k.solver = SUNLinSol_KLU(k.z, k.matrix, context_);
  }
  if (!k.kinsol || !k.z || !k.unknownScale || !k.rowScale || !k.matrix || !k.solver)
    return report("KINSOL could not allocate its memory");
  double* z = N_VGetArrayPointer(k.z);
  std::copy(y, y + model_.size(), z);
  for (std::size_t i = 0; i < states_.size(); ++i) z[model_.size() + i] = yp[states_[i]];
  computeScales(z);
  std::copy(unknownScale_.begin(), unknownScale_.end(), N_VGetArrayPointer(k.unknownScale));
  std::copy(rowScale_.begin(), rowScale_.end(), N_VGetArrayPointer(k.rowScale));
  int flag = KINInit(k.kinsol, systemCallback, k.z);
  if (flag >= 0) flag = KINSetUserData(k.kinsol, this);
  if (flag >= 0) flag = KINSetLinearSolver(k.kinsol, k.solver, k.matrix);
  if (flag >= 0 && analytic_) flag = KINSetJacFn(k.kinsol, jacobianCallback);
  if (flag >= 0) flag = KINSetFuncNormTol(k.kinsol, kScaledResidualTolerance);
  if (flag >= 0) flag = KINSetScaledStepTol(k.kinsol, kScaledStepTolerance);
  if (flag >= 0) flag = KINSetMaxSetupCalls(k.kinsol, 1);  // a fresh Jacobian every iteration: plain Newton
  if (flag >= 0) flag = KINSetNumMaxIters(k.kinsol, 100);
  // KINSOL limits a Newton step to 1000 |u0| (at least 1): from start values of 0 that would stall
  // an initialization whose derivatives are of order 100. The line search is the safeguard.
  if (flag >= 0) flag = KINSetMaxNewtonStep(k.kinsol, 1e300);
  if (flag >= 0) flag = KINSetErrHandlerFn(k.kinsol, [](int, const char*, const char*, char*, void*) {}, nullptr);
  if (flag < 0) return report("KINSOL set-up failed (flag " + std::to_string(flag) + ")");
  flag = KINSol(k.kinsol, k.z, KIN_LINESEARCH, k.unknownScale, k.rowScale);
  rethrowHeldCallbackError();
  *residualEvaluations += evaluations_;
  std::vector<double> g(n);
  const bool evaluable = evaluate(z, g.data()) == 0;
  double largest = 0;
  for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, std::fabs(g[i]) * rowScale_[i]);
  const bool converged = flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK;
  if (!evaluable || (!converged && !(largest <= kAcceptedScaledResidual)))
    return report(std::string("Newton's method (KINSOL) did not converge: ") + KINGetReturnFlagName(flag));
  unpack(z);
  std::copy(y_.begin(), y_.end(), y);
  for (std::size_t i : states_) yp[i] = yp_[i];
  return "";
}

std::string InitialSystem::report(const std::string& error) {
  // The rows whose scaled residuals stay largest at the last point KINSOL reached (or the start
  // values): scaled, a pressure row in Pa and a displacement row in m compare fairly.
  std::vector<double> g(size());
  std::vector<double> z(size());
  std::copy(y_.begin(), y_.end(), z.begin());
  for (std::size_t k = 0; k < states_.size(); ++k) z[model_.size() + k] = yp_[states_[k]];
  std::string text = error;
  if (evaluate(z.data(), g.data()) != 0) return text + "\n  the equations cannot be evaluated at the last iterate";
  auto scaled = [&](std::size_t row) { return std::fabs(g[row]) * rowScale_[row]; };
  std::vector<std::size_t> rows(size());
  std::iota(rows.begin(), rows.end(), 0);
  const std::size_t shown = std::min<std::size_t>(5, rows.size());
  std::partial_sort(rows.begin(), rows.begin() + static_cast<long>(shown), rows.end(),
                    [&](std::size_t a, std::size_t b) { return scaled(a) > scaled(b); });
  text += "\n  largest scaled residuals of the initialization system:";
  for (std::size_t k = 0; k < shown && g[rows[k]] != 0; ++k) {
    const std::size_t row = rows[k];
    const char* source = row < model_.size() ? model_.equationSource(row) : model_.initialConditionSource(row - model_.size());
    char value[64];
    std::snprintf(value, sizeof value, "%.6g (scaled %.3g)", g[row], scaled(row));
    text += std::string("\n    ") + source + ": residual " + value + (row < model_.size() ? "" : " (initial condition)");
  }
  return text;
}

}  // namespace vmt::runtime
