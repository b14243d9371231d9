// Results as a MAT v4 file in the layout Dymola and OpenModelica write (and their tools read).
//
// Six matrices in order: Aclass (the "binTrans" marker: every matrix below is stored transposed),
// name and description (one NUL-padded string per column), dataInfo (per signal: matrix, signed
// 1-based row, interpolation, extrapolation), data_1 (time and the parameters at start and stop),
// data_2 (one column per output point: time, then the stored outputs). Aliases and negated aliases
// are dataInfo entries pointing at a shared, possibly negative, data_2 row.
//
// data_2 is the last matrix, so points are appended as columns. Its header is written with
// ncols = 0 and patched after every flush, the way OpenModelica does it, so a run that crashes
// or is interrupted still leaves a valid file holding every point flushed so far. Points are
// buffered in memory between flushes (the buffer is sized in begin()); a full buffer flushes.
#pragma once

#include "solver/ResultWriter.h"

#include <cstdio>
#include <string>
#include <vector>

namespace vmt::runtime {

class MatWriter : public ResultWriter {
 public:
  // Throws std::runtime_error if the file cannot be created.
  explicit MatWriter(const std::string& path);
  ~MatWriter() override;
  MatWriter(const MatWriter&) = delete;
  MatWriter& operator=(const MatWriter&) = delete;

  void begin(const OutputSelection& selection, const double* parameters, double startTime,
             double stopTime) override;
  void write(double time, const double* outputs) override;
  void flush() override;

 private:
  void writeHeader(int type, std::size_t rows, std::size_t columns, const char* name);
  void writeStrings(const char* name, const std::vector<std::string>& strings, std::size_t rows);
  void writeBytes(const void* data, std::size_t bytes);

  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<std::size_t> stored_;
  std::vector<double> buffer_;  // whole columns, capacity fixed in begin()
  std::size_t bufferedColumns_ = 0, capacityColumns_ = 0, writtenColumns_ = 0;
  long columnCountOffset_ = 0;  // file offset of data_2's ncols field
};

}  // namespace vmt::runtime
