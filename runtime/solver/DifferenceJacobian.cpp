// See DifferenceJacobian.h.
#include "solver/DifferenceJacobian.h"

#include "solver/IdaSession.h"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace vmt::runtime {

DifferenceJacobian::DifferenceJacobian(Storage storage, const Model& model, ModelData& data, double t,
                                       const double* y, const double* yp, long* residualEvaluations)
    : storage_(storage), model_(model), data_(data), residualEvaluations_(residualEvaluations), size_(model.size()) {
  std::vector<std::vector<std::int64_t>> columns(size_);
  for (std::size_t j = 0; j < size_; ++j) {
    if (storage == Storage::Dense)
      for (std::size_t i = 0; i < size_; ++i) columns[j].push_back(static_cast<std::int64_t>(i));
    else
      columns[j].push_back(static_cast<std::int64_t>(j));  // the diagonal, for KLU's pivoting
  }
  if (storage == Storage::Sparse) probe(t, y, yp, /*required=*/true, columns);

  // The displaced point: every entry moved by a small, entry-dependent amount (a low-discrepancy
  // sequence, so runs are reproducible).
  std::vector<double> displacedY(y, y + size_), displacedYp(yp, yp + size_);
  for (std::size_t k = 0; k < size_; ++k) {
    const double fraction = 0.5 + 0.5 * std::fmod(0.6180339887498949 * static_cast<double>(k + 1), 1.0);
    displacedY[k] += 1e-3 * fraction * (1e-3 + std::fabs(y[k]));
    displacedYp[k] += 1e-3 * fraction * (1e-3 + std::fabs(yp[k]));
  }
  if (storage == Storage::Sparse) probe(t, displacedY.data(), displacedYp.data(), /*required=*/false, columns);

  columnStart_.assign(1, 0);
  for (auto& rows : columns) {
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    rows_.insert(rows_.end(), rows.begin(), rows.end());
    columnStart_.push_back(static_cast<std::int64_t>(rows_.size()));
  }
  color();
  increments_.resize(size_);
  weights_.resize(size_);
  retry_.resize(size_);
}

// Adds to columns[j] every row whose residual moves when y_j and y'_j move. The two perturbations
// have different scales so that dF/dy_j and dF/dy'_j cannot cancel. A `required` point (the start
// values) must be evaluable; the displaced point may fail (a model defined only near its start values), in which
// case it contributes nothing.
void DifferenceJacobian::probe(double t, const double* y, const double* yp, bool required,
                           std::vector<std::vector<std::int64_t>>& columns) {
  std::vector<double> base(size_), perturbed(size_), yWork(y, y + size_), ypWork(yp, yp + size_);
  ++*residualEvaluations_;
  if (model_.residual(data_, t, y, yp, base.data()) != 0) {
    if (!required) return;
    throw SolverError("the residual fails at the start values (probing the Jacobian sparsity)");
  }
  for (std::size_t j = 0; j < size_; ++j) {
    const double delta = 1e-6 * (1.0 + std::fabs(y[j]));
    yWork[j] += delta;
    ypWork[j] += 0.7310585786300049 * delta;
    ++*residualEvaluations_;
    const int flag = model_.residual(data_, t, yWork.data(), ypWork.data(), perturbed.data());
    yWork[j] = y[j];
    ypWork[j] = yp[j];
    if (flag != 0) {
      if (!required) continue;
      throw SolverError("the residual fails when unknown " + std::to_string(j) +
                        " is perturbed by 1e-6 (probing the Jacobian sparsity)");
    }
    for (std::size_t i = 0; i < size_; ++i)
      if (perturbed[i] != base[i]) columns[j].push_back(static_cast<std::int64_t>(i));
  }
}

// Greedy distance-2 coloring in column order: a column takes the smallest color not used by any
// column sharing a row with it.
void DifferenceJacobian::color() {
  std::vector<std::vector<std::size_t>> rowColumns(size_);
  for (std::size_t j = 0; j < size_; ++j)
    for (auto k = columnStart_[j]; k < columnStart_[j + 1]; ++k) rowColumns[static_cast<std::size_t>(rows_[k])].push_back(j);

  constexpr std::size_t uncolored = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> columnColor(size_, uncolored), forbiddenBy(size_ + 1, uncolored);
  std::size_t colorCount = 0;
  for (std::size_t j = 0; j < size_; ++j) {
    for (auto k = columnStart_[j]; k < columnStart_[j + 1]; ++k)
      for (std::size_t other : rowColumns[static_cast<std::size_t>(rows_[k])])
        if (columnColor[other] != uncolored) forbiddenBy[columnColor[other]] = j;
    std::size_t c = 0;
    while (forbiddenBy[c] == j) ++c;
    columnColor[j] = c;
    colorCount = std::max(colorCount, c + 1);
  }
  colorStart_.assign(colorCount + 1, 0);
  for (std::size_t c : columnColor) ++colorStart_[c + 1];
  for (std::size_t c = 0; c < colorCount; ++c) colorStart_[c + 1] += colorStart_[c];
  colorColumns_.resize(size_);
  std::vector<std::size_t> next(colorStart_.begin(), colorStart_.end() - 1);
  for (std::size_t j = 0; j < size_; ++j) colorColumns_[next[columnColor[j]]++] = j;
}

int DifferenceJacobian::evaluate(double t, double cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix J, void* ida,
                                 N_Vector scratch1, N_Vector scratch2, N_Vector scratch3) {
  Point point{t, cj, 0.0, N_VGetArrayPointer(y), N_VGetArrayPointer(yp), N_VGetArrayPointer(r),
              N_VGetArrayPointer(scratch2), N_VGetArrayPointer(scratch3), N_VGetArrayPointer(scratch1), nullptr};
  IDAGetCurrentStep(ida, &point.step);
  IDAGetErrWeights(ida, scratch1);
  std::copy_n(N_VGetArrayPointer(scratch1), size_, weights_.begin());
  std::copy_n(point.y, size_, point.yWork);
  std::copy_n(point.yp, size_, point.ypWork);

  // Entry e of the pattern is values[e] in CSC storage and values[column * size + row] dense (a
  // full pattern, column-major: the same index). The CSC structure is rewritten on every call:
  // IDA zeroes the whole matrix (SUNMatZero) first.
  point.values = storage_ == Storage::Dense ? SUNDenseMatrix_Data(J) : SUNSparseMatrix_Data(J);
  if (storage_ == Storage::Sparse) {
    std::copy(columnStart_.begin(), columnStart_.end(), SUNSparseMatrix_IndexPointers(J));
    std::copy(rows_.begin(), rows_.end(), SUNSparseMatrix_IndexValues(J));
  }

  for (std::size_t c = 0; c + 1 < colorStart_.size(); ++c) {
    for (std::size_t k = colorStart_[c]; k < colorStart_[c + 1]; ++k) retry_[colorColumns_[k]] = 1;
    if (const int flag = differenceColumns(c, /*robust=*/false, point); flag != 0) return flag;
    // A column whose differences all vanish lost its increment to rounding (y_j = 0 beside O(1)
    // terms with a tiny absolute tolerance): redo it with IDA's larger increment.
    bool anyLost = false;
    for (std::size_t k = colorStart_[c]; k < colorStart_[c + 1]; ++k) {
      const std::size_t j = colorColumns_[k];
      retry_[j] = std::all_of(point.values + columnStart_[j], point.values + columnStart_[j + 1],
                              [](double v) { return v == 0; });
      anyLost = anyLost || retry_[j];
    }
    if (anyLost)
      if (const int flag = differenceColumns(c, /*robust=*/true, point); flag != 0) return flag;
  }
  return 0;
}

// The columns of color c marked in retry_, from one residual evaluation. Increments: the small
// rule (sqrt(eps) max(|y_j|, |h y'_j|, 1/ewt_j)), or with `robust` IDA's own
// (max(sqrt(eps) max(|y_j|, |h y'_j|), 1/ewt_j)); the sign follows h y'_j like IDA's.
int DifferenceJacobian::differenceColumns(std::size_t c, bool robust, Point& point) {
  const double sqrtEpsilon = std::sqrt(std::numeric_limits<double>::epsilon());
  for (std::size_t k = colorStart_[c]; k < colorStart_[c + 1]; ++k) {
    const std::size_t j = colorColumns_[k];
    if (!retry_[j]) continue;
    const double size = std::max(std::fabs(point.y[j]), std::fabs(point.step * point.yp[j]));
    double increment = robust ? std::max(sqrtEpsilon * size, 1.0 / weights_[j])
                              : sqrtEpsilon * std::max(size, 1.0 / weights_[j]);
    if (point.step * point.yp[j] < 0) increment = -increment;
    increment = (point.y[j] + increment) - point.y[j];  // the increment actually representable
    increments_[j] = increment;
    point.yWork[j] += increment;
    point.ypWork[j] += point.cj * increment;
  }
  ++*residualEvaluations_;
  const int flag = model_.residual(data_, point.t, point.yWork, point.ypWork, point.perturbed);
  for (std::size_t k = colorStart_[c]; k < colorStart_[c + 1]; ++k) {
    const std::size_t j = colorColumns_[k];
    if (!retry_[j]) continue;
    for (auto e = columnStart_[j]; e < columnStart_[j + 1]; ++e)
      point.values[e] = (point.perturbed[rows_[e]] - point.r[rows_[e]]) / increments_[j];
    point.yWork[j] = point.y[j];
    point.ypWork[j] = point.yp[j];
  }
  return flag;
}

}  // namespace vmt::runtime
