// libFuzzer target for the parser: any bytes must give diagnostics, never a crash, a hang or a
// sanitizer report. Built only with -DVMT_FUZZ=ON; scripts/fuzz builds and runs it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "parser/ParseDriver.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  vmt::SourceManager sources;
  vmt::DiagnosticSink sink;
  std::int32_t file = sources.addFile("fuzz.mo", text);
  vmt::parser::parseFile(sources, file, sink);
  vmt::parser::parseExpression(sources, file, sink);
  // Formatting reads the spans back against the source lines.
  for (const vmt::Diagnostic& diagnostic : sink.diagnostics()) vmt::formatDiagnostic(diagnostic, sources);
  return 0;
}
