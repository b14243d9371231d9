// See CsvWriter.h.
#include "solver/CsvWriter.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace vmt::runtime {
namespace {

// A quoted CSV field: quotes inside (Modelica quoted identifiers) are doubled.
void writeQuoted(std::FILE* file, const std::string& text) {
  std::fputc('"', file);
  for (char c : text) {
    if (c == '"') std::fputc('"', file);
    std::fputc(c, file);
  }
  std::fputc('"', file);
}

}  // namespace

CsvWriter::CsvWriter(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
  if (file_ == nullptr) throw std::runtime_error("cannot create result file '" + path + "': " + std::strerror(errno));
}

CsvWriter::~CsvWriter() { std::fclose(file_); }

void CsvWriter::begin(const OutputSelection& selection, const double*, double, double) {
  columns_ = selection.variables();
  stored_ = selection.storedOutputs();
  writeQuoted(file_, "time");
  for (const auto& column : columns_) {
    std::fputc(',', file_);
    writeQuoted(file_, column.name);
  }
  std::fputc('\n', file_);
}

void CsvWriter::write(double time, const double* outputs) {
  std::fprintf(file_, "%.17g", time);
  for (const auto& column : columns_) {
    const double value = outputs[stored_[column.index]];
    std::fprintf(file_, ",%.17g", column.negated ? 0.0 - value : value);  // 0 - 0 is +0, not "-0"
  }
  std::fputc('\n', file_);
}

void CsvWriter::flush() {
  if (std::fflush(file_) != 0 || std::ferror(file_))
    throw std::runtime_error("cannot write result file '" + path_ + "': " + std::strerror(errno));
}

}  // namespace vmt::runtime
