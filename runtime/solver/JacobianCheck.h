// An independent check of a model's analytic Jacobian (Model::hasJacobian) against central
// differences of its residual, for tests and for users who suspect a wrong derivative.
//
// At the start values, each entry moved by a small, entry-dependent amount of the order of 1e-4
// of its nominal value (Model::nominalValues, else 1; so that no derivative vanishes only because
// a value is 0), J = dF/dy + cj dF/dy' with cj = 1 is differenced column by column,
// F(y + h e_j, y' + cj h e_j) - F(y - h e_j, y' - cj h e_j) over 2h with
// h = 1e-6 (|y_j| + nominal_j), and for the entries that disagree again with 100 h and 10^4 h
// (rounding, in a row much larger than the entry) and h / 100 (truncation). Every entry, in the
// pattern or not, must agree within 1e-5 (1 + |J_ij|) plus the rounding error of the residual
// values, 10 eps (|F_i(+)| + |F_i(-)|) / 2h, at one of the steps (central differences are accurate
// to O(h^2) relative to the second derivatives).
//
// checkInitialJacobian does the same for the Jacobian of the initialization system
// (Model::initialJacobian): [F; C] differenced by y and by the states' y' separately.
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

JacobianCheckResult checkJacobian(const Model& model, ModelData& data, double t);
JacobianCheckResult checkInitialJacobian(const Model& model, ModelData& data, double t);

}  // namespace vmt::runtime
