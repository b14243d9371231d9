// Code generation: the index-reduced system -> C++ source of a vmt::runtime::Model.
//
// Where each unknown goes (solver vector, explicit unknowns, discrete variables, residual rows) is
// decided first, by Layout.h. Each residual function evaluates every shared sub-expression once, as a numbered
// temporary in node order (the expression graph is topologically sorted by construction), so
// differentiated equations do not blow up the source.
//
// Not generated yet (reported as U002 instead): see docs/architecture.md (codegen and runtime).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "codegen/Layout.h"
#include "flat/FlatModel.h"
#include "structure/StructuralAnalysis.h"

namespace vmt::codegen {

// Returns the C++ source, or nullopt with errors in `sink`. `location` renders a span as
// "file.mo:line" for the equation-source table.
struct GeneratedCode {
  std::string source;
  std::vector<std::string> linkFlags;  // from the Library annotations of external functions
};

// The layout of the solver vector (Layout.h), or nullopt with U002 in `sink`.
std::optional<SolverLayout> layout(const structure::StructuralAnalysis& analysis, DiagnosticSink& sink);

// The analysis is not const: the Jacobian's derivatives are added to its expression graph.
std::optional<GeneratedCode> generate(const flat::FlatModel& model, structure::StructuralAnalysis& analysis,
                                    const std::function<std::string(const Span&)>& location, DiagnosticSink& sink);

}  // namespace vmt::codegen
