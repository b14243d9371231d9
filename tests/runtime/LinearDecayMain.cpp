// The LinearDecay test model as a generated program: main() is runModel, nothing else.
#include "TestModels.h"
#include "solver/CommandLine.h"

int main(int argc, char** argv) {
  static const vmt::runtime::test::LinearDecay model;
  return vmt::runtime::runModel(model, argc, argv);
}
