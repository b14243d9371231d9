// An independent check of a model's analytic Jacobian (Model::hasJacobian) against central
// differences of its residual, for tests and for users who suspect a wrong derivative.
//
// At the start values, each entry moved by a small, entry-dependent amount (so that no derivative
// vanishes only because a value is 0), J = dF/dy + cj dF/dy' with cj = 1 is differenced column by
// column, F(y + h e_j, y' + cj h e_j) - F(y - h e_j, y' - cj h e_j) over 2h with
// h = 1e-6 (1 + |y_j|). Every entry, in the pattern or not, must agree within
// 1e-5 (1 + |J_ij|) (central differences are accurate to O(h^2) relative to the second
// derivatives).
#pragma once

#include "solver/Model.h"

#include <string>

namespace vmt::runtime {

struct JacobianCheckResult {
  bool passed = true;
  std::size_t entries = 0;  // entries compared (the whole matrix)
  double largestDeviation = 0;
  std::string report;       // one line per failing entry (at most 10), or a summary
};

JacobianCheckResult checkJacobian(const Model& model, const double* p, double t);

}  // namespace vmt::runtime
