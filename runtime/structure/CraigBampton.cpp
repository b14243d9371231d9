#include "structure/CraigBampton.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Eigenvalues>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>

namespace vmt::structure {
namespace {

using Sparse = Eigen::SparseMatrix<double>;
using Cholesky = Eigen::CholmodSupernodalLLT<Sparse>;
constexpr double kPi = 3.14159265358979323846;
// Up to this many interior DOFs the modes come from a dense solve (below); above, from Lanczos.
constexpr Eigen::Index kDenseInterior = 400;

// Spectra's shift-invert operator y = (K - sigma M)^-1 x with sigma = 0, on the factorization of
// Kii the constraint modes use.
class FactoredInverse {
 public:
  using Scalar = double;
  explicit FactoredInverse(const Cholesky& factor, Eigen::Index size) : factor_(factor), size_(size) {}
  Eigen::Index rows() const { return size_; }
  Eigen::Index cols() const { return size_; }
  void set_shift(const double& sigma) {
    if (sigma != 0) throw std::logic_error("FactoredInverse is factored for the shift 0 only");
  }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<Eigen::VectorXd>(y, size_) = factor_.solve(Eigen::Map<const Eigen::VectorXd>(x, size_));
  }

 private:
  const Cholesky& factor_;
  Eigen::Index size_;
};

// The rows and columns of `matrix` in `rows` x `columns` (sorted index lists), sparse.
Sparse block(const Sparse& matrix, const std::vector<long>& rows, const std::vector<long>& columns) {
  std::vector<long> rowIndex(static_cast<std::size_t>(matrix.rows()), -1), columnIndex(static_cast<std::size_t>(matrix.cols()), -1);
  for (std::size_t k = 0; k < rows.size(); ++k) rowIndex[static_cast<std::size_t>(rows[k])] = static_cast<long>(k);
  for (std::size_t k = 0; k < columns.size(); ++k) columnIndex[static_cast<std::size_t>(columns[k])] = static_cast<long>(k);
  std::vector<Eigen::Triplet<double>> triplets;
  for (Eigen::Index j = 0; j < matrix.outerSize(); ++j) {
    if (columnIndex[static_cast<std::size_t>(j)] < 0) continue;
    for (Sparse::InnerIterator it(matrix, j); it; ++it) {
      const long r = rowIndex[static_cast<std::size_t>(it.row())];
      if (r >= 0) triplets.emplace_back(r, columnIndex[static_cast<std::size_t>(j)], it.value());
    }
  }
  Sparse result(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(columns.size()));
  result.setFromTriplets(triplets.begin(), triplets.end());
  return result;
}

}  // namespace

SuperElement reduce(const FeModel& model, const MeshNodes& mesh, const std::vector<InterfaceSpec>& interfaces, int modes,
                    ReductionStatistics* statistics) {
  const auto start = std::chrono::steady_clock::now();
  const long n = static_cast<long>(model.dofs.size());
  std::map<std::pair<long, int>, long> dofIndex;
  for (long k = 0; k < n; ++k) dofIndex[{model.dofs[static_cast<std::size_t>(k)].node, model.dofs[static_cast<std::size_t>(k)].direction}] = k;

  // 1. The rigid ties: T (n x (6 nb + untied)).
  SuperElement element;
  std::vector<long> tiedTo(static_cast<std::size_t>(n), -1);  // per FE DOF: the interface tying it
  std::vector<Eigen::Triplet<double>> t;
  const long nb = static_cast<long>(interfaces.size());
  for (long k = 0; k < nb; ++k) {
    const InterfaceSpec& spec = interfaces[static_cast<std::size_t>(k)];
    auto set = mesh.sets.find(spec.nodeSet);
    if (set == mesh.sets.end() || set->second.empty())
      throw FeInputError("interface '" + spec.name + "': the mesh has no node set '" + spec.nodeSet + "' (give an *NSET of the mesh)");
    std::array<double, 3> centroid{0, 0, 0};
    for (long node : set->second) {
      auto position = mesh.positions.find(node);
      if (position == mesh.positions.end())
        throw FeInputError("interface '" + spec.name + "': node " + std::to_string(node) + " of set '" + spec.nodeSet + "' is not in the mesh");
      for (int d = 0; d < 3; ++d) centroid[d] += position->second[d] / static_cast<double>(set->second.size());
    }
    element.nodes.push_back({spec.name, centroid});
    for (long node : set->second) {
      const auto& x = mesh.positions.at(node);
      const double rx = x[0] - centroid[0], ry = x[1] - centroid[1], rz = x[2] - centroid[2];
      bool any = false;
      for (int direction = 1; direction <= 6; ++direction) {
        auto dof = dofIndex.find({node, direction});
        if (dof == dofIndex.end()) continue;
        any = true;
        if (tiedTo[static_cast<std::size_t>(dof->second)] >= 0)
          throw FeInputError("interface '" + spec.name + "': node " + std::to_string(node) + " is tied to '" +
                             interfaces[static_cast<std::size_t>(tiedTo[static_cast<std::size_t>(dof->second)])].name + "' too");
        tiedTo[static_cast<std::size_t>(dof->second)] = k;
        const long m = 6 * k, row = dof->second;
        // u = u_m + theta x r; a rotation DOF of the node follows theta.
        switch (direction) {
          case 1: t.emplace_back(row, m, 1), t.emplace_back(row, m + 4, rz), t.emplace_back(row, m + 5, -ry); break;
          case 2: t.emplace_back(row, m + 1, 1), t.emplace_back(row, m + 5, rx), t.emplace_back(row, m + 3, -rz); break;
          case 3: t.emplace_back(row, m + 2, 1), t.emplace_back(row, m + 3, ry), t.emplace_back(row, m + 4, -rx); break;
          default: t.emplace_back(row, m + direction - 1, 1); break;
        }
      }
      if (!any) throw FeInputError("interface '" + spec.name + "': node " + std::to_string(node) + " has no DOF in the matrices' DOF map");
    }
  }
  long columns = 6 * nb;
  for (long k = 0; k < n; ++k)
    if (tiedTo[static_cast<std::size_t>(k)] < 0) t.emplace_back(k, columns++, 1);
  Sparse T(n, columns);
  T.setFromTriplets(t.begin(), t.end());
  const Sparse K = (T.transpose() * model.stiffness * T).pruned();
  const Sparse M = (T.transpose() * model.mass * T).pruned();

  // 2. Partition, constraint modes, fixed-interface modes.
  std::vector<long> b(static_cast<std::size_t>(6 * nb)), i(static_cast<std::size_t>(columns - 6 * nb));
  for (long k = 0; k < 6 * nb; ++k) b[static_cast<std::size_t>(k)] = k;
  for (long k = 6 * nb; k < columns; ++k) i[static_cast<std::size_t>(k - 6 * nb)] = k;
  const Sparse Kii = block(K, i, i), Kib = block(K, i, b), Mii = block(M, i, i), Mib = block(M, i, b);
  const Eigen::MatrixXd Kbb = Eigen::MatrixXd(block(K, b, b)), Mbb = Eigen::MatrixXd(block(M, b, b));
  Cholesky factor(Kii);
  if (factor.info() != Eigen::Success)
    throw FeInputError("the stiffness of the interior DOFs (all but the retained nodes') is not positive definite: the retained nodes do "
                       "not hold the body, or K is indefinite; retain a node that holds it, or check the FE model");
  const Eigen::MatrixXd psi = -factor.solve(Eigen::MatrixXd(Kib));
  const long interior = static_cast<long>(i.size());
  const int count = std::min<int>(modes, static_cast<int>(interior) - 1);
  Eigen::MatrixXd phi(interior, std::max(0, count));
  Eigen::VectorXd omega2(std::max(0, count));
  if (count > 0 && interior <= kDenseInterior) {
    // Small interiors (test bodies, chains): Eigen's dense generalized solver, which needs no
    // start vector and so finds repeated eigenvalues (a square section's two bending planes) as
    // surely as the others.
    const Eigen::MatrixXd stiffness(Kii), mass(Mii);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(stiffness, mass);
    if (dense.info() != Eigen::Success) throw FeInputError("the fixed-interface modes could not be computed (Mii is not positive definite?)");
    omega2 = dense.eigenvalues().head(count);
    phi = dense.eigenvectors().leftCols(count);  // rising, normalized with Mii
  } else if (count > 0) {
    FactoredInverse op(factor, interior);
    Spectra::SparseSymMatProd<double> massOp(Mii);
    // A Krylov space from one start vector holds one vector per distinct eigenvalue: repeated
    // ones (symmetric bodies) converge through rounding, so a failure is retried with more room.
    for (Eigen::Index ncv = std::min<Eigen::Index>(interior, std::max<Eigen::Index>(2 * count + 1, 20));; ncv = std::min<Eigen::Index>(interior, 2 * ncv)) {
      Spectra::SymGEigsShiftSolver<FactoredInverse, Spectra::SparseSymMatProd<double>, Spectra::GEigsMode::ShiftInvert> eigen(op, massOp, count, ncv, 0.0);
      eigen.init();
      eigen.compute(Spectra::SortRule::LargestMagn, 1000, 1e-12);
      if (eigen.info() == Spectra::CompInfo::Successful) {
        omega2 = eigen.eigenvalues();
        phi = eigen.eigenvectors();
        break;
      }
      if (ncv == interior) throw FeInputError("the fixed-interface modes did not converge (Spectra); ask for fewer --modes");
    }
    // Spectra returns the largest 1/w^2 first, i.e. the lowest modes first.
    std::vector<int> order(static_cast<std::size_t>(count));
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int c) { return omega2[a] < omega2[c]; });
    Eigen::MatrixXd sorted(interior, count);
    Eigen::VectorXd values(count);
    for (int k = 0; k < count; ++k) {
      sorted.col(k) = phi.col(order[static_cast<std::size_t>(k)]);
      values[k] = omega2[order[static_cast<std::size_t>(k)]];
      sorted.col(k) /= std::sqrt(sorted.col(k).dot(Mii * sorted.col(k)));  // mass-normalized
    }
    phi = sorted;
    omega2 = values;
  }

  // 3. The reduced matrices.
  // Sparse times dense throughout: Mii is never dense.
  const Eigen::MatrixXd MiiPsi = Mii * psi;
  const Eigen::MatrixXd MbiPsi = Mib.transpose() * psi;
  element.boundaryStiffness = Kbb + Eigen::MatrixXd(Kib.transpose() * psi);
  element.boundaryMass = Mbb + MbiPsi + MbiPsi.transpose() + psi.transpose() * MiiPsi;
  element.couplingMass = Eigen::MatrixXd(Mib.transpose() * phi) + MiiPsi.transpose() * phi;
  // Symmetric by construction; rounding is removed so the file is exactly symmetric.
  element.boundaryStiffness = 0.5 * (element.boundaryStiffness + element.boundaryStiffness.transpose()).eval();
  element.boundaryMass = 0.5 * (element.boundaryMass + element.boundaryMass.transpose()).eval();
  element.modalFrequencies = omega2.array().sqrt() / (2 * kPi);
  if (statistics != nullptr) {
    statistics->feDofs = n;
    statistics->interiorDofs = interior;
    statistics->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return element;
}

}  // namespace vmt::structure
