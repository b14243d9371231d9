// Simulator against reference solutions: Robertson against SUNDIALS' own answer file, a linear
// DAE against its closed form (dense and KLU), initialization and integration failures by their
// reports, and a stop request.
#include "TestModels.h"
#include "solver/Simulator.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <vector>

namespace vmt::runtime::test {
namespace {

// Keeps every point in memory (allocates: tests only).
class RecordingWriter final : public ResultWriter {
 public:
  void begin(const OutputSelection&, const double*, double, double) override {}
  void write(double time, const double* outputs) override {
    times.push_back(time);
    values.emplace_back(outputs, outputs + width);
  }
  void flush() override { ++flushes; }

  std::size_t width = 0;
  std::vector<double> times;
  std::vector<std::vector<double>> values;
  int flushes = 0;
};

// With the model's default parameters.
SimulationResult simulate(const Model& model, const SimulationOptions& options, RecordingWriter& writer,
                          const std::atomic<bool>* stop = nullptr, const Simulator::StepCallback& onStep = {}) {
  ModelData data(model.dataSizes());
  const auto overridden = std::make_unique<bool[]>(model.parameterCount());
  model.parameters(data, overridden.get());
  writer.width = model.outputCount();
  return Simulator(model, data, options).run(writer, stop, onStep);
}

// SUNDIALS examples/ida/serial/idaRoberts_dns.out (LLNL/sundials, rtol 1e-4, atol 1e-8 1e-6 1e-6,
// dense solver with analytic Jacobian): y at t = 0.4, 4, ..., 4e10, printed with 5 digits.
struct RobertsonPoint {
  double t, y1, y2, y3;
};
constexpr RobertsonPoint kRobertsonReference[] = {
    {4.0e-01, 9.8517e-01, 3.3864e-05, 1.4794e-02}, {4.0e+00, 9.0553e-01, 2.2406e-05, 9.4452e-02},
    {4.0e+01, 7.1579e-01, 9.1838e-06, 2.8420e-01}, {4.0e+02, 4.5044e-01, 3.2218e-06, 5.4956e-01},
    {4.0e+03, 1.8320e-01, 8.9444e-07, 8.1680e-01}, {4.0e+04, 3.8992e-02, 1.6221e-07, 9.6101e-01},
    {4.0e+05, 4.9369e-03, 1.9842e-08, 9.9506e-01}, {4.0e+06, 5.1674e-04, 2.0684e-09, 9.9948e-01},
    {4.0e+07, 5.2009e-05, 2.0805e-10, 9.9995e-01}, {4.0e+08, 5.2012e-06, 2.0805e-11, 9.9999e-01},
    {4.0e+09, 5.1850e-07, 2.0740e-12, 1.0000e+00}, {4.0e+10, 4.8641e-08, 1.9456e-13, 1.0000e+00},
};

// Each reference time is a run's stop time, which the simulator reaches exactly. Tolerance per
// component: `relative` of the reference plus the example's absolute tolerance (our Jacobian is a
// difference quotient and our steps end at each stop time, so the runs are not step-identical).
// The example keeps y3 in the error test, so `suppressAlgebraic` false is its configuration.
void expectRobertson(std::size_t denseLimit, bool suppressAlgebraic, double relative) {
  const Robertson model;
  const double atol[] = {1e-8, 1e-6, 1e-6};
  for (const auto& reference : kRobertsonReference) {
    SimulationOptions options;
    options.stopTime = reference.t;
    options.interval = reference.t;
    options.relativeTolerance = 1e-4;
    options.absoluteTolerance = {atol[0], atol[1], atol[2]};
    options.denseLimit = denseLimit;
    options.suppressAlgebraic = suppressAlgebraic;
    RecordingWriter writer;
    const SimulationResult result = simulate(model, options, writer);
    ASSERT_EQ(result.status, SimulationStatus::Completed) << "stop time " << reference.t << ": " << result.message;
    ASSERT_EQ(writer.times.back(), reference.t);
    const double expected[] = {reference.y1, reference.y2, reference.y3};
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(writer.values.back()[i], expected[i], relative * expected[i] + atol[i]) << "y" << i + 1 << " at t = " << reference.t;
  }
}

TEST(Simulator, RobertsonMatchesIdaRobertsDnsDense) { expectRobertson(50, false, 0.01); }

// The KLU path with the probed pattern: y2 y3 vanishes at the start values, so only the displaced
// probing point finds those entries.
TEST(Simulator, RobertsonMatchesIdaRobertsDnsKlu) { expectRobertson(0, false, 0.01); }

// The default, y3 out of the error test, costs accuracy on this index-1 problem (1.2 % on y3).
TEST(Simulator, RobertsonWithSuppressedAlgebraicError) { expectRobertson(50, true, 0.02); }

void expectLinearDecay(std::size_t denseLimit) {
  const LinearDecay model;
  SimulationOptions options;
  options.interval = 0.01;
  options.relativeTolerance = 1e-8;
  options.absoluteTolerance = {1e-10};
  options.denseLimit = denseLimit;
  RecordingWriter writer;
  const SimulationResult result = simulate(model, options, writer);
  ASSERT_EQ(result.status, SimulationStatus::Completed) << result.message;
  ASSERT_EQ(writer.times.size(), 101u);
  EXPECT_EQ(writer.times.front(), 0.0);
  EXPECT_EQ(writer.times.back(), 1.0);
  for (std::size_t k = 0; k < writer.times.size(); ++k) {
    const double t = writer.times[k], x = std::exp(-2 * t);
    EXPECT_NEAR(t, 0.01 * static_cast<double>(k), 1e-12);
    EXPECT_NEAR(writer.values[k][0], x, 1e-6 * x) << "x at t = " << t;
    EXPECT_NEAR(writer.values[k][1], 2 * x, 1e-6 * x) << "y at t = " << t;   // consistent from t = 0 on
    EXPECT_NEAR(writer.values[k][2], -2 * x, 1e-4 * x) << "der(x) at t = " << t;
  }
  EXPECT_GT(result.statistics.steps, 10);
  EXPECT_GT(result.statistics.residualEvaluations, result.statistics.steps);
  EXPECT_GT(result.statistics.jacobianEvaluations, 0);
  EXPECT_EQ(result.statistics.outputPoints, 101);
  EXPECT_GE(writer.flushes, 1);
}

TEST(Simulator, LinearDaeMatchesExponentialDense) { expectLinearDecay(50); }
TEST(Simulator, LinearDaeMatchesExponentialKlu) { expectLinearDecay(0); }

TEST(Simulator, StopTimeIsAnOutputPointOffTheGrid) {
  const LinearDecay model;
  SimulationOptions options;
  options.stopTime = 0.25;
  options.interval = 0.1;
  RecordingWriter writer;
  ASSERT_EQ(simulate(model, options, writer).status, SimulationStatus::Completed);
  ASSERT_EQ(writer.times.size(), 4u);
  EXPECT_NEAR(writer.times[2], 0.2, 1e-15);
  EXPECT_EQ(writer.times[3], 0.25);
}

TEST(Simulator, ModelWithoutUnknownsOnlyTabulatesOutputs) {
  const ExplicitModel model;
  SimulationOptions options;
  options.interval = 0.25;
  RecordingWriter writer;
  const SimulationResult result = simulate(model, options, writer);
  ASSERT_EQ(result.status, SimulationStatus::Completed) << result.message;
  EXPECT_EQ(result.statistics.steps, 0);
  ASSERT_EQ(writer.times.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(writer.values[k][0], std::sin(2 * writer.times[k]));
}

TEST(Simulator, ResidualFailureReportsTimeUnknownAndEquation) {
  const FailingModel model;
  SimulationOptions options;
  options.interval = 0.01;
  RecordingWriter writer;
  const SimulationResult result = simulate(model, options, writer);
  ASSERT_EQ(result.status, SimulationStatus::Failed);
  // The time reported is the last one reached, the end of the last successful step before 0.5.
  EXPECT_GT(result.time, 0.4);
  EXPECT_LE(result.time, 0.5);
  EXPECT_NE(result.message.find("simulation failed at t = 0.4"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("IDA_RES_FAIL"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("x = 0.6"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("equation Failing.mo:7"), std::string::npos) << result.message;
  // Every point up to the failure is kept.
  ASSERT_FALSE(writer.times.empty());
  EXPECT_LE(writer.times.back(), result.time);
  EXPECT_GE(writer.times.back(), result.time - 0.01);
  EXPECT_NEAR(writer.values.back()[0], std::exp(-writer.times.back()), 1e-4);
}

TEST(Simulator, InitializationFailureNamesTheEquation) {
  const InconsistentModel model;
  RecordingWriter writer;
  const SimulationResult result = simulate(model, SimulationOptions{}, writer);
  ASSERT_EQ(result.status, SimulationStatus::Failed);
  EXPECT_NE(result.message.find("initialization failed at t = 0: IDACalcIC failed"), std::string::npos) << result.message;
  // Row 1 (z^2 + 1 = 0) first: its residual 1 against a derivative of 0 at z = 0 (1e-7 by the
  // differences' step) is scaled to 1e7; row 0 (x' + x) to 1.
  const std::size_t impossible = result.message.find("largest scaled residuals at the start values:\n    Inconsistent.mo:5: residual 1 (scaled 1e+07, row 1)");
  EXPECT_NE(impossible, std::string::npos) << result.message;
  EXPECT_NE(result.message.find("Inconsistent.mo:4: residual 1 (scaled 1, row 0)"), std::string::npos) << result.message;
  EXPECT_TRUE(writer.times.empty());
}

TEST(Simulator, StopRequestKeepsThePointsReached) {
  const LinearDecay model;
  SimulationOptions options;
  options.interval = 0.001;
  RecordingWriter writer;
  std::atomic<bool> stop{false};
  const SimulationResult result = simulate(model, options, writer, &stop, [&](double, long steps) {
    if (steps == 5) stop.store(true);
  });
  ASSERT_EQ(result.status, SimulationStatus::Interrupted);
  EXPECT_NE(result.message.find("interrupted at t = "), std::string::npos);
  EXPECT_EQ(result.statistics.steps, 5);
  ASSERT_FALSE(writer.times.empty());
  EXPECT_LE(writer.times.back(), result.time);
  EXPECT_GE(writer.flushes, 1);
}

TEST(SimulationOptions, ValidatesItself) {
  SimulationOptions options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error));
  options.stopTime = options.startTime;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "the stop time must be greater than the start time");
  options = SimulationOptions{};
  options.relativeTolerance = 0;
  EXPECT_FALSE(options.IsValid(&error));
  options = SimulationOptions{};
  options.absoluteTolerance = {1e-6, -1};
  EXPECT_FALSE(options.IsValid(&error));
}

}  // namespace
}  // namespace vmt::runtime::test
