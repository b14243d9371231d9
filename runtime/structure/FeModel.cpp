#include "structure/FeModel.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace vmt::structure {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

std::ifstream open(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw FeInputError(path + ": cannot be read (" + what + ")");
  return in;
}

std::vector<Dof> readDofMap(const std::string& path) {
  std::ifstream in = open(path, "the DOF map, one node.direction per matrix row");
  std::vector<Dof> dofs;
  std::string line;
  for (long number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::size_t dot = line.find('.');
    char* end = nullptr;
    const long node = std::strtol(line.c_str(), &end, 10);
    const long direction = dot == std::string::npos ? 0 : std::strtol(line.c_str() + dot + 1, &end, 10);
    if (dot == std::string::npos || node <= 0 || direction < 1 || direction > 6)
      throw FeInputError(path + ":" + std::to_string(number) + ": '" + line + "' is not node.direction (a positive node, a direction 1 to 6)");
    dofs.push_back({node, static_cast<int>(direction)});
  }
  if (dofs.empty()) throw FeInputError(path + ": the DOF map is empty");
  return dofs;
}

// Entries "row column value" (1-based) of an n x n symmetric matrix, either triangle or both:
// an entry and its transpose, when both are given, must agree.
Eigen::SparseMatrix<double> symmetricFromEntries(const std::string& path, std::istream& in, long n, long firstLine, bool symmetricFormat) {
  std::map<std::pair<long, long>, double> entries;
  std::string line;
  for (long number = firstLine; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '%') continue;
    std::istringstream fields(line);
    long row = 0, column = 0;
    double value = 0;
    if (!(fields >> row >> column >> value))
      throw FeInputError(path + ":" + std::to_string(number) + ": '" + line + "' is not 'row column value'");
    if (row < 1 || column < 1 || row > n || column > n)
      throw FeInputError(path + ":" + std::to_string(number) + ": entry (" + std::to_string(row) + ", " + std::to_string(column) +
                         ") is outside the " + std::to_string(n) + " rows of the DOF map");
    if (!std::isfinite(value)) throw FeInputError(path + ":" + std::to_string(number) + ": the value is not finite");
    const std::pair<long, long> key{std::min(row, column) - 1, std::max(row, column) - 1};
    auto [it, inserted] = entries.emplace(key, value);
    if (!inserted && row != column && !symmetricFormat) {
      if (std::fabs(it->second - value) > 1e-9 * std::max(std::fabs(value), std::fabs(it->second)))
        throw FeInputError(path + ":" + std::to_string(number) + ": the matrix is not symmetric: (" + std::to_string(row) + ", " +
                           std::to_string(column) + ") differs from its transpose");
    } else if (!inserted) {
      it->second += value;  // a repeated entry of one triangle adds up, as in assembly
    }
  }
  Triplets triplets;
  for (const auto& [key, value] : entries) {
    triplets.emplace_back(key.first, key.second, value);
    if (key.first != key.second) triplets.emplace_back(key.second, key.first, value);
  }
  Eigen::SparseMatrix<double> matrix(n, n);
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  return matrix;
}

Eigen::SparseMatrix<double> readCalculixMatrix(const std::string& path, long n) {
  std::ifstream in = open(path, "a matrix of CalculiX *FREQUENCY, SOLVER=MATRIXSTORAGE");
  return symmetricFromEntries(path, in, n, 1, true);
}

Eigen::SparseMatrix<double> readMatrixMarketFile(const std::string& path, long n) {
  std::ifstream in = open(path, "a Matrix Market file");
  std::string header;
  std::getline(in, header);
  std::istringstream words(header);
  std::string banner, object, format, field, symmetry;
  words >> banner >> object >> format >> field >> symmetry;
  if (banner != "%%MatrixMarket" || object != "matrix" || format != "coordinate" || (field != "real" && field != "integer") ||
      (symmetry != "symmetric" && symmetry != "general"))
    throw FeInputError(path + ":1: expected '%%MatrixMarket matrix coordinate real symmetric|general', got '" + header + "'");
  std::string line;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line[0] != '%') break;
  }
  std::istringstream size(line);
  long rows = 0, columns = 0, count = 0;
  if (!(size >> rows >> columns >> count)) throw FeInputError(path + ":" + std::to_string(number) + ": expected 'rows columns entries'");
  if (rows != n || columns != n)
    throw FeInputError(path + ":" + std::to_string(number) + ": a " + std::to_string(rows) + " x " + std::to_string(columns) +
                       " matrix for the " + std::to_string(n) + " rows of the DOF map");
  return symmetricFromEntries(path, in, n, number + 1, symmetry == "symmetric");
}

}  // namespace

FeModel readCalculixMatrices(const std::string& job) {
  FeModel model;
  model.dofs = readDofMap(job + ".dof");
  const long n = static_cast<long>(model.dofs.size());
  model.stiffness = readCalculixMatrix(job + ".sti", n);
  model.mass = readCalculixMatrix(job + ".mas", n);
  return model;
}

FeModel readMatrixMarket(const std::string& stiffnessPath, const std::string& massPath, const std::string& dofPath) {
  FeModel model;
  model.dofs = readDofMap(dofPath);
  const long n = static_cast<long>(model.dofs.size());
  model.stiffness = readMatrixMarketFile(stiffnessPath, n);
  model.mass = readMatrixMarketFile(massPath, n);
  return model;
}

}  // namespace vmt::structure
