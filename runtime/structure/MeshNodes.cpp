#include "structure/MeshNodes.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "structure/FeModel.h"

namespace vmt::structure {
namespace {

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

// The value of KEY=value among a keyword line's parameters ("" when absent).
std::string parameter(const std::string& keywordLine, const std::string& key) {
  std::istringstream parts(keywordLine);
  std::string part;
  while (std::getline(parts, part, ',')) {
    const std::size_t equals = part.find('=');
    if (equals == std::string::npos) continue;
    std::string name = upper(part.substr(0, equals));
    name.erase(std::remove_if(name.begin(), name.end(), ::isspace), name.end());
    if (name != key) continue;
    std::string value = part.substr(equals + 1);
    value.erase(std::remove_if(value.begin(), value.end(), ::isspace), value.end());
    return value;
  }
  return "";
}

std::vector<double> numbers(const std::string& line) {
  std::vector<double> values;
  std::istringstream fields(line);
  std::string field;
  while (std::getline(fields, field, ',')) {
    if (field.find_first_not_of(" \t\r") == std::string::npos) continue;
    char* end = nullptr;
    const double value = std::strtod(field.c_str(), &end);
    if (end == field.c_str()) return {};
    values.push_back(value);
  }
  return values;
}

void read(const std::filesystem::path& path, MeshNodes& mesh) {
  std::ifstream in(path);
  if (!in) throw FeInputError(path.string() + ": cannot be read (the mesh, a CalculiX/Abaqus .inp file)");
  enum class Block { Other, Nodes, Set, GeneratedSet } block = Block::Other;
  std::string set, line;
  for (long number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("**", 0) == 0 || line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::string where = path.string() + ":" + std::to_string(number);
    if (line[0] == '*') {
      const std::string keyword = upper(line.substr(0, line.find(',')));
      block = Block::Other;
      if (keyword == "*NODE") block = Block::Nodes;
      if (keyword == "*NSET") {
        set = upper(parameter(line, "NSET"));
        if (set.empty()) throw FeInputError(where + ": *NSET without NSET=name");
        block = upper(line).find("GENERATE") != std::string::npos ? Block::GeneratedSet : Block::Set;
        mesh.sets[set];
      }
      if (keyword == "*INCLUDE") {
        const std::string input = parameter(line, "INPUT");
        if (input.empty()) throw FeInputError(where + ": *INCLUDE without INPUT=file");
        read(path.parent_path() / input, mesh);
      }
      continue;
    }
    const std::vector<double> values = numbers(line);
    if (block == Block::Nodes) {
      if (values.size() < 4) throw FeInputError(where + ": a *NODE line needs 'node, x, y, z'");
      mesh.positions[static_cast<long>(values[0])] = {values[1], values[2], values[3]};
    } else if (block == Block::Set) {
      if (values.empty()) throw FeInputError(where + ": node numbers expected in *NSET " + set + " (sets of sets are not read)");
      for (double v : values) mesh.sets[set].push_back(static_cast<long>(v));
    } else if (block == Block::GeneratedSet) {
      if (values.size() < 2) throw FeInputError(where + ": *NSET, GENERATE needs 'first, last[, step]'");
      const long step = values.size() > 2 ? static_cast<long>(values[2]) : 1;
      for (long n = static_cast<long>(values[0]); step > 0 && n <= static_cast<long>(values[1]); n += step) mesh.sets[set].push_back(n);
    }
  }
}

}  // namespace

MeshNodes readMeshNodes(const std::string& path) {
  MeshNodes mesh;
  read(path, mesh);
  return mesh;
}

}  // namespace vmt::structure
