#include "diagnostics/Diagnostics.h"

#include "diagnostics/Codes.h"

#include <algorithm>
#include <ostream>
#include <sstream>

namespace vmt {

std::int32_t SourceManager::addFile(std::string path, std::string text) {
  SourceFile file;
  file.path = std::move(path);
  file.text = std::move(text);
  file.lineStarts.push_back(0);
  for (std::size_t i = 0; i < file.text.size(); ++i) {
    if (file.text[i] == '\n') file.lineStarts.push_back(i + 1);
  }
  files_.push_back(std::move(file));
  return static_cast<std::int32_t>(files_.size() - 1);
}

std::string_view SourceManager::lineText(std::int32_t fileId, std::int32_t line) const {
  if (fileId < 0 || static_cast<std::size_t>(fileId) >= files_.size()) return {};
  const SourceFile& f = files_[static_cast<std::size_t>(fileId)];
  if (line < 1 || static_cast<std::size_t>(line) > f.lineStarts.size()) return {};
  std::size_t start = f.lineStarts[static_cast<std::size_t>(line - 1)];
  std::size_t stop = f.text.find('\n', start);
  if (stop == std::string::npos) stop = f.text.size();
  if (stop > start && f.text[stop - 1] == '\r') --stop;
  return std::string_view(f.text).substr(start, stop - start);
}

void DiagnosticSink::report(Diagnostic diagnostic) {
  if (findDiagnosticCode(diagnostic.code) == nullptr) VMT_INTERNAL_ERROR("diagnostic code '" + diagnostic.code + "' is not in diagnostics/Codes.cpp");
  if (diagnostic.severity == Severity::Error) ++errorCount_;
  diagnostics_.push_back(std::move(diagnostic));
}

void DiagnosticSink::error(std::string code, const Span& span, std::string message, std::string help) {
  report({Severity::Error, std::move(code), span, std::move(message), std::move(help)});
}

void DiagnosticSink::warning(std::string code, const Span& span, std::string message, std::string help) {
  report({Severity::Warning, std::move(code), span, std::move(message), std::move(help)});
}

void DiagnosticSink::unsupported(const Span& span, std::string_view feature) {
  error("U001", span, "not supported: " + std::string(feature),
        "VMT accepts a strict subset of Modelica 3.6; see docs/language.md for what is supported");
}

static const char* severityName(Severity severity) {
  switch (severity) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

std::string formatDiagnostic(const Diagnostic& d, const SourceManager& sources) {
  std::ostringstream out;
  if (d.span.valid()) {
    out << sources.file(d.span.file).path << ':' << d.span.begin.line << ':' << d.span.begin.column << ": ";
  } else {
    out << "vmtc: ";
  }
  out << severityName(d.severity);
  if (!d.code.empty()) out << '[' << d.code << ']';
  out << ": " << d.message << '\n';
  if (d.span.valid()) {
    std::string_view line = sources.lineText(d.span.file, d.span.begin.line);
    if (!line.empty()) {
      std::string number = std::to_string(d.span.begin.line);
      std::string gutter(number.size(), ' ');
      out << ' ' << number << " | " << line << '\n';
      out << ' ' << gutter << " | ";
      int first = std::max(1, d.span.begin.column);
      int last = d.span.end.line == d.span.begin.line ? std::max(first, d.span.end.column) : first;
      last = std::min<int>(last, static_cast<int>(line.size()) > 0 ? static_cast<int>(line.size()) : first);
      if (last < first) last = first;
      for (int c = 1; c < first; ++c) out << (line.size() >= static_cast<std::size_t>(c) && line[c - 1] == '\t' ? '\t' : ' ');
      out << '^';
      for (int c = first + 1; c <= last; ++c) out << '~';
      out << '\n';
    }
  }
  if (!d.help.empty()) out << "help: " << d.help << '\n';
  return out.str();
}

void DiagnosticSink::print(std::ostream& out, const SourceManager& sources) const {
  for (const Diagnostic& d : diagnostics_) out << formatDiagnostic(d, sources);
}

void internalError(std::string_view what, std::source_location where) {
  std::ostringstream message;
  message << "internal error: " << what << " (at " << where.file_name() << ':' << where.line() << ')';
  throw InternalError(message.str());
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string closestName(std::string_view name, const std::vector<std::string>& candidates) {
  std::size_t limit = std::max<std::size_t>(1, name.size() / 3);
  std::string best;
  std::size_t bestDistance = limit + 1;
  for (const std::string& candidate : candidates) {
    std::size_t distance = editDistance(name, candidate);
    if (distance < bestDistance || (distance == bestDistance && candidate < best)) {
      bestDistance = distance;
      best = candidate;
    }
  }
  return bestDistance <= limit ? best : std::string();
}

}  // namespace vmt
