// See Sweep.h.
#include "solver/Sweep.h"

#include <cstdlib>
#include <fstream>

namespace vmt::runtime {
namespace {

struct Field {
  std::string text;
  std::size_t column;  // 1-based, where the field starts
};

// One CSV line (RFC 4180 quoting: "a,b" and "" for a quote inside quotes).
std::vector<Field> splitLine(const std::string& line, const std::string& where) {
  std::vector<Field> fields;
  std::size_t i = 0;
  for (;;) {
    Field field{"", i + 1};
    if (i < line.size() && line[i] == '"') {
      for (++i;; ++i) {
        if (i >= line.size()) throw ParameterTableError(where + std::to_string(field.column) + ": a quoted name is not closed; end it with \"");
        if (line[i] == '"' && i + 1 < line.size() && line[i + 1] == '"') {
          field.text += '"';
          ++i;
        } else if (line[i] == '"') {
          ++i;
          break;
        } else {
          field.text += line[i];
        }
      }
    } else {
      while (i < line.size() && line[i] != ',') field.text += line[i++];
    }
    fields.push_back(std::move(field));
    if (i >= line.size()) return fields;
    if (line[i] != ',') throw ParameterTableError(where + std::to_string(i + 1) + ": expected ',' after a quoted name");
    ++i;
  }
}

std::string trimmed(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

}  // namespace

ParameterTable readParameterTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParameterTableError(path + ": cannot be read; give a CSV file with a header of parameter names and one row per run");
  ParameterTable table;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trimmed(line).empty()) continue;
    const std::string where = path + ":" + std::to_string(number) + ":";
    const std::vector<Field> fields = splitLine(line, where);
    if (table.names.empty()) {
      for (const Field& field : fields) {
        if (trimmed(field.text).empty())
          throw ParameterTableError(where + std::to_string(field.column) + ": an empty parameter name in the header");
        table.names.push_back(trimmed(field.text));
      }
      continue;
    }
    if (fields.size() != table.names.size())
      throw ParameterTableError(where + "1: " + std::to_string(fields.size()) + " values for " + std::to_string(table.names.size()) +
                                " parameters in the header; give one value per column");
    std::vector<double> row;
    for (const Field& field : fields) {
      const std::string text = trimmed(field.text);
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0')
        throw ParameterTableError(where + std::to_string(field.column) + ": '" + text + "' is not a number (the value of '" +
                                  table.names[row.size()] + "')");
      row.push_back(value);
    }
    table.rows.push_back(std::move(row));
  }
  if (table.names.empty()) throw ParameterTableError(path + ":1:1: the table is empty; its first line names the parameters");
  if (table.rows.empty()) throw ParameterTableError(path + ":" + std::to_string(number) + ":1: the table has no rows; add one row of values per run");
  return table;
}

std::string sweepResultPath(const std::string& resultPath, std::size_t row, std::size_t rows) {
  std::string number = std::to_string(row);
  const std::size_t width = std::to_string(rows).size();
  if (number.size() < width) number.insert(0, width - number.size(), '0');
  const std::size_t slash = resultPath.find_last_of('/');
  const std::size_t dot = resultPath.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return resultPath + "_" + number;
  return resultPath.substr(0, dot) + "_" + number + resultPath.substr(dot);
}

}  // namespace vmt::runtime
