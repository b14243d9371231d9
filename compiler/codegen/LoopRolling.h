// Loop rolling: consecutive generated rows that differ only in their array indices become a loop.
//
// The scalar DAE unrolls every for-equation and array equation, so generated functions are long
// runs of statements of one shape: r[5] = yp[5] - (y[4] - y[5]), r[6] = yp[6] - (y[5] - y[6]), ...
// Compiling such straight-line code takes the C++ compiler time superlinear in its length. A Row
// is the statements of one assignment; RowWriter compares each row with the next after replacing
// every integer array index by a placeholder and every temporary by a name local to the row. A
// run of at least kMinimumRun units (of 1 to kWidestUnit rows each) with equal shapes whose
// indices advance by a constant stride per position is written as one `for` loop with the
// indices as affine functions of its counter.
// A row whose temporaries are used by other rows (shared subexpressions), or which uses theirs,
// is written as it is.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace vmt::codegen {

struct Row {
  std::vector<std::string> lines;  // statements without indentation, in order
  std::string comment;             // what the row computes (for the reader)
  bool rollable = true;            // false: it shares temporaries with other rows
};

class RowWriter {
 public:
  static constexpr std::size_t kMinimumRun = 4;  // units in a loop
  static constexpr std::size_t kWidestUnit = 4;  // rows per unit (a loop body), e.g. 2 Jacobian entries per column

  void add(Row row) { rows_.push_back(std::move(row)); }
  bool empty() const { return rows_.empty(); }
  // Writes every row, rolled where possible, and forgets them.
  void write(std::ostream& out, const std::string& indent);

 private:
  struct Shape {
    std::string text;            // the lines with indices and temporaries abstracted
    std::vector<long long> indices;
  };
  static Shape shapeOf(const Row& row);
  void writeLoop(std::ostream& out, const std::string& indent, std::size_t first, std::size_t width, std::size_t units,
                 const std::vector<Shape>& shapes) const;

  std::vector<Row> rows_;
};

}  // namespace vmt::codegen
