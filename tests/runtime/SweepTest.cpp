// The sweep's parameter table and result names (Sweep.h): RFC 4180 quoting, and every malformed
// table refused with file:line:col.
#include "solver/Sweep.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace vmt::runtime::test {
namespace {

std::string writeTable(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    readParameterTable(path);
  } catch (const ParameterTableError& e) {
    return e.what();
  }
  return "";
}

TEST(Sweep, TableWithQuotedNamesBlankLinesAndCrLf) {
  const ParameterTable table = readParameterTable(writeTable("quoted.csv", "\"x[1,2]\", k ,\"say \"\"hi\"\"\"\r\n\r\n1, 2.5e3 ,-3\r\n4,5,6\n"));
  ASSERT_EQ(table.names.size(), 3u);
  EXPECT_EQ(table.names[0], "x[1,2]");
  EXPECT_EQ(table.names[1], "k");
  EXPECT_EQ(table.names[2], "say \"hi\"");
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0][1], 2500.0);
  EXPECT_EQ(table.rows[0][2], -3.0);
  EXPECT_EQ(table.rows[1][0], 4.0);
}

TEST(Sweep, MalformedTablesNameTheirPlace) {
  const std::string row = writeTable("row.csv", "a,b\n1,2\n3\n");
  EXPECT_EQ(errorOf(row), row + ":3:1: 1 values for 2 parameters in the header; give one value per column");
  const std::string number = writeTable("number.csv", "a,b\n1,x2\n");
  EXPECT_EQ(errorOf(number), number + ":2:3: 'x2' is not a number (the value of 'b')");
  const std::string empty = writeTable("empty.csv", "a,b\n");
  EXPECT_EQ(errorOf(empty), empty + ":1:1: the table has no rows; add one row of values per run");
  const std::string quote = writeTable("quote.csv", "a,\"b\n");
  EXPECT_EQ(errorOf(quote), quote + ":1:3: a quoted name is not closed; end it with \"");
  const std::string name = writeTable("name.csv", "a,,c\n1,2,3\n");
  EXPECT_EQ(errorOf(name), name + ":1:3: an empty parameter name in the header");
  EXPECT_EQ(errorOf("/nonexistent/table.csv"),
            "/nonexistent/table.csv: cannot be read; give a CSV file with a header of parameter names and one row per run");
}

TEST(Sweep, ResultPathsCarryTheRowNumber) {
  EXPECT_EQ(sweepResultPath("out.mat", 7, 100), "out_007.mat");
  EXPECT_EQ(sweepResultPath("dir.v2/out.csv", 12, 12), "dir.v2/out_12.csv");
  EXPECT_EQ(sweepResultPath("runs/result", 3, 9), "runs/result_3");
}

}  // namespace
}  // namespace vmt::runtime::test
