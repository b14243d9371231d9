// The iteration matrix J = dF/dy + cj dF/dy' by (colored) finite differences, dense or sparse.
//
// IDA's built-in difference quotient perturbs y_j by max(sqrt(eps) max(|y_j|, |h y'_j|), 1/ewt_j),
// i.e. by the whole absolute tolerance when y_j is small. On Robertson's problem (y2 ~ 1e-11 with
// atol 1e-6) that makes the Jacobian of the quadratic term wrong enough to cost 100 times the
// steps and a wrong y1 after t = 1e8. Here the increment is sqrt(eps) max(|y_j|, |h y'_j|, 1/ewt_j)
// (the rule of OpenModelica's IDA Jacobian, 1/ewt_j as the typical size), which reproduces the
// analytic-Jacobian run of idaRoberts_dns. That increment can drown in rounding (y_j = 0 next to
// O(1) terms, tiny atol); a column whose differences all vanish is redone with IDA's increment.
// The same code serves the dense solver (every column its own color) and KLU.
//
// The Model interface gives no sparsity pattern and no Jacobian, so for KLU the pattern is found
// by probing: column j holds the rows whose residual changes when y_j and y'_j are
// perturbed. Probing happens at two points, the start values and the start values with every
// entry slightly displaced, because a structural entry can vanish at one point (d(y2*y3)/dy2 = 0
// while y3 = 0). Cost: 2N residual evaluations once, O(N^2) for dense-ish residuals; an entry that
// is zero at both points is still missed, which makes J inexact (Newton converges more slowly, or
// not at all). The structural pattern or an analytic Jacobian from vmtc replaces this.
//
// Columns that share no row get one color (greedy distance-2 coloring) and are perturbed together,
// so one Jacobian costs one residual evaluation per color: 2 or 3 for a banded cascade. The
// increment of a column is applied to y_j and, times cj, to y'_j, which yields the column of
// dF/dy + cj dF/dy' directly.
#pragma once

#include "solver/Model.h"

#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <cstdint>
#include <vector>

namespace vmt::runtime {

class DifferenceJacobian {
 public:
  enum class Storage { Dense, Sparse };

  // Sparse: probes the pattern at (t, y, yp); throws SolverError if the residual fails at the start
  // values. Dense: every entry, no probing.
  DifferenceJacobian(Storage storage, const Model& model, ModelData& data, double t, const double* y,
                     const double* yp, long* residualEvaluations);

  std::size_t nonZeros() const { return rows_.size(); }
  std::size_t colors() const { return colorStart_.size() - 1; }

  // Fills J (SUNDenseMatrix or CSC SUNSparseMatrix, as constructed) at (t, y, yp) where r = F(t, y, yp); IDA's error weights and step come
  // from `ida`. Returns the residual's flag (0, > 0 recoverable, < 0 fatal). No allocation.
  int evaluate(double t, double cj, N_Vector y, N_Vector yp, N_Vector r, SUNMatrix J, void* ida,
               N_Vector scratch1, N_Vector scratch2, N_Vector scratch3);

 private:
  void probe(double t, const double* y, const double* yp, bool required,
             std::vector<std::vector<std::int64_t>>& columns);
  void color();
  struct Point {
    double t, cj, step;
    const double *y, *yp, *r;
    double *yWork, *ypWork, *perturbed, *values;
  };
  int differenceColumns(std::size_t color, bool robust, Point& point);

  Storage storage_;
  const Model& model_;
  ModelData& data_;
  long* residualEvaluations_;
  std::size_t size_;
  // CSC pattern: rows_[columnStart_[j] .. columnStart_[j+1]) are the rows of column j, sorted.
  std::vector<std::int64_t> columnStart_, rows_;
  // Columns grouped by color: colorColumns_[colorStart_[c] .. colorStart_[c+1]).
  std::vector<std::size_t> colorStart_, colorColumns_;
  std::vector<double> increments_, weights_;
  std::vector<char> retry_;  // per column: difference it in this pass
};

}  // namespace vmt::runtime
