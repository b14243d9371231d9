// vmtc: the VMT model compiler. The driver reads as the pipeline:
//   load (files + library path) -> parse -> instantiate -> flatten -> print / count.
// Exit codes: 0 success, 1 the model has errors (diagnostics printed), 2 bad command line.
#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>

#include "flat/Check.h"
#include "flat/Printer.h"
#include "flatten/Flatten.h"
#include "instantiate/Instantiate.h"
#include "load/Loader.h"
#include "structure/StructuralAnalysis.h"

namespace {

struct Options {
  bool timings = false;
  std::vector<std::string> files;
  std::vector<std::string> libraryDirectories;
  std::string model;
};

// Runs the front end; returns the flat model, or nullopt when errors were reported.
std::optional<vmt::flat::FlatModel> frontEnd(const Options& options, vmt::SourceManager& sources, vmt::DiagnosticSink& sink,
                                             vmt::flat::ModelCounts& counts) {
  vmt::load::Loader loader(sources, sink, vmt::load::Loader::defaultSearchPath(options.libraryDirectories));
  for (const std::string& file : options.files) loader.loadFile(file);
  if (sink.hasErrors()) return std::nullopt;
  vmt::instantiate::Instantiator instantiator(loader, sink);
  vmt::instantiate::Instance* top = instantiator.instantiateModel(options.model);
  if (!top || sink.hasErrors()) return std::nullopt;
  vmt::flat::FlatModel model = vmt::flatten::flatten(instantiator, *top, options.model);
  if (sink.hasErrors()) return std::nullopt;
  counts = vmt::flat::checkModel(model, sink);
  if (sink.hasErrors()) return std::nullopt;
  return model;
}

int report(const vmt::DiagnosticSink& sink, const vmt::SourceManager& sources, int code) {
  sink.print(std::cerr, sources);
  if (sink.errorCount() > 0) {
    std::cerr << sink.errorCount() << (sink.errorCount() == 1 ? " error" : " errors") << " found\n";
  }
  return code;
}

int runFlatten(const Options& options) {
  vmt::SourceManager sources;
  vmt::DiagnosticSink sink;
  vmt::flat::ModelCounts counts;
  auto model = frontEnd(options, sources, sink, counts);
  if (!model) return report(sink, sources, 1);
  vmt::flat::printModel(std::cout, *model);
  return report(sink, sources, 0);
}

int runCheck(const Options& options) {
  vmt::SourceManager sources;
  vmt::DiagnosticSink sink;
  vmt::flat::ModelCounts counts;
  auto model = frontEnd(options, sources, sink, counts);
  if (!model) return report(sink, sources, 1);
  long long determined = counts.determined();
  std::cout << "model " << model->name << '\n'
            << "  variables:        " << counts.variables << " scalars (" << counts.unknowns << " unknowns, "
            << counts.topLevelInputs << " top-level inputs, " << counts.parameters << " parameters, " << counts.constants
            << " constants)\n"
            << "  state candidates: " << counts.stateCandidates << '\n'
            << "  equations:        " << determined << " (" << counts.initialEquations << " initial"
            << (counts.topLevelFlows ? ", " + std::to_string(counts.topLevelFlows) + " flows of top-level connectors" : std::string()) << ")\n"
            << "  balanced:         " << (counts.balanced() ? "yes" : "no") << '\n';
  if (!counts.balanced()) {
    sink.error("D010", model->variables.empty() ? vmt::Span{} : model->variables.front().span,
               "model '" + model->name + "' is not balanced: " + std::to_string(determined) + " equations for " +
                   std::to_string(counts.unknowns) + " unknowns",
               determined > counts.unknowns ? "remove equations or add variables (MLS 4.7)"
                                            : "add equations or bind variables (MLS 4.7)");
    return report(sink, sources, 1);
  }
  if (counts.topLevelFlows > 0) {
    std::cout << "  structural analysis: skipped, the model has top-level connectors (check a model that connects it)\n";
    return report(sink, sources, 0);
  }
  auto analysis = vmt::structure::analyze(*model, sink);
  if (!analysis) return report(sink, sources, 1);
  vmt::structure::printSummary(std::cout, *analysis);
  if (options.timings) vmt::structure::printTimings(std::cout, *analysis);
  return report(sink, sources, 0);
}

int runDump(const Options& options, const std::string& what) {
  vmt::SourceManager sources;
  vmt::DiagnosticSink sink;
  vmt::flat::ModelCounts counts;
  auto model = frontEnd(options, sources, sink, counts);
  if (!model) return report(sink, sources, 1);
  if (what == "flat") {
    vmt::flat::printModel(std::cout, *model);
    return report(sink, sources, 0);
  }
  auto analysis = vmt::structure::analyze(*model, sink, what);
  if (!analysis) return report(sink, sources, 1);
  vmt::structure::dump(std::cout, *analysis, what);
  return report(sink, sources, 0);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vmtc - the VMT Modelica compiler (flatten and check models of virtual machine tools)", "vmtc"};
  app.set_version_flag("--version", std::string("vmtc ") + VMT_VERSION);
  app.require_subcommand(0, 1);
  Options options;
  std::string dump;
  auto addModelOptions = [&](CLI::App* command) {
    command->add_option("files", options.files, "Modelica source files (.mo)");
    command->add_option("-m,--model", options.model, "the model to use, e.g. Pkg.Sub.Model")->required();
    command->add_option("-L,--library-path", options.libraryDirectories, "a directory searched for libraries (repeatable)");
  };
  CLI::App* flatten = app.add_subcommand("flatten", "print the flat model as Modelica text");
  addModelOptions(flatten);
  CLI::App* check = app.add_subcommand("check", "report counts, balance, index, states and system sizes");
  addModelOptions(check);
  check->add_flag("--timings", options.timings, "print the time of each structural analysis pass");
  app.add_option("--dump", dump, "print an intermediate form: flat, dae, alias, match, index, blt")
      ->check(CLI::IsMember({"flat", "dae", "alias", "match", "index", "blt"}));
  app.add_option("files", options.files, "Modelica source files (with --dump)");
  app.add_option("-m,--model", options.model, "the model (with --dump)");
  app.add_option("-L,--library-path", options.libraryDirectories, "library directory (with --dump)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*flatten) return runFlatten(options);
    if (*check) return runCheck(options);
    if (!dump.empty()) {
      if (options.model.empty()) {
        std::cerr << "vmtc: error: --dump needs -m MODEL\n";
        return 2;
      }
      return runDump(options, dump);
    }
    std::cerr << app.help();
    return 2;
  } catch (const vmt::InternalError& e) {
    std::cerr << "vmtc: " << e.what() << "\nplease report this with the model that caused it\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "vmtc: internal error: " << e.what() << '\n';
    return 1;
  }
}
