// Code generation: the index-reduced system -> C++ source of a vmt::runtime::Model.
//
// Layout of the solver vector y: first every state (differential, y' = its derivative node), then
// every other unknown node that is not the derivative of a state (algebraic: dummy derivatives
// and variables without derivative). Residual rows are the equations of the reduced system in BLT
// order. Each residual function evaluates every shared sub-expression once, as a numbered
// temporary in node order (the expression graph is topologically sorted by construction), so
// differentiated equations do not blow up the source.
//
// Not generated yet (reported as U002 instead): see docs/architecture.md (codegen and runtime).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flat/FlatModel.h"
#include "structure/StructuralAnalysis.h"

namespace vmt::codegen {

// Returns the C++ source, or nullopt with errors in `sink`. `location` renders a span as
// "file.mo:line" for the equation-source table.
struct GeneratedCode {
  std::string source;
  std::vector<std::string> linkFlags;  // from the Library annotations of external functions
};

// The analysis is not const: the Jacobian's derivatives are added to its expression graph.
std::optional<GeneratedCode> generate(const flat::FlatModel& model, structure::StructuralAnalysis& analysis,
                                    const std::function<std::string(const Span&)>& location, DiagnosticSink& sink);

}  // namespace vmt::codegen
