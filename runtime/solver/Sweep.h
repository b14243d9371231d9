// Parameter sweeps in one process: a table of parameter sets, one run per row, on a pool of
// threads. Each run is an instance of its own (ModelData, external objects, IDA session, result
// file), so its results are bitwise those of a separate run with the same -p values; the process
// start-up, the model's set-up and the parameter table are paid once.
//
// The table is CSV: a header of parameter names (double-quoted where a name holds a comma, as
// x[1,2] does), then one row of numbers per run. Every run writes its own result file, the -r path
// with the row number before the extension (out.mat -> out_007.mat), and the summary CSV one line
// per run: its status, end time, steps, the row's values, and final, min and max of the chosen
// variables over the output points.
#pragma once

#include "solver/Model.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace vmt::runtime {

// A malformed table, with "file:line:col: " in front of the message.
class ParameterTableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParameterTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;  // rows[k][j]: the value of names[j] in run k + 1
};

// Reads a table; throws ParameterTableError (a missing file, a row of the wrong length, a field
// that is not a number, no rows).
ParameterTable readParameterTable(const std::string& path);

// The result file of run `row` (1-based) of `rows`: the row number, zero-padded to the width of
// `rows`, before the extension of `resultPath`.
std::string sweepResultPath(const std::string& resultPath, std::size_t row, std::size_t rows);

}  // namespace vmt::runtime
