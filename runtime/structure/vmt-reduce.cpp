// vmt-reduce: an FE model's matrices -> a Craig-Bampton super-element file (CraigBampton.h).
//
//   vmt-reduce --calculix JOB --mesh mesh.inp --interface NAME=NSET... --modes N [--cutoff HZ] -o body.vmtse
//   vmt-reduce --stiffness K.mtx --mass M.mtx --dofs dofs.txt --mesh ... (Matrix Market input)
//
// Exit codes: 0 written, 1 bad input (the message names the file and the entry), 2 bad command line.
#include <CLI/CLI.hpp>

#include <cstdio>

#include "structure/CraigBampton.h"
#include "structure/SuperElementFile.h"

int main(int argc, char** argv) {
  std::string calculix, stiffness, mass, dofs, meshPath, output;
  std::vector<std::string> interfaceSpecs;
  int modes = 20;
  double cutoff = 0;
  CLI::App app{"Reduces an FE model (CalculiX matrix storage or Matrix Market) to a Craig-Bampton super-element."};
  auto* job = app.add_option("--calculix", calculix, "CalculiX job whose JOB.sti, JOB.mas, JOB.dof *FREQUENCY, SOLVER=MATRIXSTORAGE wrote");
  auto* k = app.add_option("--stiffness", stiffness, "stiffness matrix, Matrix Market")->excludes(job);
  app.add_option("--mass", mass, "mass matrix, Matrix Market")->needs(k);
  app.add_option("--dofs", dofs, "DOF map of the Matrix Market matrices, one node.direction per row")->needs(k);
  app.add_option("--mesh", meshPath, "the mesh (.inp): node coordinates and node sets")->required();
  app.add_option("--interface", interfaceSpecs, "NAME=NSET: a retained 6-DOF node tied rigidly to the node set NSET (repeatable)")->required();
  app.add_option("--modes", modes, "fixed-interface normal modes kept")->capture_default_str()->check(CLI::NonNegativeNumber);
  app.add_option("--cutoff", cutoff, "keep only the modes below this frequency [Hz] (0: all --modes)");
  app.add_option("-o", output, "the super-element file to write")->required();
  try {
    app.parse(argc, argv);
    if (calculix.empty() && (stiffness.empty() || mass.empty() || dofs.empty()))
      throw CLI::ValidationError("give --calculix JOB, or --stiffness, --mass and --dofs");
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    std::vector<vmt::structure::InterfaceSpec> interfaces;
    for (const std::string& spec : interfaceSpecs) {
      const std::size_t equals = spec.find('=');
      if (equals == std::string::npos || equals == 0 || equals + 1 == spec.size()) {
        std::fprintf(stderr, "vmt-reduce: error: --interface %s: expected NAME=NSET\n", spec.c_str());
        return 2;
      }
      std::string set = spec.substr(equals + 1);
      for (char& c : set) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      interfaces.push_back({spec.substr(0, equals), set});
    }
    const vmt::structure::FeModel model =
        calculix.empty() ? vmt::structure::readMatrixMarket(stiffness, mass, dofs) : vmt::structure::readCalculixMatrices(calculix);
    const vmt::structure::MeshNodes mesh = vmt::structure::readMeshNodes(meshPath);
    vmt::structure::ReductionStatistics statistics;
    vmt::structure::SuperElement element = vmt::structure::reduce(model, mesh, interfaces, modes, &statistics);
    if (cutoff > 0) {
      Eigen::Index kept = 0;
      while (kept < element.modalFrequencies.size() && element.modalFrequencies[kept] < cutoff) ++kept;
      if (kept == element.modalFrequencies.size() && kept > 0)
        std::fprintf(stderr, "vmt-reduce: warning: all %ld modes are below the cut-off %g Hz; more may be: raise --modes\n",
                     static_cast<long>(kept), cutoff);
      element.modalFrequencies.conservativeResize(kept);
      element.couplingMass.conservativeResize(Eigen::NoChange, kept);
    }
    vmt::structure::writeSuperElement(output, element);
    std::printf("vmt-reduce: %ld FE DOFs (%ld interior) -> %zu retained nodes, %ld modes (%.4g .. %.4g Hz) in %.3g s -> %s\n",
                statistics.feDofs, statistics.interiorDofs, element.nodes.size(), static_cast<long>(element.modalFrequencies.size()),
                element.modalFrequencies.size() ? element.modalFrequencies[0] : 0.0,
                element.modalFrequencies.size() ? element.modalFrequencies[element.modalFrequencies.size() - 1] : 0.0, statistics.seconds,
                output.c_str());
    return 0;
  } catch (const vmt::structure::FeInputError& e) {
    std::fprintf(stderr, "vmt-reduce: error: %s\n", e.what());
    return 1;
  }
}
