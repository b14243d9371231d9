// Diagnostics: source files, spans and the sink every phase reports into.
//
// Every phase reports user errors into one DiagnosticSink instead of throwing, so that a run can show
// several errors at once. A diagnostic prints clang-style:
//
//   model.mo:12:5: error[N001]: undefined name 'lenght'
//      12 |     parameter Real l = lenght;
//         |                        ^~~~~~
//   help: did you mean 'length'?
//
// Error codes are grouped by phase: P parse, L load, N name lookup, M modification, I instantiate,
// T types and dimensions, C connections, F flatten, U unsupported feature, D driver.
// Internal invariants use VMT_INTERNAL_ERROR, which names the compiler source location.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <source_location>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace vmt {

struct SourceFile {
  std::string path;
  std::string text;
  std::vector<std::size_t> lineStarts;  // byte offset of each line's first character
};

// 1-based line and column; column counts bytes.
struct SourceLocation {
  std::int32_t line = 0;
  std::int32_t column = 0;
};

struct Span {
  std::int32_t file = -1;  // index into SourceManager, -1 = no location
  SourceLocation begin;
  SourceLocation end;  // inclusive last character
  bool valid() const { return file >= 0; }
};

class SourceManager {
 public:
  std::int32_t addFile(std::string path, std::string text);
  const SourceFile& file(std::int32_t id) const { return files_.at(static_cast<std::size_t>(id)); }
  std::string_view lineText(std::int32_t fileId, std::int32_t line) const;
  std::size_t fileCount() const { return files_.size(); }

 private:
  std::vector<SourceFile> files_;
};

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;
  Span span;
  std::string message;
  std::string help;
};

class DiagnosticSink {
 public:
  void report(Diagnostic diagnostic);
  void error(std::string code, const Span& span, std::string message, std::string help = {});
  void warning(std::string code, const Span& span, std::string message, std::string help = {});
  // "not supported: <feature>" with the common help text.
  void unsupported(const Span& span, std::string_view feature);

  bool hasErrors() const { return errorCount_ > 0; }
  std::size_t errorCount() const { return errorCount_; }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

  // Prints every diagnostic in report order.
  void print(std::ostream& out, const SourceManager& sources) const;

 private:
  std::vector<Diagnostic> diagnostics_;
  std::size_t errorCount_ = 0;
};

std::string formatDiagnostic(const Diagnostic& diagnostic, const SourceManager& sources);

// Thrown for broken compiler invariants, never for user errors.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void internalError(std::string_view what,
                                std::source_location where = std::source_location::current());

// Damerau-free Levenshtein distance, used for "did you mean" suggestions.
std::size_t editDistance(std::string_view a, std::string_view b);
// The closest candidate within a distance that scales with the name length, or "".
std::string closestName(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace vmt

#define VMT_INTERNAL_ERROR(what) ::vmt::internalError(what)
