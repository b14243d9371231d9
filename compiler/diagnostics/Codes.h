// The diagnostic codes: one table, grouped by the phase that reports them (the letter), each
// code with one meaning. DiagnosticSink refuses an unregistered code as an internal error, and
// tests/compiler/diagnostic_codes_test checks the table against the sources and docs/language.md.
#pragma once

#include <span>
#include <string_view>

namespace vmt {

struct DiagnosticCode {
  std::string_view code;     // letter of the phase, three digits
  std::string_view meaning;  // what every diagnostic with this code is about
};

// Letter -> phase: P parse, L load, N name lookup, M modification, I instantiation, T types and
// dimensions, C connections, F flattening, A alias elimination, S structural analysis,
// U outside the supported subset, D driver.
std::span<const DiagnosticCode> diagnosticCodes();

// The entry of `code`, or null.
const DiagnosticCode* findDiagnosticCode(std::string_view code);

}  // namespace vmt
