// The super-element library (runtime/structure) on a chain of point masses and springs whose
// reduced matrices and modes are known in closed form, and its readers on bad input.
#include "structure/CraigBampton.h"
#include "structure/FeModel.h"
#include "structure/MeshNodes.h"
#include "structure/SuperElementFile.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <string>

namespace vmt::structure {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kInterior = 6;            // masses between the two ends
constexpr double kStiffness = 1e6;      // [N/m], each spring, in each direction
constexpr double kMass = 2.0;           // [kg], each node

// Per process and test: ctest runs the tests of this file in parallel processes.
std::string path(const std::string& name) {
  return ::testing::TempDir() + "vmt_structure_" + std::to_string(getpid()) + "_" +
         ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + name;
}

void write(const std::string& name, const std::string& text) { std::ofstream(path(name)) << text; }

// Nodes 1 .. kInterior + 2 on the x axis, 1 m apart; springs between neighbours in x, y and z
// (3 independent chains), a point mass at every node; node sets END_A = {1}, END_B = {last}.
void writeChain(const std::string& symmetry = "symmetric") {
  const int nodes = kInterior + 2, n = 3 * nodes;
  std::string k, m, dofs, mesh = "*NODE\n";
  int entries = 0;
  for (int node = 1; node <= nodes; ++node) {
    mesh += std::to_string(node) + ", " + std::to_string(node - 1) + ", 0, 0\n";
    for (int d = 1; d <= 3; ++d) {
      const int row = 3 * (node - 1) + d;
      dofs += std::to_string(node) + "." + std::to_string(d) + "\n";
      m += std::to_string(row) + " " + std::to_string(row) + " " + std::to_string(kMass) + "\n";
      const double diagonal = (node == 1 || node == nodes ? 1 : 2) * kStiffness;
      k += std::to_string(row) + " " + std::to_string(row) + " " + std::to_string(diagonal) + "\n";
      ++entries;
      if (node < nodes) {
        k += std::to_string(row + 3) + " " + std::to_string(row) + " " + std::to_string(-kStiffness) + "\n";
        ++entries;
        if (symmetry == "general") {
          k += std::to_string(row) + " " + std::to_string(row + 3) + " " + std::to_string(-kStiffness) + "\n";
          ++entries;
        }
      }
    }
  }
  write("chain_k.mtx", "%%MatrixMarket matrix coordinate real " + symmetry + "\n" + std::to_string(n) + " " + std::to_string(n) + " " +
                           std::to_string(entries) + "\n" + k);
  write("chain_m.mtx", "%%MatrixMarket matrix coordinate real symmetric\n" + std::to_string(n) + " " + std::to_string(n) + " " +
                           std::to_string(n) + "\n" + m);
  write("chain.dof", dofs);
  write("chain.inp", mesh + "*NSET, NSET=END_A\n1\n*NSET, NSET=END_B\n" + std::to_string(nodes) + "\n");
}

SuperElement reduceChain(int modes) {
  const FeModel model = readMatrixMarket(path("chain_k.mtx"), path("chain_m.mtx"), path("chain.dof"));
  return reduce(model, readMeshNodes(path("chain.inp")), {{"a", "END_A"}, {"b", "END_B"}}, modes);
}

TEST(CraigBampton, ChainStaticCondensationIsTheSeriesSpring) {
  writeChain();
  const SuperElement element = reduceChain(3);
  // kInterior + 1 springs in series between the ends: k / (kInterior + 1).
  const double series = kStiffness / (kInterior + 1);
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(element.boundaryStiffness(d, d), series, 1e-9 * series);
    EXPECT_NEAR(element.boundaryStiffness(d, 6 + d), -series, 1e-9 * series);
  }
  ASSERT_EQ(element.nodes.size(), 2u);
  EXPECT_DOUBLE_EQ(element.nodes[1].position[0], kInterior + 1);
}

TEST(CraigBampton, ChainFixedInterfaceModesAreTheFixedFixedChain) {
  writeChain();
  const SuperElement element = reduceChain(9);
  // A fixed-fixed chain of N masses: w_j = 2 sqrt(k/m) sin(j pi / (2 (N + 1))), once per direction.
  ASSERT_EQ(element.modalFrequencies.size(), 9);
  for (int j = 1; j <= 3; ++j) {
    const double f = 2 * std::sqrt(kStiffness / kMass) * std::sin(j * kPi / (2 * (kInterior + 1))) / (2 * kPi);
    for (int copy = 0; copy < 3; ++copy) EXPECT_NEAR(element.modalFrequencies[3 * (j - 1) + copy], f, 1e-8 * f) << "mode " << j;
  }
}

TEST(CraigBampton, RigidBodyMassIsTheChainsMass) {
  writeChain();
  const SuperElement element = reduceChain(4);
  // Both ends moving by 1 in x move every mass rigidly: the reduced mass is the total mass.
  const double total = element.boundaryMass(0, 0) + element.boundaryMass(0, 6) + element.boundaryMass(6, 0) + element.boundaryMass(6, 6);
  EXPECT_NEAR(total, kMass * (kInterior + 2), 1e-9);
}

TEST(CraigBampton, GeneralMatrixMarketGivesTheSameElement) {
  writeChain("general");
  const SuperElement general = reduceChain(3);
  writeChain();
  const SuperElement symmetric = reduceChain(3);
  EXPECT_TRUE(general.boundaryStiffness.isApprox(symmetric.boundaryStiffness, 1e-12));
}

TEST(SuperElementFile, RoundTripIsExact) {
  writeChain();
  const SuperElement element = reduceChain(5);
  writeSuperElement(path("chain.vmtse"), element);
  const SuperElement read = readSuperElement(path("chain.vmtse"));
  EXPECT_EQ(read.boundaryStiffness, element.boundaryStiffness);
  EXPECT_EQ(read.couplingMass, element.couplingMass);
  EXPECT_EQ(read.modalFrequencies, element.modalFrequencies);
  EXPECT_EQ(read.nodes[1].name, "b");
}

std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const FeInputError& e) {
    return e.what();
  }
  return "";
}

TEST(StructureInput, BadFilesNameTheFileAndTheEntry) {
  writeChain();
  write("bad.dof", "1.1\n1.7\n");
  EXPECT_EQ(errorOf([] { readMatrixMarket(path("chain_k.mtx"), path("chain_m.mtx"), path("bad.dof")); }),
            path("bad.dof") + ":2: '1.7' is not node.direction (a positive node, a direction 1 to 6)");
  write("bad_k.mtx", "%%MatrixMarket matrix coordinate real general\n2 2 2\n1 2 1.0\n2 1 3.0\n");
  write("two.dof", "1.1\n1.2\n");
  EXPECT_EQ(errorOf([] { readMatrixMarket(path("bad_k.mtx"), path("bad_k.mtx"), path("two.dof")); }),
            path("bad_k.mtx") + ":4: the matrix is not symmetric: (2, 1) differs from its transpose");
  write("big_k.mtx", "%%MatrixMarket matrix coordinate real symmetric\n2 2 1\n3 1 1.0\n");
  EXPECT_EQ(errorOf([] { readMatrixMarket(path("big_k.mtx"), path("big_k.mtx"), path("two.dof")); }),
            path("big_k.mtx") + ":3: entry (3, 1) is outside the 2 rows of the DOF map");
  write("array.mtx", "%%MatrixMarket matrix array real general\n2 2\n");
  EXPECT_EQ(errorOf([] { readMatrixMarket(path("array.mtx"), path("array.mtx"), path("two.dof")); }).rfind(path("array.mtx") + ":1: expected", 0), 0u);
  EXPECT_EQ(errorOf([] { readCalculixMatrices(path("missing")); }),
            path("missing") + ".dof: cannot be read (the DOF map, one node.direction per matrix row)");
  write("truncated.vmtse", "VMT super-element 1\nnodes 1\na 0 0 0\nmodes 1\n100\nboundary_stiffness 6 6\n1 0 0 0 0 0\n");
  EXPECT_EQ(errorOf([] { readSuperElement(path("truncated.vmtse")); }),
            path("truncated.vmtse") + ":7: the file ends before row 2 of boundary_stiffness; rebuild it with vmt-reduce");
}

TEST(StructureInput, InterfacesMustExistAndNotOverlap) {
  writeChain();
  const FeModel model = readMatrixMarket(path("chain_k.mtx"), path("chain_m.mtx"), path("chain.dof"));
  const MeshNodes mesh = readMeshNodes(path("chain.inp"));
  EXPECT_EQ(errorOf([&] { reduce(model, mesh, {{"a", "FLANGE"}}, 2); }),
            "interface 'a': the mesh has no node set 'FLANGE' (give an *NSET of the mesh)");
  EXPECT_EQ(errorOf([&] { reduce(model, mesh, {{"a", "END_A"}, {"b", "END_A"}}, 2); }), "interface 'b': node 1 is tied to 'a' too");
}

}  // namespace
}  // namespace vmt::structure
