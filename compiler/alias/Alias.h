// Alias elimination: a = b, a = -b and a = constant removed before matching.
//
// Connections produce many trivial equations; removing them shrinks the system that matching,
// index reduction and the solver see. Aliases form sets (union-find with signs); each set keeps
// one representative variable, chosen so that a variable appearing under der() or with a
// stronger stateSelect stays. Start values, fixed and nominal move to the representative (with
// the sign); two different fixed=true start values in one set are an error naming both
// declarations. Every removed name stays available (as an alias, possibly negated, or a
// constant) for the result file.
#pragma once

#include <vector>

#include "dae/Dae.h"

namespace vmt::alias {

struct AliasResult {
  // Per DAE variable: the representative it is an alias of (itself when kept), and the sign.
  std::vector<std::uint32_t> representative;
  std::vector<bool> negated;
  // Per DAE variable: the constant or parameter expression it equals, or kNoNode.
  std::vector<dae::NodeId> value;
  std::vector<bool> removedEquation;  // per DAE equation
  std::vector<dae::NodeId> originalResidual;  // per DAE equation, before substitution
  std::vector<int> definedBy;  // per DAE variable: the removed equation that made it an alias, or -1
  std::size_t removedCount = 0;

  bool kept(std::uint32_t v) const { return representative[v] == v && value[v] == dae::kNoNode; }
};

// Finds aliases and rewrites the DAE's equations in terms of the representatives.
AliasResult eliminateAliases(dae::Dae& dae, DiagnosticSink& sink);

}  // namespace vmt::alias
