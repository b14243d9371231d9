#include "structure/SuperElementFile.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace vmt::structure {
namespace {

constexpr const char* kMagic = "VMT super-element 1";

void writeMatrix(std::FILE* file, const char* name, const Eigen::MatrixXd& m) {
  std::fprintf(file, "%s %ld %ld\n", name, static_cast<long>(m.rows()), static_cast<long>(m.cols()));
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) std::fprintf(file, c ? " %.17g" : "%.17g", m(r, c));
    std::fprintf(file, "\n");
  }
}

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw FeInputError(path + ": cannot be read (a super-element file, written by vmt-reduce)");
  }
  std::istringstream line(const std::string& what) {
    std::string text;
    do {
      if (!std::getline(in_, text)) throw error("the file ends before " + what + "; rebuild it with vmt-reduce");
      ++number_;
    } while (text.find_first_not_of(" \t\r") == std::string::npos);
    return std::istringstream(text);
  }
  long count(const std::string& keyword) {
    std::istringstream fields = line("'" + keyword + "'");
    std::string word;
    long n = -1;
    if (!(fields >> word >> n) || word != keyword || n < 0) throw error("expected '" + keyword + " N'");
    return n;
  }
  Eigen::MatrixXd matrix(const std::string& keyword, long rows, long columns) {
    std::istringstream header = line("'" + keyword + "'");
    std::string word;
    long r = -1, c = -1;
    if (!(header >> word >> r >> c) || word != keyword || r != rows || c != columns)
      throw error("expected '" + keyword + " " + std::to_string(rows) + " " + std::to_string(columns) + "'");
    Eigen::MatrixXd m(rows, columns);
    for (long i = 0; i < rows; ++i) {
      std::istringstream values = line("row " + std::to_string(i + 1) + " of " + keyword);
      for (long j = 0; j < columns; ++j)
        if (!(values >> m(i, j))) throw error("row " + std::to_string(i + 1) + " of " + keyword + " needs " + std::to_string(columns) + " numbers");
    }
    return m;
  }
  FeInputError error(const std::string& what) const { return FeInputError(path_ + ":" + std::to_string(number_) + ": " + what); }

 private:
  std::string path_;
  std::ifstream in_;
  long number_ = 0;
};

}  // namespace

void writeSuperElement(const std::string& path, const SuperElement& element) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) throw FeInputError(path + ": cannot be written");
  std::fprintf(file, "%s\nnodes %zu\n", kMagic, element.nodes.size());
  for (const auto& node : element.nodes)
    std::fprintf(file, "%s %.17g %.17g %.17g\n", node.name.c_str(), node.position[0], node.position[1], node.position[2]);
  std::fprintf(file, "modes %ld\n", static_cast<long>(element.modalFrequencies.size()));
  for (Eigen::Index k = 0; k < element.modalFrequencies.size(); ++k) std::fprintf(file, "%.17g\n", element.modalFrequencies[k]);
  writeMatrix(file, "boundary_stiffness", element.boundaryStiffness);
  writeMatrix(file, "boundary_mass", element.boundaryMass);
  writeMatrix(file, "coupling_mass", element.couplingMass);
  if (std::fclose(file) != 0) throw FeInputError(path + ": cannot be written completely");
}

SuperElement readSuperElement(const std::string& path) {
  Reader reader(path);
  std::string magic;
  std::getline(reader.line("the header"), magic);
  if (magic.rfind(kMagic, 0) != 0) throw reader.error("not a super-element file (expected '" + std::string(kMagic) + "')");
  SuperElement element;
  const long nodes = reader.count("nodes");
  for (long k = 0; k < nodes; ++k) {
    std::istringstream fields = reader.line("node " + std::to_string(k + 1));
    RetainedNode node;
    if (!(fields >> node.name >> node.position[0] >> node.position[1] >> node.position[2])) throw reader.error("expected 'name x y z'");
    element.nodes.push_back(node);
  }
  const long modes = reader.count("modes");
  element.modalFrequencies.resize(modes);
  for (long k = 0; k < modes; ++k) {
    if (!(reader.line("frequency " + std::to_string(k + 1)) >> element.modalFrequencies[k]) || !(element.modalFrequencies[k] > 0))
      throw reader.error("expected a positive frequency [Hz]");
  }
  element.boundaryStiffness = reader.matrix("boundary_stiffness", 6 * nodes, 6 * nodes);
  element.boundaryMass = reader.matrix("boundary_mass", 6 * nodes, 6 * nodes);
  element.couplingMass = reader.matrix("coupling_mass", 6 * nodes, modes);
  return element;
}

}  // namespace vmt::structure
