// See SuperElementCApi.h. Every entry point checks its indices: a model's loop bound written wrong
// is an error naming the function, not a read outside the matrix.
#include "structure/SuperElementCApi.h"

#include <string>

#include "external/ExternalFunctions.h"
#include "structure/SuperElementFile.h"

namespace {

using vmt::structure::SuperElement;

[[noreturn]] void fail(const char* function, const std::string& message) {
  vmt_external_error((std::string(function) + ": " + message).c_str());
}

const SuperElement& element(void* handle, const char* function) {
  if (handle == nullptr) fail(function, "no super-element (its file was not opened)");
  return *static_cast<const SuperElement*>(handle);
}

double entry(const Eigen::MatrixXd& m, int i, int j, const char* function) {
  if (i < 1 || i > m.rows() || j < 1 || j > m.cols())
    fail(function, "entry (" + std::to_string(i) + ", " + std::to_string(j) + ") outside the " + std::to_string(m.rows()) + " x " +
                       std::to_string(m.cols()) + " matrix");
  return m(i - 1, j - 1);
}

}  // namespace

extern "C" void* vmt_superelement_open(const char* path, int nodes, int modes) {
  SuperElement read;
  try {
    read = vmt::structure::readSuperElement(path ? path : "");
  } catch (const vmt::structure::FeInputError& e) {
    fail("vmt_superelement_open", e.what());
  }
  if (static_cast<int>(read.nodes.size()) != nodes || read.modalFrequencies.size() != modes)
    fail("vmt_superelement_open", std::string(path) + " has " + std::to_string(read.nodes.size()) + " retained nodes and " +
                                      std::to_string(read.modalFrequencies.size()) + " modes, the model declares " + std::to_string(nodes) +
                                      " and " + std::to_string(modes) + "; set nNodes and nModes to the file's");
  return new SuperElement(std::move(read));
}

extern "C" void vmt_superelement_close(void* handle) { delete static_cast<SuperElement*>(handle); }

extern "C" double vmt_superelement_stiffness(void* handle, int i, int j) {
  return entry(element(handle, "vmt_superelement_stiffness").boundaryStiffness, i, j, "vmt_superelement_stiffness");
}

extern "C" double vmt_superelement_mass(void* handle, int i, int j) {
  return entry(element(handle, "vmt_superelement_mass").boundaryMass, i, j, "vmt_superelement_mass");
}

extern "C" double vmt_superelement_coupling(void* handle, int i, int k) {
  return entry(element(handle, "vmt_superelement_coupling").couplingMass, i, k, "vmt_superelement_coupling");
}

extern "C" double vmt_superelement_frequency(void* handle, int k) {
  const Eigen::VectorXd& f = element(handle, "vmt_superelement_frequency").modalFrequencies;
  if (k < 1 || k > f.size()) fail("vmt_superelement_frequency", "mode " + std::to_string(k) + " outside 1 .. " + std::to_string(f.size()));
  return f[k - 1];
}
