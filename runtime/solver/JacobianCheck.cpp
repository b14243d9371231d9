// See JacobianCheck.h.
#include "solver/JacobianCheck.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace vmt::runtime {

JacobianCheckResult checkJacobian(const Model& model, const double* p, double t) {
  JacobianCheckResult result;
  const std::size_t n = model.size();
  if (!model.hasJacobian()) {
    result.report = "the model has no analytic Jacobian (the runtime differences its residual): nothing to check";
    return result;
  }
  std::vector<double> y(n), yp(n);
  model.startValues(p, y.data(), yp.data());
  for (std::size_t k = 0; k < n; ++k) {
    const double fraction = 0.5 + 0.5 * std::fmod(0.6180339887498949 * static_cast<double>(k + 1), 1.0);
    y[k] += 1e-2 * fraction * (1e-2 + std::fabs(y[k]));
    yp[k] += 1e-2 * fraction * (1e-2 + std::fabs(yp[k]));
  }
  const double cj = 1.0;
  std::vector<double> values(model.jacobianNonZeros());
  if (model.jacobian(t, y.data(), yp.data(), p, cj, values.data()) != 0) {
    result.passed = false;
    result.report = "the Jacobian cannot be evaluated at the check point";
    return result;
  }
  std::vector<double> dense(n * n, 0.0);  // column-major
  const int* starts = model.jacobianColumnStarts();
  const int* rows = model.jacobianRows();
  for (std::size_t j = 0; j < n; ++j)
    for (int k = starts[j]; k < starts[j + 1]; ++k) dense[j * n + static_cast<std::size_t>(rows[k])] = values[static_cast<std::size_t>(k)];

  std::vector<double> plus(n), minus(n), yWork(y), ypWork(yp);
  int failures = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const double h = 1e-6 * (1 + std::fabs(y[j]));
    yWork[j] = y[j] + h;
    ypWork[j] = yp[j] + cj * h;
    const int a = model.residual(t, yWork.data(), ypWork.data(), p, plus.data());
    yWork[j] = y[j] - h;
    ypWork[j] = yp[j] - cj * h;
    const int b = model.residual(t, yWork.data(), ypWork.data(), p, minus.data());
    yWork[j] = y[j];
    ypWork[j] = yp[j];
    if (a != 0 || b != 0) {
      result.passed = false;
      result.report += "the residual fails next to the check point (column " + std::to_string(j) + ")\n";
      return result;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double difference = (plus[i] - minus[i]) / (2 * h);
      const double analytic = dense[j * n + i];
      const double deviation = std::fabs(analytic - difference) / (1 + std::fabs(analytic));
      ++result.entries;
      if (deviation > result.largestDeviation) result.largestDeviation = deviation;
      if (deviation <= 1e-5) continue;
      result.passed = false;
      if (++failures > 10) continue;
      char line[200];
      std::snprintf(line, sizeof line, "row %zu (%s), column %zu: analytic %.10g, differences %.10g\n", i,
                    model.equationSource(i), j, analytic, difference);
      result.report += line;
    }
  }
  char summary[160];
  std::snprintf(summary, sizeof summary, "%zu entries (%zu in the pattern), largest relative deviation %.3g", result.entries,
                values.size(), result.largestDeviation);
  result.report += summary;
  return result;
}

}  // namespace vmt::runtime
