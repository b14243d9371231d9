// The table of diagnostic codes (diagnostics/Codes.h) against the compiler's sources and the user
// documentation: each code is in the table once, with the letter of its phase; every code the
// sources report is in it and every entry is reported somewhere; docs/language.md lists each one.
#include "diagnostics/Codes.h"
#include "diagnostics/Diagnostics.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace vmt {
namespace {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Codes as the sources write them: a string literal "T020" (DiagnosticSink calls) or a bracketed
// error[D020] (the driver's own messages).
std::set<std::string> codesInSources() {
  const std::regex code(R"re("([A-Z][0-9]{3})"|error\[([A-Z][0-9]{3})\])re");
  std::set<std::string> codes;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(VMT_SOURCE_DIR "/compiler")) {
    const auto extension = entry.path().extension();
    if (extension != ".cpp" && extension != ".h" && extension != ".y" && extension != ".l") continue;
    if (entry.path().filename() == "Codes.cpp") continue;
    const std::string text = readFile(entry.path());
    for (std::sregex_iterator it(text.begin(), text.end(), code), end; it != end; ++it)
      codes.insert((*it)[1].matched ? (*it)[1].str() : (*it)[2].str());
  }
  return codes;
}

TEST(DiagnosticCodes, EachCodeOnceWithTheLetterOfItsPhase) {
  std::set<std::string_view> seen;
  const std::string letters = "PLNMITCFASUD";
  for (const DiagnosticCode& entry : diagnosticCodes()) {
    EXPECT_TRUE(seen.insert(entry.code).second) << entry.code << " is in the table twice";
    ASSERT_EQ(entry.code.size(), 4u) << entry.code;
    EXPECT_NE(letters.find(entry.code[0]), std::string::npos) << entry.code << " has no phase letter";
    EXPECT_FALSE(entry.meaning.empty()) << entry.code;
  }
}

TEST(DiagnosticCodes, TheSourcesReportExactlyTheCodesOfTheTable) {
  const std::set<std::string> used = codesInSources();
  for (const std::string& code : used) EXPECT_NE(findDiagnosticCode(code), nullptr) << code << " is used but not in Codes.cpp";
  for (const DiagnosticCode& entry : diagnosticCodes())
    EXPECT_TRUE(used.count(std::string(entry.code))) << entry.code << " is in Codes.cpp but never reported";
}

TEST(DiagnosticCodes, TheLanguageDocumentationListsEveryCode) {
  const std::string docs = readFile(VMT_SOURCE_DIR "/docs/language.md");
  for (const DiagnosticCode& entry : diagnosticCodes())
    EXPECT_NE(docs.find("| " + std::string(entry.code) + " "), std::string::npos) << entry.code << " is missing from docs/language.md";
}

TEST(DiagnosticCodes, AnUnregisteredCodeIsAnInternalError) {
  DiagnosticSink sink;
  EXPECT_THROW(sink.error("Q999", {}, "a code nobody defined"), InternalError);
  EXPECT_NO_THROW(sink.error("T020", {}, "a type mismatch"));
}

}  // namespace
}  // namespace vmt
