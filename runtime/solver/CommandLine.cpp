// See CommandLine.h. runModel reads as the pipeline: parse the options, compute the parameters
// (user values first, then Model::parameters fills the rest in dependency order), choose the
// names and the writer, run the Simulator with SIGINT turned into a stop request, report.
#include "solver/CommandLine.h"

#include "solver/JacobianCheck.h"

#include "solver/CsvWriter.h"
#include "solver/ExternalObjectScope.h"
#include "solver/MatWriter.h"
#include "solver/OutputSelection.h"
#include "solver/ProgressBar.h"
#include "solver/Simulator.h"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <regex>
#include <string>
#include <vector>

namespace vmt::runtime {
namespace {

std::atomic<bool> interruptRequested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the SIGINT handler needs a lock-free flag");

extern "C" void onInterrupt(int) { interruptRequested.store(true); }

// SIGINT (and SIGTERM, what batch systems send) requests a stop while this exists; the previous
// handlers come back however the run ends.
class InterruptHandler {
 public:
  InterruptHandler()
      : previousInterrupt_(std::signal(SIGINT, onInterrupt)), previousTerminate_(std::signal(SIGTERM, onInterrupt)) {
    interruptRequested.store(false);
  }
  ~InterruptHandler() {
    std::signal(SIGINT, previousInterrupt_);
    std::signal(SIGTERM, previousTerminate_);
  }
  InterruptHandler(const InterruptHandler&) = delete;
  InterruptHandler& operator=(const InterruptHandler&) = delete;

 private:
  void (*previousInterrupt_)(int);
  void (*previousTerminate_)(int);
};

// Thrown for a bad command line (exit code 2).
struct UsageError {
  std::string message;
};

// Levenshtein distance. The compiler's diagnostics have their own; generated programs do not link
// the front end.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(previous, current);
  }
  return previous[b.size()];
}

// Parameter names within a third of the name's length in edits (at least 2), closest first.
std::string closeNames(const Model& model, const std::string& name) {
  std::vector<std::pair<std::size_t, std::string>> close;
  const ParameterInfo* info = model.parameterInfo();
  for (std::size_t i = 0; i < model.parameterCount(); ++i) {
    const std::size_t distance = editDistance(name, info[i].name);
    if (distance <= std::max<std::size_t>(2, name.size() / 3)) close.emplace_back(distance, info[i].name);
  }
  std::sort(close.begin(), close.end());
  if (close.empty()) return "";
  std::string list = "; did you mean ";
  for (std::size_t k = 0; k < std::min<std::size_t>(5, close.size()); ++k)
    list += (k == 0 ? "'" : ", '") + close[k].second + "'";
  return list + "?";
}

double parseNumber(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw UsageError{what + ": '" + text + "' is not a number"};
  return value;
}

// Fills data.parameters: the values given on the command line, the model's for the others.
void setParameters(const Model& model, ModelData& data, const std::vector<std::string>& assignments) {
  const std::size_t count = model.parameterCount();
  double* p = data.parameters;
  auto overridden = std::make_unique<bool[]>(count);  // std::vector<bool> has no data()
  const ParameterInfo* info = model.parameterInfo();
  for (const auto& assignment : assignments) {
    const auto equals = assignment.find('=');
    if (equals == std::string::npos) throw UsageError{"-p " + assignment + ": expected name=value"};
    const std::string name = assignment.substr(0, equals);
    std::size_t i = 0;
    while (i < count && name != info[i].name) ++i;
    if (i == count) throw UsageError{"-p: unknown parameter '" + name + "'" + closeNames(model, name)};
    p[i] = parseNumber(assignment.substr(equals + 1), "-p " + name);
    overridden[i] = true;
  }
  model.parameters(data, overridden.get());
}

std::unique_ptr<ResultWriter> makeWriter(const std::string& path) {
  auto endsWith = [&](const char* suffix) {
    const std::string s = suffix;
    return path.size() > s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  if (endsWith(".mat")) return std::make_unique<MatWriter>(path);
  if (endsWith(".csv")) return std::make_unique<CsvWriter>(path);
  throw UsageError{"-r " + path + ": the result file must end in .mat or .csv"};
}

void printStatistics(const Model& model, const SimulationResult& result, const std::string& path) {
  const auto& s = result.statistics;
  const char* status = result.status == SimulationStatus::Completed ? "completed"
                       : result.status == SimulationStatus::Failed  ? "failed"
                                                                     : "interrupted";
  std::printf("%s: %s at t = %.10g\n", model.name(), status, result.time);
  std::printf("  output points              %ld -> %s\n", s.outputPoints, path.c_str());
  std::printf("  steps                      %ld\n", s.steps);
  std::printf("  residual evaluations       %ld (initialization %ld)\n", s.residualEvaluations,
              s.initializationResidualEvaluations);
  std::printf("  Jacobian evaluations       %ld\n", s.jacobianEvaluations);
  std::printf("  error test failures        %ld\n", s.errorTestFailures);
  std::printf("  events                     %ld\n", s.events);
  if (model.stateSetCount() > 0) std::printf("  state set switches         %ld\n", s.stateSetSwitches);
  std::printf("  nonlinear conv. failures   %ld\n", s.nonlinearConvergenceFailures);
  std::printf("  linear solver              %s\n", s.linearSolver.c_str());
  if (!s.initializationSolver.empty())
    std::printf("  initialization system      %s, %.3g s\n", s.initializationSolver.c_str(), s.initializationSystemSeconds);
  std::printf("  wall time                  %.3g s (initialization %.3g, integration %.3g, output %.3g)\n",
              s.initializationSeconds + s.integrationSeconds + s.outputSeconds, s.initializationSeconds,
              s.integrationSeconds, s.outputSeconds);
}

}  // namespace

int runModel(const Model& model, int argc, char** argv) {
  const Experiment experiment = model.experiment();
  SimulationOptions options;
  options.startTime = experiment.startTime;
  options.stopTime = experiment.stopTime;
  options.relativeTolerance = experiment.tolerance;
  double interval = experiment.interval;
  long intervals = 0;
  std::vector<std::string> assignments;
  std::string resultPath = std::string(model.name()) + "_res.mat";
  std::string pattern;
  bool quiet = false;

  CLI::App app{std::string("Simulates ") + model.name() + " with SUNDIALS IDA.", model.name()};
  app.add_option("--start-time", options.startTime, "Start time [s]")->capture_default_str();
  app.add_option("--stop-time", options.stopTime, "Stop time [s]")->capture_default_str();
  auto* intervalOption = app.add_option("--interval", interval, "Output interval [s]");
  app.add_option("--intervals", intervals, "Number of output intervals")->excludes(intervalOption)->check(CLI::PositiveNumber);
  app.add_option("--tolerance", options.relativeTolerance, "Relative tolerance")->capture_default_str();
  app.add_option("--max-step", options.maxStep, "Maximum step [s] (0: none)");
  app.add_option("-p", assignments, "Parameter value name=value (repeatable)");
  app.add_option("-r", resultPath, "Result file, .mat (MAT v4) or .csv")->capture_default_str();
  app.add_option("--vars", pattern, "Regular expression (std::regex, whole name) selecting the names stored");
  app.add_flag("--quiet", quiet, "No progress bar and no statistics");
  app.add_flag("--difference-jacobian", options.differenceJacobian,
               "Difference the residual instead of using the model's analytic Jacobians (also in the initialization system, there dense)");
  bool checkOnly = false;
  app.add_flag("--check-jacobian", checkOnly,
               "Compare the analytic Jacobians (of the DAE and of the initialization system) with central differences at the start values instead of simulating");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  const std::string program = model.name();
  try {
    if (intervals > 0) interval = (options.stopTime - options.startTime) / static_cast<double>(intervals);
    options.interval = interval > 0 ? interval : (options.stopTime - options.startTime) / 500;
    std::string invalid;
    if (!options.IsValid(&invalid)) throw UsageError{invalid};
    ModelData data(model.dataSizes());
    setParameters(model, data, assignments);
    const ExternalObjectScope externalObjects(model, data);
    if (checkOnly) {
      const JacobianCheckResult check = checkJacobian(model, data, options.startTime);
      std::printf("%s: Jacobian check %s: %s\n", program.c_str(), check.passed ? "passed" : "FAILED", check.report.c_str());
      const JacobianCheckResult initial = checkInitialJacobian(model, data, options.startTime);
      std::printf("%s: initialization Jacobian check %s: %s\n", program.c_str(), initial.passed ? "passed" : "FAILED",
                  initial.report.c_str());
      return check.passed && initial.passed ? 0 : 1;
    }
    std::unique_ptr<OutputSelection> selection;
    try {
      selection = std::make_unique<OutputSelection>(model, pattern);
    } catch (const std::regex_error& e) {
      throw UsageError{"--vars '" + pattern + "': " + e.what()};
    }
    auto writer = makeWriter(resultPath);
    writer->begin(*selection, data.parameters, options.startTime, options.stopTime);

    Simulator simulator(model, data, options);
    SimulationResult result;
    {
      const InterruptHandler interrupts;
      ProgressBar progress(options.startTime, options.stopTime, !quiet && isatty(STDERR_FILENO));
      result = simulator.run(*writer, &interruptRequested, [&](double t, long steps) { progress.update(t, steps); });
    }

    for (const std::string& warning : result.warnings) std::fprintf(stderr, "%s: warning: %s\n", program.c_str(), warning.c_str());
    if (result.status != SimulationStatus::Completed) std::fprintf(stderr, "%s: error: %s\n", program.c_str(), result.message.c_str());
    else if (!result.message.empty()) std::fprintf(stderr, "%s: %s\n", program.c_str(), result.message.c_str());
    if (!quiet) printStatistics(model, result, resultPath);
    return result.status == SimulationStatus::Completed ? 0 : 1;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: error: %s\n", program.c_str(), e.message.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program.c_str(), e.what());
    return 1;
  }
}

}  // namespace vmt::runtime
