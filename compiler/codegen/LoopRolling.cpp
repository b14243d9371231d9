#include "codegen/LoopRolling.h"

#include <cctype>
#include <map>
#include <ostream>

namespace vmt::codegen {

namespace {

bool identifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Calls onIndex(position of the digits, length) for every [digits] and onTemporary(position,
// length) for every temporary t<digits> in `line`, then the text between them via onText.
template <typename Text, typename Index, typename Temporary>
void scan(const std::string& line, Text onText, Index onIndex, Temporary onTemporary) {
  std::size_t i = 0, plain = 0;
  bool inString = false;
  while (i < line.size()) {
    const char c = line[i];
    if (c == '"' && (i == 0 || line[i - 1] != '\\')) inString = !inString;
    if (!inString && c == '[' && i + 1 < line.size() && std::isdigit(static_cast<unsigned char>(line[i + 1]))) {
      std::size_t end = i + 1;
      while (end < line.size() && std::isdigit(static_cast<unsigned char>(line[end]))) ++end;
      if (end < line.size() && line[end] == ']') {
        onText(plain, i + 1 - plain);
        onIndex(i + 1, end - i - 1);
        plain = end;
        i = end;
        continue;
      }
    }
    if (!inString && c == 't' && (i == 0 || !identifierChar(line[i - 1])) && i + 1 < line.size() &&
        std::isdigit(static_cast<unsigned char>(line[i + 1]))) {
      std::size_t end = i + 1;
      while (end < line.size() && std::isdigit(static_cast<unsigned char>(line[end]))) ++end;
      if (end == line.size() || !identifierChar(line[end])) {
        onText(plain, i - plain);
        onTemporary(i, end - i);
        plain = end;
        i = end;
        continue;
      }
    }
    ++i;
  }
  onText(plain, line.size() - plain);
}

std::string affine(long long start, long long stride) {
  if (stride == 0) return std::to_string(start);
  std::string k = stride == 1 ? "k" : stride == -1 ? "-k" : std::to_string(stride) + " * k";
  if (start == 0) return k;
  return std::to_string(start) + (stride < 0 ? " - " + (stride == -1 ? std::string("k") : std::to_string(-stride) + " * k") : " + " + k);
}

}  // namespace

RowWriter::Shape RowWriter::shapeOf(const Row& row) {
  Shape shape;
  std::map<std::string, std::size_t> temporaries;
  for (const std::string& line : row.lines) {
    scan(
        line, [&](std::size_t from, std::size_t length) { shape.text.append(line, from, length); },
        [&](std::size_t from, std::size_t length) {
          shape.text += '#';
          shape.indices.push_back(std::stoll(line.substr(from, length)));
        },
        [&](std::size_t from, std::size_t length) {
          auto [it, added] = temporaries.emplace(line.substr(from, length), temporaries.size());
          shape.text += "l" + std::to_string(it->second);
          (void)added;
        });
    shape.text += '\n';
  }
  return shape;
}

void RowWriter::write(std::ostream& out, const std::string& indent) {
  std::vector<Shape> shapes;
  shapes.reserve(rows_.size());
  for (const Row& row : rows_) shapes.push_back(row.rollable ? shapeOf(row) : Shape{});
  // Units of `width` consecutive rows: equal when every row has the shape of its counterpart.
  auto same = [&](std::size_t a, std::size_t b, std::size_t width) {
    if (b + width > rows_.size()) return false;
    for (std::size_t i = 0; i < width; ++i) {
      if (!rows_[a + i].rollable || !rows_[b + i].rollable || shapes[a + i].text != shapes[b + i].text) return false;
    }
    return true;
  };
  auto difference = [&](std::size_t a, std::size_t b, std::size_t width) {
    std::vector<long long> d;
    for (std::size_t i = 0; i < width; ++i) {
      for (std::size_t k = 0; k < shapes[a + i].indices.size(); ++k) d.push_back(shapes[b + i].indices[k] - shapes[a + i].indices[k]);
    }
    return d;
  };
  // The number of units of `width` rows from `first` whose indices advance by a constant stride.
  auto runLength = [&](std::size_t first, std::size_t width) {
    if (!same(first, first + width, width)) return std::size_t{1};
    const std::vector<long long> stride = difference(first, first + width, width);
    std::size_t units = 2;
    while (same(first, first + units * width, width) &&
           difference(first + (units - 1) * width, first + units * width, width) == stride)
      ++units;
    return units;
  };
  for (std::size_t first = 0; first < rows_.size();) {
    std::size_t bestWidth = 1, bestUnits = 1;
    for (std::size_t width = 1; width <= kWidestUnit && bestUnits * bestWidth < kMinimumRun * width; ++width) {
      const std::size_t units = runLength(first, width);
      if (units >= kMinimumRun && units * width > bestUnits * bestWidth) {
        bestWidth = width;
        bestUnits = units;
      }
    }
    if (bestUnits >= kMinimumRun) {
      writeLoop(out, indent, first, bestWidth, bestUnits, shapes);
      first += bestWidth * bestUnits;
      continue;
    }
    const Row& row = rows_[first];
    for (std::size_t i = 0; i < row.lines.size(); ++i) {
      out << indent << row.lines[i];
      if (i + 1 == row.lines.size() && !row.comment.empty()) out << "  // " << row.comment;
      out << '\n';
    }
    ++first;
  }
  rows_.clear();
}

void RowWriter::writeLoop(std::ostream& out, const std::string& indent, std::size_t first, std::size_t width, std::size_t units,
                          const std::vector<Shape>& shapes) const {
  const std::string& from = rows_[first].comment;
  const std::string& to = rows_[first + width * units - 1].comment;
  out << indent << "for (int k = 0; k < " << units << "; ++k) {";
  if (!from.empty()) out << "  // " << from << (to == from ? "" : " .. " + to);
  out << '\n';
  for (std::size_t i = 0; i < width; ++i) {
    const auto& start = shapes[first + i].indices;
    const auto& second = shapes[first + width + i].indices;
    std::map<std::string, std::size_t> temporaries;
    std::size_t position = 0;
    for (const std::string& line : rows_[first + i].lines) {
      std::string text;
      scan(
          line, [&](std::size_t from, std::size_t length) { text.append(line, from, length); },
          [&](std::size_t, std::size_t) {
            text += affine(start[position], second[position] - start[position]);
            ++position;
          },
          [&](std::size_t from, std::size_t length) {
            auto it = temporaries.emplace(line.substr(from, length), temporaries.size()).first;
            text += "l" + std::to_string(i) + "_" + std::to_string(it->second);
          });
      out << indent << "  " << text << '\n';
    }
  }
  out << indent << "}\n";
}

}  // namespace vmt::codegen
