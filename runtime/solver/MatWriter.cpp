// See MatWriter.h. Format: OpenModelica SimulationRuntime/c/simulation/results/MatVer4.cpp and
// simulation_result_mat4.cpp; MAT v4 type codes 0 (double), 20 (int32), 51 (text, uint8).
#include "solver/MatWriter.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace vmt::runtime {
namespace {

constexpr int kDouble = 0, kInt32 = 20, kText = 51;
constexpr std::size_t kBufferBytes = 1 << 20;

}  // namespace

MatWriter::MatWriter(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "wb")) {
  if (file_ == nullptr) throw std::runtime_error("cannot create result file '" + path + "': " + std::strerror(errno));
}

MatWriter::~MatWriter() {
  // The simulator flushes before it returns and reports errors then; a destructor cannot throw.
  try {
    if (columnCountOffset_ != 0) flush();
  } catch (const std::runtime_error&) {
  }
  std::fclose(file_);
}

void MatWriter::writeBytes(const void* data, std::size_t bytes) {
  if (bytes != 0 && std::fwrite(data, 1, bytes, file_) != bytes)
    throw std::runtime_error("cannot write result file '" + path_ + "': " + std::strerror(errno));
}

void MatWriter::writeHeader(int type, std::size_t rows, std::size_t columns, const char* name) {
  const std::uint32_t header[5] = {static_cast<std::uint32_t>(type), static_cast<std::uint32_t>(rows),
                                   static_cast<std::uint32_t>(columns), 0,
                                   static_cast<std::uint32_t>(std::strlen(name) + 1)};
  writeBytes(header, sizeof header);
  writeBytes(name, std::strlen(name) + 1);
}

// A text matrix of `rows` characters per column, one string per column.
void MatWriter::writeStrings(const char* name, const std::vector<std::string>& strings, std::size_t rows) {
  writeHeader(kText, rows, strings.size(), name);
  std::vector<char> text(rows * strings.size(), '\0');
  for (std::size_t c = 0; c < strings.size(); ++c) std::copy(strings[c].begin(), strings[c].end(), &text[c * rows]);
  writeBytes(text.data(), text.size());
}

void MatWriter::begin(const OutputSelection& selection, const double* parameters, double startTime,
                      double stopTime) {
  // Aclass is not transposed: four strings stored as rows of a 4 x 11 column-major matrix.
  const char* aclass[4] = {"Atrajectory", "1.1", "", "binTrans"};
  writeHeader(kText, 4, 11, "Aclass");
  char aclassText[44] = {};
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < std::strlen(aclass[r]); ++c) aclassText[c * 4 + r] = aclass[r][c];
  writeBytes(aclassText, sizeof aclassText);

  std::vector<std::string> names{"time"}, descriptions{"Simulation time [s]"};
  std::vector<std::int32_t> dataInfo{0, 1, 0, -1};
  for (const auto& v : selection.variables()) {
    names.push_back(v.name);
    descriptions.push_back(v.description);
    const auto row = static_cast<std::int32_t>(v.index + 2);  // row 1 of data_2 is time
    dataInfo.insert(dataInfo.end(), {2, v.negated ? -row : row, 0, -1});
  }
  for (std::size_t i = 0; i < selection.parameters().size(); ++i) {
    names.push_back(selection.parameters()[i].name);
    descriptions.push_back(selection.parameters()[i].description);
    dataInfo.insert(dataInfo.end(), {1, static_cast<std::int32_t>(i + 2), 0, 0});
  }
  auto longest = [](const std::vector<std::string>& strings) {
    std::size_t length = 1;
    for (const auto& s : strings) length = std::max(length, s.size());
    return length;
  };
  writeStrings("name", names, longest(names));
  writeStrings("description", descriptions, longest(descriptions));
  writeHeader(kInt32, 4, names.size(), "dataInfo");
  writeBytes(dataInfo.data(), dataInfo.size() * sizeof(std::int32_t));

  // data_1: rows time and parameters, columns start and stop.
  const std::size_t parameterRows = selection.parameters().size() + 1;
  std::vector<double> data1(2 * parameterRows);
  data1[0] = startTime;
  data1[parameterRows] = stopTime;
  for (std::size_t i = 0; i < selection.parameters().size(); ++i)
    data1[i + 1] = data1[parameterRows + i + 1] = parameters[selection.parameters()[i].index];
  writeHeader(kDouble, parameterRows, 2, "data_1");
  writeBytes(data1.data(), data1.size() * sizeof(double));

  stored_ = selection.storedOutputs();
  const std::size_t rows = stored_.size() + 1;
  writeHeader(kDouble, rows, 0, "data_2");
  columnCountOffset_ = std::ftell(file_) - static_cast<long>(std::strlen("data_2") + 1) - 3 * 4;
  capacityColumns_ = std::max<std::size_t>(1, kBufferBytes / (rows * sizeof(double)));
  buffer_.resize(capacityColumns_ * rows);
  flush();
}

void MatWriter::write(double time, const double* outputs) {
  if (bufferedColumns_ == capacityColumns_) flush();
  double* column = &buffer_[bufferedColumns_ * (stored_.size() + 1)];
  column[0] = time;
  for (std::size_t r = 0; r < stored_.size(); ++r) column[r + 1] = outputs[stored_[r]];
  ++bufferedColumns_;
}

void MatWriter::flush() {
  writeBytes(buffer_.data(), bufferedColumns_ * (stored_.size() + 1) * sizeof(double));
  writtenColumns_ += bufferedColumns_;
  bufferedColumns_ = 0;
  // Data first, then the column count that makes it visible: a crash in between loses only the
  // points of this flush.
  const auto columns = static_cast<std::uint32_t>(writtenColumns_);
  if (std::fflush(file_) != 0 || std::fseek(file_, columnCountOffset_, SEEK_SET) != 0 ||
      std::fwrite(&columns, sizeof columns, 1, file_) != 1 || std::fseek(file_, 0, SEEK_END) != 0 ||
      std::fflush(file_) != 0)
    throw std::runtime_error("cannot write result file '" + path_ + "': " + std::strerror(errno));
}

}  // namespace vmt::runtime
