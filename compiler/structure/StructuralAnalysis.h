// Structural analysis as a named, timed list of passes over the flat model:
//   lower (flat -> scalar DAE) -> alias -> index_reduce (matching, Pantelides, dummy derivatives)
//   -> blt -> initialization.
// Each pass's result is kept beside the DAE; each has a dump (vmtc --dump=dae|alias|match|index|blt)
// and `vmtc check` prints the summary (index, states, dummy derivatives, aliases, system sizes).
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "alias/Alias.h"
#include "blt/Blt.h"
#include "dae/Dae.h"
#include "flat/FlatModel.h"
#include "index_reduce/IndexReduction.h"
#include "initialization/Initialization.h"

namespace vmt::structure {

struct PassTiming {
  std::string name;
  double seconds = 0;
};

struct StructuralAnalysis {
  dae::Dae dae;
  alias::AliasResult aliases;
  index_reduce::IndexReduction reduced;
  blt::Blt blt;
  initialization::Initialization initialization;
  std::vector<PassTiming> timings;
};

// Runs the passes; stops at the first that reports errors (dumps of earlier passes stay usable).
// `lastPass` ends the list early: "dae", "alias", "match", "index", "blt" or "init".
std::optional<StructuralAnalysis> analyze(const flat::FlatModel& model, DiagnosticSink& sink, const std::string& lastPass = "init");

void printSummary(std::ostream& out, const StructuralAnalysis& analysis);
void printTimings(std::ostream& out, const StructuralAnalysis& analysis);
// Prints the result of one pass: "dae", "alias", "match", "index", "blt" or "init".
void dump(std::ostream& out, const StructuralAnalysis& analysis, const std::string& pass);

}  // namespace vmt::structure
