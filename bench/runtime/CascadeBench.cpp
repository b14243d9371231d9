// Cost per step and per residual evaluation of libvmtrt on a cascade of N first-order systems
//   x_1' = -x_1 + 1,  x_i' = -x_i + x_{i-1}  (i = 2..N),  x(0) = 0,
// the model of the published OpenModelica scaling figures (0.32 ms/step at N = 6400, 1.22 ms/step
// at N = 25600). The Simulator runs as a generated program would (KLU above 50 unknowns, with the
// probed sparsity pattern), writing to a writer that discards the points so that only the solver
// is timed. Medians over repeats, and the fastest repeat of ms/step, since the machine is shared
// (on a loaded machine the minimum is the better estimate of the cost itself).
//
// Usage: runtime_bench [N ...] [--repeats R] [--stop-time T] [--interval DT]
//        (defaults: N = 6400 25600, R = 3, T = 10, DT = 0.01)
#include "solver/Simulator.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using vmt::runtime::Experiment;
using vmt::runtime::OutputInfo;
using vmt::runtime::ParameterInfo;

class Cascade final : public vmt::runtime::Model {
 public:
  explicit Cascade(std::size_t n) : n_(n) {}
  const char* name() const override { return "Cascade"; }
  Experiment experiment() const override { return {0, 10, 0.01, 1e-6}; }
  std::size_t parameterCount() const override { return 0; }
  const ParameterInfo* parameterInfo() const override { return nullptr; }
  void parameters(vmt::runtime::ModelData&, const bool*) const override {}
  std::size_t size() const override { return n_; }
  void differentialIds(double* id) const override { std::fill(id, id + n_, 1.0); }
  void startValues(const vmt::runtime::ModelData&, double* y, double* yp) const override {
    std::fill(y, y + n_, 0.0);
    std::fill(yp, yp + n_, 0.0);
  }
  int residual(vmt::runtime::ModelData&, double, const double* y, const double* yp, double* r) const override {
    r[0] = yp[0] + y[0] - 1;
    for (std::size_t i = 1; i < n_; ++i) r[i] = yp[i] + y[i] - y[i - 1];
    return 0;
  }
  const char* equationSource(std::size_t) const override { return "Cascade.mo:6"; }
  std::size_t outputCount() const override { return 0; }
  const OutputInfo* outputInfo() const override { return nullptr; }
  void outputs(vmt::runtime::ModelData&, double, const double*, const double*, double*) const override {}

 private:
  std::size_t n_;
};

class DiscardingWriter final : public vmt::runtime::ResultWriter {
 public:
  void begin(const vmt::runtime::OutputSelection&, const double*, double, double) override {}
  void write(double, const double*) override {}
  void flush() override {}
};

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// Wall time of one Model::residual call, timed over a batch long enough for the clock.
double residualSeconds(const Cascade& model) {
  const std::size_t n = model.size();
  std::vector<double> y(n, 0.5), yp(n, 0.1), r(n);
  vmt::runtime::ModelData data(model.dataSizes());
  const int calls = static_cast<int>(std::max<std::size_t>(10, 20'000'000 / n));
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < calls; ++k) {
    y[static_cast<std::size_t>(k) % n] += 1e-12;  // keeps the calls from being hoisted
    model.residual(data, 0, y.data(), yp.data(), r.data());
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / calls;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes;
  int repeats = 3;
  double stopTime = 10, interval = 0.01;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--repeats") == 0 && a + 1 < argc) repeats = std::atoi(argv[++a]);
    else if (std::strcmp(argv[a], "--stop-time") == 0 && a + 1 < argc) stopTime = std::atof(argv[++a]);
    else if (std::strcmp(argv[a], "--interval") == 0 && a + 1 < argc) interval = std::atof(argv[++a]);
    else sizes.push_back(static_cast<std::size_t>(std::atol(argv[a])));
  }
  if (sizes.empty()) sizes = {6400, 25600};

  std::printf("cascade x_i' = -x_i + x_{i-1}, t = 0..%g, rtol 1e-6, atol 1e-6, output every %g s, %d repeats\n",
              stopTime, interval, repeats);
  // residuals: those of the integration (the set-up's probing is in init); us/residual: integration
  // wall time per such residual (the whole solver's cost spread over them); us/res (solo): one
  // Model::residual call alone.
  std::printf("%8s %8s %10s %10s %10s %10s %10s %12s %14s %10s  %s\n", "N", "steps", "residuals", "init [s]",
              "output [s]", "ms/step", "(fastest)", "us/residual", "us/res (solo)", "jacobians", "linear solver");
  for (std::size_t n : sizes) {
    const Cascade model(n);
    vmt::runtime::SimulationOptions options;
    options.stopTime = stopTime;
    options.interval = interval;
    std::vector<double> perStep, perResidual, init, output;
    vmt::runtime::SimulationResult result;
    for (int k = 0; k < repeats; ++k) {
      DiscardingWriter writer;
      vmt::runtime::ModelData data(model.dataSizes());
      result = vmt::runtime::Simulator(model, data, options).run(writer);
      if (result.status != vmt::runtime::SimulationStatus::Completed) {
        std::fprintf(stderr, "N = %zu: %s\n", n, result.message.c_str());
        return 1;
      }
      const auto& s = result.statistics;
      perStep.push_back(s.integrationSeconds / static_cast<double>(s.steps));
      perResidual.push_back(s.integrationSeconds /
                            static_cast<double>(s.residualEvaluations - s.initializationResidualEvaluations));
      init.push_back(s.initializationSeconds);
      output.push_back(s.outputSeconds);
    }
    std::vector<double> solo;
    for (int k = 0; k < repeats; ++k) solo.push_back(residualSeconds(model));
    const auto& s = result.statistics;
    std::printf("%8zu %8ld %10ld %10.3f %10.3f %10.4f %10.4f %12.2f %14.2f %10ld  %s\n", n, s.steps,
                s.residualEvaluations - s.initializationResidualEvaluations, median(init), median(output),
                1e3 * median(perStep), 1e3 * *std::min_element(perStep.begin(), perStep.end()),
                1e6 * median(perResidual), 1e6 * median(solo), s.jacobianEvaluations, s.linearSolver.c_str());
  }
  return 0;
}
