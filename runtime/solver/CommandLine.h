// The command line of every executable vmtc generates: its main() is
//   int main(int argc, char** argv) { static const GeneratedModel model; return vmt::runtime::runModel(model, argc, argv); }
//
// Options (defaults from Model::experiment()):
//   --start-time T0  --stop-time T  --interval DT | --intervals N  --tolerance RTOL  --max-step H
//   -p name=value (repeatable)  -r out.mat|out.csv (default <model>_res.mat)  --vars REGEX  --quiet
// Exit codes: 0 completed, 1 simulation failed or was interrupted by SIGINT/SIGTERM (the result
// file keeps every point reached), 2 bad command line. Diagnostics go to stderr as "<model>: error: ...", the
// statistics summary to stdout (not with --quiet), the progress bar to stderr when it is a tty.
#pragma once

#include "solver/Model.h"

namespace vmt::runtime {

int runModel(const Model& model, int argc, char** argv);

}  // namespace vmt::runtime
