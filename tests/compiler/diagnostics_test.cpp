#include <gtest/gtest.h>

#include "diagnostics/Diagnostics.h"

namespace vmt {
namespace {

TEST(Diagnostics, FormatsLocationSourceLineCaretAndHelp) {
  SourceManager sources;
  std::int32_t file = sources.addFile("m.mo", "model M\n  Real x = lenght;\nend M;\n");
  DiagnosticSink sink;
  sink.error("N001", Span{file, {2, 12}, {2, 17}}, "undefined name 'lenght'", "did you mean 'length'?");
  EXPECT_EQ(formatDiagnostic(sink.diagnostics()[0], sources),
            "m.mo:2:12: error[N001]: undefined name 'lenght'\n"
            " 2 |   Real x = lenght;\n"
            "   |            ^~~~~~\n"
            "help: did you mean 'length'?\n");
  EXPECT_TRUE(sink.hasErrors());
}

TEST(Diagnostics, WarningsDoNotCountAsErrors) {
  DiagnosticSink sink;
  sink.warning("S020", {}, "careful");
  EXPECT_FALSE(sink.hasErrors());
  EXPECT_EQ(sink.diagnostics().size(), 1u);
}

TEST(Diagnostics, ClosestNameSuggestsWithinScaledDistance) {
  EXPECT_EQ(closestName("lenght", {"length", "width"}), "length");
  EXPECT_EQ(closestName("q", {"length", "width"}), "");
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);  // the textbook Levenshtein example
}

TEST(Diagnostics, InternalErrorNamesCompilerLocation) {
  try {
    VMT_INTERNAL_ERROR("broken invariant");
    FAIL();
  } catch (const InternalError& e) {
    EXPECT_NE(std::string(e.what()).find("internal error: broken invariant (at "), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("diagnostics_test.cpp"), std::string::npos);
  }
}

}  // namespace
}  // namespace vmt
