// See JacobianCheck.h.
#include "solver/JacobianCheck.h"

#include "solver/RowScales.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <vector>

namespace vmt::runtime {
namespace {

// The start values, each entry of y moved by a small, entry-dependent amount relative to its
// nominal (a nanometre stays a nanometre), each of y' relative to 1.
void checkPoint(const Model& model, const ModelData& data, const std::vector<double>& nominal, std::vector<double>& y,
                std::vector<double>& yp) {
  const std::size_t n = model.size();
  y.assign(n, 0.0);
  yp.assign(n, 0.0);
  model.startValues(data, y.data(), yp.data());
  for (std::size_t k = 0; k < n; ++k) {
    const double fraction = 0.5 + 0.5 * std::fmod(0.6180339887498949 * static_cast<double>(k + 1), 1.0);
    y[k] += 1e-2 * fraction * (1e-2 * nominal[k] + std::fabs(y[k]));
    yp[k] += 1e-2 * fraction * (1e-2 + std::fabs(yp[k]));  // derivatives have no nominal
  }
}

// A function of `columns` unknowns with `rows` values: evaluate(j, h, out) fills the function at
// the check point with unknown j moved by h (returns 0, or the model's failure flag).
struct Differenced {
  std::size_t rows, columns;
  std::function<double(std::size_t)> magnitude;  // of unknown j: |value| + nominal; the step is 1e-6 of it
  std::function<int(std::size_t, double, double*)> evaluate;
  std::function<const char*(std::size_t)> source;  // of row i
};

// Every entry of the CSC Jacobian (values in the order of `starts`, `rowsOf`) against central
// differences.
JacobianCheckResult compare(const Differenced& f, const int* starts, const int* rowsOf, const std::vector<double>& values) {
  JacobianCheckResult result;
  const std::size_t n = f.rows;
  std::vector<double> dense(n * f.columns, 0.0);  // column-major
  for (std::size_t j = 0; j < f.columns; ++j)
    for (int k = starts[j]; k < starts[j + 1]; ++k) dense[j * n + static_cast<std::size_t>(rowsOf[k])] = values[static_cast<std::size_t>(k)];
  // Where a residual is large against an entry (a row of 1e9 Pa/s with an entry 1), rounding
  // drowns the differences at the first step; where it is strongly curved, truncation does. An
  // entry agrees when the differences with steps h, 100 h, 10^4 h or h / 100 agree with it, up to
  // the rounding error of the residual values (10 eps |F_i| / h).
  constexpr double kSteps[] = {1.0, 1e2, 1e4, 1e-2};
  std::vector<double> plus(n), minus(n), best(n);
  int failures = 0;
  for (std::size_t j = 0; j < f.columns; ++j) {
    std::fill(best.begin(), best.end(), std::numeric_limits<double>::infinity());
    std::vector<double> closest(n, 0.0);  // the differences closest to the analytic entry
    bool allAgree = false;
    for (double factor : kSteps) {
      if (allAgree) break;
      const double h = 1e-6 * factor * f.magnitude(j);
      if (f.evaluate(j, h, plus.data()) != 0 || f.evaluate(j, -h, minus.data()) != 0) {
        result.passed = false;
        result.report += "the residual fails next to the check point (column " + std::to_string(j) + ")\n";
        return result;
      }
      allAgree = true;
      for (std::size_t i = 0; i < n; ++i) {
        const double difference = (plus[i] - minus[i]) / (2 * h);
        // What rounding of the two residual values alone makes of the difference quotient.
        const double rounding = 10 * std::numeric_limits<double>::epsilon() * (std::fabs(plus[i]) + std::fabs(minus[i])) / (2 * h);
        const double deviation = std::max(0.0, std::fabs(dense[j * n + i] - difference) - rounding) / (1 + std::fabs(dense[j * n + i]));
        if (deviation < best[i]) {
          best[i] = deviation;
          closest[i] = difference;
        }
        allAgree = allAgree && best[i] <= 1e-5;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      ++result.entries;
      if (best[i] > result.largestDeviation) result.largestDeviation = best[i];
      if (best[i] <= 1e-5) continue;
      result.passed = false;
      if (++failures > 10) continue;
      char line[200];
      std::snprintf(line, sizeof line, "row %zu (%s), column %zu: analytic %.10g, differences %.10g\n", i, f.source(i), j,
                    dense[j * n + i], closest[i]);
      result.report += line;
    }
  }
  char summary[160];
  std::snprintf(summary, sizeof summary, "%zu entries (%zu in the pattern), largest relative deviation %.3g", result.entries,
                values.size(), result.largestDeviation);
  result.report += summary;
  return result;
}

JacobianCheckResult unevaluable() {
  JacobianCheckResult result;
  result.passed = false;
  result.report = "the Jacobian cannot be evaluated at the check point";
  return result;
}

}  // namespace

JacobianCheckResult checkJacobian(const Model& model, ModelData& data, double t) {
  if (!model.hasJacobian()) {
    JacobianCheckResult result;
    result.report = "the model has no analytic Jacobian (the runtime differences its residual): nothing to check";
    return result;
  }
  const std::size_t n = model.size();
  const std::vector<double> nominal = nominalMagnitudes(model, data);
  std::vector<double> y, yp;
  checkPoint(model, data, nominal, y, yp);
  const double cj = 1.0;
  std::vector<double> values(model.jacobianNonZeros());
  if (model.jacobian(data, t, y.data(), yp.data(), cj, values.data()) != 0) return unevaluable();
  std::vector<double> yWork(y), ypWork(yp);
  const Differenced residual{n, n, [&](std::size_t j) { return std::fabs(y[j]) + nominal[j]; },
                             [&](std::size_t j, double h, double* out) {
                               yWork[j] = y[j] + h;
                               ypWork[j] = yp[j] + cj * h;
                               const int flag = model.residual(data, t, yWork.data(), ypWork.data(), out);
                               yWork[j] = y[j];
                               ypWork[j] = yp[j];
                               return flag;
                             },
                             [&](std::size_t i) { return model.equationSource(i); }};
  return compare(residual, model.jacobianColumnStarts(), model.jacobianRows(), values);
}

JacobianCheckResult checkInitialJacobian(const Model& model, ModelData& data, double t) {
  if (model.initialConditionCount() == 0) {
    JacobianCheckResult result;
    result.report = "the model has no initialization system (its states keep their start values): nothing to check";
    return result;
  }
  if (!model.hasInitialJacobian()) {
    JacobianCheckResult result;
    result.report = "the model has no analytic Jacobian of its initialization system (the runtime differences it): nothing to check";
    return result;
  }
  const std::size_t n = model.size();
  std::vector<double> id(n);
  model.differentialIds(id.data());
  std::vector<std::size_t> states;
  for (std::size_t i = 0; i < n; ++i)
    if (id[i] != 0) states.push_back(i);
  const std::vector<double> nominal = nominalMagnitudes(model, data);
  std::vector<double> y, yp;
  checkPoint(model, data, nominal, y, yp);
  std::vector<double> values(model.initialJacobianNonZeros());
  if (model.initialJacobian(data, t, y.data(), yp.data(), values.data()) != 0) return unevaluable();
  // Unknown j < n is y_j, unknown n + k the derivative of the k-th state.
  auto entry = [&](std::size_t j) -> double& { return j < n ? y[j] : yp[states[j - n]]; };
  const std::size_t size = n + states.size();
  const Differenced system{size, size, [&](std::size_t j) { return std::fabs(entry(j)) + (j < n ? nominal[j] : 1.0); },
                           [&](std::size_t j, double h, double* out) {
                             const double kept = entry(j);
                             entry(j) = kept + h;
                             int flag = model.residual(data, t, y.data(), yp.data(), out);
                             if (flag == 0) model.initialConditions(data, t, y.data(), yp.data(), out + n);
                             entry(j) = kept;
                             return flag;
                           },
                           [&](std::size_t i) { return i < n ? model.equationSource(i) : model.initialConditionSource(i - n); }};
  return compare(system, model.initialJacobianColumnStarts(), model.initialJacobianRows(), values);
}

}  // namespace vmt::runtime
