// See RowScales.h.
#include "solver/RowScales.h"

#include <algorithm>
#include <cmath>

namespace vmt::runtime {

std::vector<double> nominalMagnitudes(const Model& model, const ModelData& data) {
  std::vector<double> nominal(model.size(), 1.0);
  if (model.nominalValues(data, nominal.data()))
    for (double& value : nominal) value = value != 0 && std::isfinite(value) ? std::fabs(value) : 1.0;
  return nominal;
}

void raiseToLargestEntries(std::size_t columns, const int* starts, const int* rows, const double* values,
                           const std::vector<double>& nominal, std::vector<double>& largest) {
  for (std::size_t j = 0; j < columns; ++j)
    for (int k = starts[j]; k < starts[j + 1]; ++k) {
      double& entry = largest[static_cast<std::size_t>(rows[k])];
      entry = std::max(entry, std::fabs(values[k]) * nominal[j]);
    }
}

void raiseToLargestDifferences(const std::vector<double>& z, const std::vector<double>& g, const std::vector<double>& nominal,
                               const std::function<int(const double*, double*)>& evaluate, std::vector<double>& largest) {
  std::vector<double> moved(z), shifted(g.size());
  for (std::size_t j = 0; j < z.size(); ++j) {
    const double step = 1e-7 * std::max(std::fabs(z[j]), nominal[j]);
    moved[j] = z[j] + step;
    if (evaluate(moved.data(), shifted.data()) == 0)
      for (std::size_t i = 0; i < g.size(); ++i) largest[i] = std::max(largest[i], std::fabs(shifted[i] - g[i]) / step * nominal[j]);
    moved[j] = z[j];
  }
}

std::vector<double> rowScales(const std::vector<double>& largest, const std::vector<double>& g) {
  std::vector<double> scales(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double size = largest[i] > 0 && std::isfinite(largest[i]) ? largest[i] : std::fabs(g[i]);
    scales[i] = size > 0 && std::isfinite(size) ? 1 / size : 1.0;
  }
  return scales;
}

}  // namespace vmt::runtime
