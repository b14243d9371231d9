// Craig-Bampton reduction of an FE model to a super-element (Craig & Bampton 1968; Craig & Kurdila,
// Fundamentals of Structural Dynamics, 2006, ch. 18):
//   1. Each retained (interface) node is a 6-DOF point at the centroid of a node set of the mesh,
//      tied to it rigidly (RBE2): u_s = u_m + theta_m x (x_s - x_m) for every node s of the set
//      (a solid mesh has translations only; the rigid tie gives the interface its rotations).
//      T maps the generalized coordinates (6 per retained node, then the untied DOFs) to the FE
//      DOFs, and K' = T^T K T, M' = T^T M T.
//   2. b: the retained nodes' DOFs, i: the others. Constraint modes Psi = -Kii^-1 Kib (one sparse
//      Cholesky factorization of Kii, CHOLMOD); fixed-interface normal modes Phi, the lowest of
//      Kii phi = w^2 Mii phi, by shift-invert Lanczos (Spectra) on the same factorization,
//      mass-normalized (interiors of at most 400 DOFs: Eigen's dense generalized solver).
//   3. With x = [u_b; q]: K_red = [Kbb~ 0; 0 diag(w^2)], M_red = [Mbb~ Mbm; Mbm^T I] where
//      Kbb~ = Kbb + Kbi Psi (the static condensation: exact for loads at the retained nodes),
//      Mbb~ = Mbb + Mbi Psi + Psi^T Mib + Psi^T Mii Psi and Mbm = (Mbi + Psi^T Mii) Phi.
// Never a dense eigensolve of the full model.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <string>
#include <vector>

#include "structure/FeModel.h"
#include "structure/MeshNodes.h"

namespace vmt::structure {

struct InterfaceSpec {
  std::string name;      // the retained node's name in the super-element
  std::string nodeSet;   // the *NSET of the mesh tied to it
};

struct RetainedNode {
  std::string name;
  std::array<double, 3> position;  // [m] in the body's frame: the centroid of its node set
};

struct SuperElement {
  std::vector<RetainedNode> nodes;
  // The retained nodes' DOFs, 6 per node in order (ux uy uz rx ry rz), then the modal coordinates.
  Eigen::MatrixXd boundaryStiffness;  // Kbb~, 6 nb x 6 nb
  Eigen::MatrixXd boundaryMass;       // Mbb~, 6 nb x 6 nb
  Eigen::MatrixXd couplingMass;       // Mbm, 6 nb x nm
  Eigen::VectorXd modalFrequencies;   // fixed-interface natural frequencies w_k / (2 pi) [Hz], rising
};

struct ReductionStatistics {
  long feDofs = 0, interiorDofs = 0;
  double seconds = 0;
};

// Throws FeInputError for input the reduction cannot use (a node set missing from the mesh, a node
// of a set without DOFs, a node in two sets, a Kii that is not positive definite).
SuperElement reduce(const FeModel& model, const MeshNodes& mesh, const std::vector<InterfaceSpec>& interfaces, int modes,
                    ReductionStatistics* statistics = nullptr);

}  // namespace vmt::structure
