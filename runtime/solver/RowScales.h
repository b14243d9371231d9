// Scales that make residuals written in different units comparable: row i of g(z) is measured in
// units of its largest entry max_j |dg_i/dz_j| nominal_j at a point, i.e. a scaled residual is the
// change of the unknowns, in nominal units, that the row stands for. A row that does not move at
// the point is measured against its own size there (1 if that is 0 too). Used by the
// initialization system's stopping tests and by the failure reports of initialization.
#pragma once

#include "solver/Model.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace vmt::runtime {

// |nominal| of each y (Model::nominalValues), 1 where the model gives none or 0 (as the tolerances).
std::vector<double> nominalMagnitudes(const Model& model, const ModelData& data);

// Raises largest[i] to |J_ij| nominal[j] for every entry of the CSC Jacobian (rows of column j in
// rows[starts[j] .. starts[j + 1])).
void raiseToLargestEntries(std::size_t columns, const int* starts, const int* rows, const double* values,
                           const std::vector<double>& nominal, std::vector<double>& largest);

// The same from forward differences of `evaluate` (which fills g at a point, 0 on success) at z,
// where g = evaluate(z): one evaluation per column, each moved by 1e-7 max(|z_j|, nominal_j).
void raiseToLargestDifferences(const std::vector<double>& z, const std::vector<double>& g, const std::vector<double>& nominal,
                               const std::function<int(const double*, double*)>& evaluate, std::vector<double>& largest);

// 1 / the size of each row: its largest entry, else |g_i|, else 1.
std::vector<double> rowScales(const std::vector<double>& largest, const std::vector<double>& g);

}  // namespace vmt::runtime
