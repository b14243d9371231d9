// Simulates a crash while writing a MAT file: ten points of LinearDecay (closed form, default
// parameters) flushed, five more written but not flushed, then _Exit without closing the file.
// check_mat.py then reads the file: it must load and hold exactly the ten flushed points.
//
// Usage: mat_truncation_fixture out.mat
#include "TestModels.h"
#include "solver/MatWriter.h"

#include <cmath>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const vmt::runtime::test::LinearDecay model;
  vmt::runtime::ModelData data(model.dataSizes());
  const bool overridden[3] = {false, false, false};
  model.parameters(data, overridden);
  const double* p = data.parameters;
  const vmt::runtime::OutputSelection selection(model, "");
  vmt::runtime::MatWriter writer(argv[1]);
  writer.begin(selection, p, 0, 1);
  std::vector<double> outputs(model.outputCount());
  for (int k = 0; k < 15; ++k) {
    if (k == 10) writer.flush();
    const double t = 0.1 * k, x = std::exp(-p[0] * t);
    const double y[2] = {x, 2 * x}, yp[2] = {-p[0] * x, 0};
    model.outputs(data, t, y, yp, outputs.data());
    writer.write(t, outputs.data());
  }
  std::_Exit(0);
}
