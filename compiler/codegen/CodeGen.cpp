#include "codegen/CodeGen.h"

#include "codegen/Generator.h"

namespace vmt::codegen {
namespace {

void reportUnsupported(DiagnosticSink& sink, const Unsupported& u, const Span& where) {
  sink.error("U002", u.where.valid() ? u.where : where, "not supported by code generation yet: " + u.message,
             "the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later");
}

}  // namespace

std::optional<SolverLayout> layout(const structure::StructuralAnalysis& analysis, DiagnosticSink& sink) {
  try {
    return layOut(analysis);
  } catch (const Unsupported& u) {
    reportUnsupported(sink, u, {});
    return std::nullopt;
  }
}

std::optional<GeneratedCode> generate(const flat::FlatModel& model, structure::StructuralAnalysis& analysis,
                                      const std::function<std::string(const Span&)>& location, DiagnosticSink& sink) {
  const std::optional<SolverLayout> solverLayout = layout(analysis, sink);
  if (!solverLayout) return std::nullopt;
  Generator generator(model, analysis, *solverLayout, location);
  try {
    return generator.run();
  } catch (const Unsupported& u) {
    reportUnsupported(sink, u, generator.where());
    return std::nullopt;
  }
}

}  // namespace vmt::codegen
