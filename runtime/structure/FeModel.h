// A finite-element model's stiffness and mass as an FE code assembled them, with the map from each
// matrix row to its node and direction, read from the files the code writes:
//   - CalculiX 2.20, *FREQUENCY, SOLVER=MATRIXSTORAGE: job.sti and job.mas (upper triangle,
//     "row column value", 1-based) and job.dof ("node.direction" per row);
//   - Matrix Market (.mtx, coordinate real, symmetric or general) for K and M, with a DOF map file
//     of the same "node.direction" lines (matrices from other FE codes).
// Units are the FE model's (the tests use SI: N/m, kg). Directions 1-3 are translations, 4-6
// rotations (beam and shell nodes).
#pragma once

#include <Eigen/SparseCore>

#include <stdexcept>
#include <string>
#include <vector>

namespace vmt::structure {

// A file that cannot be read or holds something a model cannot: "file:line: what" and what to do.
class FeInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Dof {
  long node;
  int direction;  // 1..6
};

struct FeModel {
  Eigen::SparseMatrix<double> stiffness;  // full symmetric
  Eigen::SparseMatrix<double> mass;
  std::vector<Dof> dofs;                  // per row
};

FeModel readCalculixMatrices(const std::string& job);
FeModel readMatrixMarket(const std::string& stiffnessPath, const std::string& massPath, const std::string& dofPath);

}  // namespace vmt::structure
