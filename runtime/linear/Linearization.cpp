#include "linear/Linearization.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <cstdio>
#include <stdexcept>

namespace vmt::linear {
namespace {

constexpr double kPi = 3.14159265358979323846;

// d f / d value by central differences, f writing `size` values; `value` is restored.
template <typename Evaluate>
Eigen::VectorXd centralDifference(double& value, Eigen::Index size, Evaluate&& evaluate) {
  const double kept = value, h = 1e-6 * std::max(1.0, std::fabs(value));
  Eigen::VectorXd plus(size), minus(size);
  value = kept + h;
  evaluate(plus);
  value = kept - h;
  evaluate(minus);
  value = kept;
  return (plus - minus) / (2 * h);
}

}  // namespace

LinearSystem linearize(const runtime::Model& model, runtime::ModelData& data, double t, const std::vector<double>& x,
                       const std::vector<double>& xp, const std::vector<std::size_t>& inputs, const runtime::OutputSelection& selection,
                       const std::vector<runtime::OutputSelection::Signal>& outputs) {
  const auto n = static_cast<Eigen::Index>(model.size());
  LinearSystem s;
  std::vector<double> y = x, yp = xp, r(model.size());
  auto residualInto = [&](Eigen::VectorXd& out) {
    if (model.residual(data, t, y.data(), yp.data(), r.data()) != 0) throw std::runtime_error("the residual cannot be evaluated at the operating point");
    out = Eigen::Map<Eigen::VectorXd>(r.data(), n);
  };
  if (model.hasJacobian()) {
    // J = dF/dx + cj dF/dx' in the model's CSC order, at cj = 0 and cj = 1.
    std::vector<double> j0(model.jacobianNonZeros()), j1(model.jacobianNonZeros());
    if (model.jacobian(data, t, x.data(), xp.data(), 0.0, j0.data()) != 0 || model.jacobian(data, t, x.data(), xp.data(), 1.0, j1.data()) != 0)
      throw std::runtime_error("the Jacobian cannot be evaluated at the operating point");
    s.A = Eigen::MatrixXd::Zero(n, n);
    s.E = Eigen::MatrixXd::Zero(n, n);
    const int* starts = model.jacobianColumnStarts();
    const int* rows = model.jacobianRows();
    for (Eigen::Index c = 0; c < n; ++c) {
      for (int k = starts[c]; k < starts[c + 1]; ++k) {
        const auto entry = static_cast<std::size_t>(k);
        s.A(rows[k], c) = -j0[entry];
        s.E(rows[k], c) = j1[entry] - j0[entry];
      }
    }
  } else {
    s.A.resize(n, n);
    s.E.resize(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      s.A.col(j) = -centralDifference(y[static_cast<std::size_t>(j)], n, residualInto);
      s.E.col(j) = centralDifference(yp[static_cast<std::size_t>(j)], n, residualInto);
    }
  }
  // Inputs are parameters: B = -dF/du, D = dy/du; C = dy/dx.
  std::vector<double> all(model.outputCount());
  auto outputsInto = [&](Eigen::VectorXd& out) {
    model.outputs(data, t, y.data(), xp.data(), all.data());
    for (std::size_t k = 0; k < outputs.size(); ++k) out[static_cast<Eigen::Index>(k)] = selection.value(outputs[k], all.data());
  };
  const auto m = static_cast<Eigen::Index>(outputs.size()), u = static_cast<Eigen::Index>(inputs.size());
  s.B.resize(n, u);
  s.D.resize(m, u);
  s.C.resize(m, n);
  for (Eigen::Index k = 0; k < u; ++k) {
    double& value = data.parameters[inputs[static_cast<std::size_t>(k)]];
    s.B.col(k) = -centralDifference(value, n, residualInto);
    s.D.col(k) = centralDifference(value, m, outputsInto);
  }
  for (Eigen::Index j = 0; j < n; ++j) s.C.col(j) = centralDifference(y[static_cast<std::size_t>(j)], m, outputsInto);
  return s;
}

std::vector<Mode> modes(const LinearSystem& system) {
  Eigen::GeneralizedEigenSolver<Eigen::MatrixXd> solver(system.A, system.E, false);
  std::vector<Mode> result;
  const double scale = std::max(1.0, system.A.cwiseAbs().maxCoeff());
  for (Eigen::Index k = 0; k < solver.alphas().size(); ++k) {
    const std::complex<double> alpha = solver.alphas()[k];
    const double beta = solver.betas()[k];
    if (std::abs(beta) <= 1e-12 * std::abs(alpha) || beta == 0) continue;  // infinite: an algebraic unknown
    const std::complex<double> lambda = alpha / beta;
    const double magnitude = std::abs(lambda);
    if (magnitude <= 1e-9 * scale || lambda.imag() < 0) continue;  // rigid or integrating; one of each pair
    result.push_back({magnitude / (2 * kPi), -lambda.real() / magnitude});
  }
  std::sort(result.begin(), result.end(), [](const Mode& a, const Mode& b) { return a.frequency < b.frequency; });
  return result;
}

std::complex<double> frequencyResponse(const LinearSystem& system, double frequency, std::size_t input, std::size_t output) {
  const std::complex<double> jw(0, 2 * kPi * frequency);
  const Eigen::MatrixXcd pencil = jw * system.E.cast<std::complex<double>>() - system.A.cast<std::complex<double>>();
  const Eigen::VectorXcd x = pencil.partialPivLu().solve(system.B.col(static_cast<Eigen::Index>(input)).cast<std::complex<double>>());
  return (system.C.row(static_cast<Eigen::Index>(output)).cast<std::complex<double>>() * x)(0) +
         system.D(static_cast<Eigen::Index>(output), static_cast<Eigen::Index>(input));
}

namespace {

// One MAT v4 matrix: header (type 0: full double, 1: text stored as doubles), rows, columns, no imaginary
// part, the name's length with its NUL; the name; the values column by column.
void writeMatrix(std::FILE* file, const char* name, const Eigen::MatrixXd& m, bool text) {
  const std::int32_t header[5] = {text ? 1 : 0, static_cast<std::int32_t>(m.rows()), static_cast<std::int32_t>(m.cols()), 0,
                                  static_cast<std::int32_t>(std::strlen(name) + 1)};
  std::fwrite(header, sizeof header, 1, file);
  std::fwrite(name, 1, std::strlen(name) + 1, file);
  for (Eigen::Index c = 0; c < m.cols(); ++c)
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      const double value = m(r, c);
      std::fwrite(&value, sizeof value, 1, file);
    }
}

Eigen::MatrixXd textMatrix(const std::vector<std::string>& names) {
  std::size_t width = 1;
  for (const auto& name : names) width = std::max(width, name.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(names.size()), static_cast<Eigen::Index>(width), ' ');
  for (std::size_t r = 0; r < names.size(); ++r)
    for (std::size_t c = 0; c < names[r].size(); ++c) m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = static_cast<unsigned char>(names[r][c]);
  return m;
}

}  // namespace

void writeMat(const std::string& path, const LinearSystem& system, const std::vector<std::string>& unknowns,
              const std::vector<std::string>& inputs, const std::vector<std::string>& outputs) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) throw std::runtime_error(path + ": cannot be written");
  writeMatrix(file, "E", system.E, false);
  writeMatrix(file, "A", system.A, false);
  writeMatrix(file, "B", system.B, false);
  writeMatrix(file, "C", system.C, false);
  writeMatrix(file, "D", system.D, false);
  writeMatrix(file, "xNames", textMatrix(unknowns), true);
  writeMatrix(file, "uNames", textMatrix(inputs), true);
  writeMatrix(file, "yNames", textMatrix(outputs), true);
  if (std::fclose(file) != 0) throw std::runtime_error(path + ": cannot be written completely");
}

}  // namespace vmt::linear
