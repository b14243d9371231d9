#include "structure/StructuralAnalysis.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <ostream>

#include "dae/Lower.h"

namespace vmt::structure {

namespace {

const std::vector<std::string>& passOrder() {
  static const std::vector<std::string> order = {"dae", "alias", "index", "blt", "init"};
  return order;
}

std::string nodeName(const StructuralAnalysis& a, int node) {
  const auto& n = a.reduced.nodes[static_cast<std::size_t>(node)];
  return a.dae.variableName(n.variable, n.order);
}

std::string equationLabel(const StructuralAnalysis& a, int e) {
  const auto& eq = a.reduced.equations[static_cast<std::size_t>(e)];
  const dae::Equation& source = a.dae.equations[static_cast<std::size_t>(eq.source)];
  std::string label = "line " + std::to_string(source.span.begin.line);
  for (int k = 0; k < eq.differentiations; ++k) label = "d/dt " + label;
  return label;
}

// "k of {x, y, ...}" per dynamic state set: the states are chosen among those at run time.
std::string stateSetList(const StructuralAnalysis& a, const index_reduce::StateSet& set) {
  std::string names;
  for (int u : set.candidates) names += (names.empty() ? "" : ", ") + nodeName(a, a.reduced.nodes[static_cast<std::size_t>(u)].integral);
  return std::to_string(set.states.size()) + " of {" + names + "}";
}

std::string stateSetSummary(const StructuralAnalysis& a) {
  if (a.reduced.stateSets.empty()) return "";
  std::string text = "  dynamic state sets: " + std::to_string(a.reduced.stateSets.size()) + ":";
  for (std::size_t k = 0; k < a.reduced.stateSets.size(); ++k) text += (k ? "; " : " ") + stateSetList(a, a.reduced.stateSets[k]);
  return text + " (chosen at run time)\n";
}

}  // namespace

std::optional<StructuralAnalysis> analyze(const flat::FlatModel& model, DiagnosticSink& sink, const std::string& lastPass) {
  StructuralAnalysis analysis;
  std::size_t last = static_cast<std::size_t>(std::find(passOrder().begin(), passOrder().end(), lastPass == "match" ? "blt" : lastPass) - passOrder().begin());
  auto timed = [&](const std::string& name, const std::function<bool()>& pass) {
    auto start = std::chrono::steady_clock::now();
    bool ok = pass();
    analysis.timings.push_back({name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
    return ok && !sink.hasErrors();
  };
  if (!timed("lower", [&] {
        auto lowered = dae::lower(model, sink);
        if (lowered) analysis.dae = std::move(*lowered);
        return lowered.has_value();
      }))
    return std::nullopt;
  if (last == 0) return analysis;
  if (!timed("alias", [&] {
        analysis.aliases = alias::eliminateAliases(analysis.dae, sink);
        return true;
      }))
    return std::nullopt;
  if (last == 1) return analysis;
  if (!timed("index_reduce", [&] { return index_reduce::reduceIndex(analysis.dae, analysis.aliases, analysis.reduced, sink); }))
    return std::nullopt;
  if (last == 2) return analysis;
  if (!timed("blt", [&] { return blt::sortBlocks(analysis.dae, analysis.reduced, analysis.blt, sink); })) return std::nullopt;
  if (last == 3) return analysis;
  if (!timed("initialization", [&] {
        return initialization::analyzeInitialization(analysis.dae, analysis.aliases, analysis.reduced, analysis.initialization, sink);
      }))
    return std::nullopt;
  return analysis;
}

void printSummary(std::ostream& out, const StructuralAnalysis& a) {
  std::vector<std::string> states, dummies;
  for (std::size_t u = 0; u < a.reduced.nodes.size(); ++u) {
    if (a.reduced.isState[u]) states.push_back(nodeName(a, static_cast<int>(u)));
    if (a.reduced.isDummy[u]) dummies.push_back(nodeName(a, static_cast<int>(u)));
  }
  auto list = [](const std::vector<std::string>& names) {
    std::string text;
    for (std::size_t i = 0; i < names.size() && i < 12; ++i) text += (i ? ", " : "") + names[i];
    if (names.size() > 12) text += ", ... (" + std::to_string(names.size()) + " in all)";
    return text.empty() ? std::string("none") : text;
  };
  // Index m + 1 after m differentiations; without any, 1 if algebraic unknowns exist (else an ODE).
  bool hasAlgebraic = std::any_of(a.reduced.nodes.begin(), a.reduced.nodes.end(),
                                  [](const index_reduce::VariableNode& n) { return n.order == 0 && n.derivative < 0; });
  int structuralIndex = a.reduced.index > 0 ? a.reduced.index + 1 : (hasAlgebraic ? 1 : 0);
  out << "  aliases removed:  " << a.aliases.removedCount << '\n'
      << "  index:            " << structuralIndex << " (" << a.reduced.differentiatedEquations << " equations differentiated)\n"
      << "  states:           " << states.size() << ": " << list(states) << '\n'
      << "  dummy derivatives: " << dummies.size() << ": " << list(dummies) << '\n'
      << stateSetSummary(a)
      << "  blocks:           " << a.blt.blocks.size() << " (" << a.blt.explicitCount << " explicit assignments)\n"
      << "  implicit system:  " << a.blt.implicitSize << " equations, " << a.blt.algebraicLoops << " algebraic loops (largest "
      << a.blt.largestLoop << ")";
  if (a.blt.tornSize != a.blt.implicitSize) out << ", torn to " << a.blt.tornSize << " iteration variables";
  out << '\n';
  const auto& init = a.initialization;
  out << "  initialization:   " << init.conditions.size() << " conditions (" << init.conditions.size() - static_cast<std::size_t>(init.defaultedStates)
      << " given, " << init.defaultedStates << " states at their start values), "
      << (init.startValuesOnly ? "start values of the states" : "solved as a system") << '\n';
}

void printTimings(std::ostream& out, const StructuralAnalysis& a) {
  out << "pass timings:\n";
  for (const PassTiming& t : a.timings) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "  %-14s %10.3f ms\n", t.name.c_str(), t.seconds * 1000);
    out << buffer;
  }
}

void dump(std::ostream& out, const StructuralAnalysis& a, const std::string& pass) {
  const dae::Dae& d = a.dae;
  if (pass == "dae") {
    out << "dae " << d.name << ": " << d.variables.size() << " variables, " << d.parameters.size() << " parameters, "
        << d.equations.size() << " equations\n";
    for (const auto& v : d.variables) out << "  variable " << v.name << (v.discrete ? " (discrete)" : "") << (v.fixed ? " fixed" : "") << '\n';
    for (const auto& p : d.parameters) {
      out << "  " << (p.input ? "input " : p.constant ? "constant " : "parameter ") << p.name;
      if (p.binding != dae::kNoNode) out << " = " << d.toString(p.binding);
      out << '\n';
    }
    for (const auto& eq : d.equations) out << "  " << (eq.inWhen ? "when " : "") << "0 = " << d.toString(eq.residual) << "  // line " << eq.span.begin.line << '\n';
    return;
  }
  if (pass == "alias") {
    out << "aliases of " << d.name << ": " << a.aliases.removedCount << " equations removed\n";
    for (std::uint32_t v = 0; v < d.variables.size(); ++v) {
      if (a.aliases.value[v] != dae::kNoNode) out << "  " << d.variables[v].name << " = " << d.toString(a.aliases.value[v]) << '\n';
      else if (a.aliases.representative[v] != v)
        out << "  " << d.variables[v].name << " = " << (a.aliases.negated[v] ? "-" : "") << d.variables[a.aliases.representative[v]].name << '\n';
    }
    return;
  }
  if (pass == "index") {
    out << "index reduction of " << d.name << ": " << a.reduced.differentiatedEquations << " equations differentiated\n";
    for (std::size_t e = 0; e < a.reduced.equations.size(); ++e) {
      const auto& eq = a.reduced.equations[e];
      if (eq.derivativeOf < 0) continue;
      out << "  " << equationLabel(a, static_cast<int>(e)) << ": 0 = " << d.toString(eq.residual) << '\n';
    }
    for (std::size_t u = 0; u < a.reduced.nodes.size(); ++u) {
      if (a.reduced.isState[u]) out << "  state " << nodeName(a, static_cast<int>(u)) << '\n';
    }
    for (std::size_t u = 0; u < a.reduced.nodes.size(); ++u) {
      if (a.reduced.isDummy[u]) out << "  dummy derivative " << nodeName(a, static_cast<int>(u)) << '\n';
    }
    for (std::size_t k = 0; k < a.reduced.stateSets.size(); ++k) {
      const auto& set = a.reduced.stateSets[k];
      out << "  dynamic state set " << k + 1 << ": " << stateSetList(a, set) << ", pivoting the Jacobian of ";
      for (std::size_t i = 0; i < set.constraints.size(); ++i) out << (i ? ", " : "") << equationLabel(a, set.constraints[i]);
      out << '\n';
      for (int e : set.equations) out << "    " << d.equations[static_cast<std::size_t>(a.reduced.equations[static_cast<std::size_t>(e)].source)].text << '\n';
    }
    return;
  }
  if (pass == "match") {
    std::map<int, int> unknownOf;
    for (const auto& block : a.blt.blocks) {
      for (std::size_t k = 0; k < block.equations.size(); ++k) unknownOf[block.equations[k]] = block.unknowns[k];
    }
    out << "matching of " << d.name << ":\n";
    for (const auto& [e, u] : unknownOf) out << "  " << equationLabel(a, e) << " -> " << nodeName(a, u) << '\n';
    return;
  }
  if (pass == "init") {
    const auto& init = a.initialization;
    out << "initialization of " << d.name << ": " << init.conditions.size() << " conditions, "
        << (init.startValuesOnly ? "start values of the states" : "solved as a system with the equations") << '\n';
    for (const auto& c : init.conditions) {
      static const char* const kinds[] = {"initial equation", "fixed start", "state start"};
      out << "  " << kinds[static_cast<int>(c.kind)] << ": 0 = " << d.toString(c.residual) << "  // line " << c.span.begin.line << '\n';
    }
    return;
  }
  if (pass == "blt") {
    out << "blt of " << d.name << ": " << a.blt.blocks.size() << " blocks\n";
    for (std::size_t b = 0; b < a.blt.blocks.size(); ++b) {
      const auto& block = a.blt.blocks[b];
      if (block.isExplicit) {
        out << "  " << b + 1 << ": " << nodeName(a, block.unknowns[0]) << " := " << d.toString(block.solution) << "  // "
            << equationLabel(a, block.equations[0]) << '\n';
        continue;
      }
      out << "  " << b + 1 << ": implicit, " << block.equations.size() << " equation" << (block.equations.size() == 1 ? "" : "s") << " for";
      for (int u : block.unknowns) out << ' ' << nodeName(a, u);
      out << '\n';
      for (int e : block.equations) out << "     0 = " << d.toString(a.reduced.equations[static_cast<std::size_t>(e)].residual) << "  // " << equationLabel(a, e) << '\n';
      if (block.inner.empty()) continue;
      out << "     torn: iterating on";
      for (int u : block.tearUnknowns) out << ' ' << nodeName(a, u);
      out << '\n';
      for (const auto& assignment : block.inner)
        out << "       " << nodeName(a, assignment.unknown) << " := " << d.toString(assignment.solution) << "  // "
            << equationLabel(a, assignment.equation) << '\n';
    }
  }
}

}  // namespace vmt::structure
