// Results as CSV in the convention of the Modelica reference results (MAP-LIB) and OpenModelica:
// a header line `"time","a.b",...` and one line per output point, numbers with 17 significant
// digits so that values read back exactly. Aliases are written as values (CSV has no alias rows);
// parameters are not written (they are constant columns; the MAT file keeps them). stdio buffers
// the lines; flush() hands them to the operating system.
#pragma once

#include "solver/ResultWriter.h"

#include <cstdio>
#include <string>
#include <vector>

namespace vmt::runtime {

class CsvWriter : public ResultWriter {
 public:
  // Throws std::runtime_error if the file cannot be created.
  explicit CsvWriter(const std::string& path);
  ~CsvWriter() override;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void begin(const OutputSelection& selection, const double* parameters, double startTime,
             double stopTime) override;
  void write(double time, const double* outputs) override;
  void flush() override;

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<OutputSelection::Signal> columns_;
  std::vector<std::size_t> stored_;
};

}  // namespace vmt::runtime
