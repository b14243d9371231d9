// runModel end to end, as a generated program's main: CSV results, -p overrides (including a
// dependent parameter following its override), the diagnostics and exit codes of bad command
// lines, a failing model that exits 1 keeping its results up to the failure, and external objects:
// constructed once, destroyed once last first whatever the outcome, and vmt_external_error from
// the residual (called by IDA) ending the run with its message.
#include "TestModels.h"
#include "solver/CommandLine.h"
#include "solver/ExternalError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace vmt::runtime::test {
namespace {

struct Outcome {
  int exitCode;
  std::string out, err;
};

Outcome run(const Model& model, std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), model.name());
  std::vector<char*> argv;
  for (auto& argument : arguments) argv.push_back(argument.data());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int exitCode = runModel(model, static_cast<int>(argv.size()), argv.data());
  std::string out = testing::internal::GetCapturedStdout();
  return {exitCode, out, testing::internal::GetCapturedStderr()};
}

std::string tempPath(const std::string& name) { return testing::TempDir() + "vmtrt_" + name; }

// The CSV file as its header line and rows of numbers.
struct Csv {
  std::string header;
  std::vector<std::vector<double>> rows;
};

Csv readCsv(const std::string& path) {
  std::ifstream file(path);
  Csv csv;
  std::getline(file, csv.header);
  for (std::string line; std::getline(file, line);) {
    std::vector<double> row;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
    csv.rows.push_back(row);
  }
  return csv;
}

TEST(RunModel, WritesCsvWithAliasesAndStatistics) {
  const std::string path = tempPath("linear.csv");
  const Outcome r = run(LinearDecay(), {"-r", path, "--intervals", "10"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("LinearDecay: completed at t = 1\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("output points              11 -> " + path), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("linear solver              dense"), std::string::npos) << r.out;
  const Csv csv = readCsv(path);
  EXPECT_EQ(csv.header, R"csv("time","x","y","der(x)","sub.x","minusY")csv");
  ASSERT_EQ(csv.rows.size(), 11u);
  for (const auto& row : csv.rows) {
    ASSERT_EQ(row.size(), 6u);
    const double x = std::exp(-2 * row[0]);
    EXPECT_NEAR(row[1], x, 1e-6);
    EXPECT_NEAR(row[2], 2 * x, 1e-6);
    EXPECT_EQ(row[4], row[1]);
    EXPECT_EQ(row[5], -row[2]);
  }
  EXPECT_EQ(csv.rows.back()[0], 1.0);
}

TEST(RunModel, VarsSelectsNamesByRegex) {
  const std::string path = tempPath("vars.csv");
  const Outcome r = run(LinearDecay(), {"-r", path, "--vars", "(sub\\.x|minusY)", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(readCsv(path).header, R"csv("time","sub.x","minusY")csv");
}

TEST(RunModel, ParameterOverrideAndDependentParameter) {
  const std::string path = tempPath("override.csv");
  const Outcome r = run(LinearDecay(), {"-r", path, "-p", "a=3", "-p", "x0=0.5", "--quiet"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Csv csv = readCsv(path);
  ASSERT_EQ(csv.rows.size(), 101u);  // the model's experiment: interval 0.01
  EXPECT_NEAR(csv.rows.back()[1], 0.5 * std::exp(-3.0), 1e-7);
}

TEST(RunModel, UnknownParameterListsCloseNames) {
  const Outcome r = run(LinearDecay(), {"-p", "A=3", "-r", tempPath("unused.csv")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "LinearDecay: error: -p: unknown parameter 'A'; did you mean 'a', 'x0'?\n");
  const Outcome far = run(LinearDecay(), {"-p", "dampingCoefficient=3"});
  EXPECT_EQ(far.exitCode, 2);
  EXPECT_EQ(far.err, "LinearDecay: error: -p: unknown parameter 'dampingCoefficient'\n");
}

TEST(RunModel, BadCommandLinesExitWithTwo) {
  EXPECT_EQ(run(LinearDecay(), {"-p", "a=fast"}).err, "LinearDecay: error: -p a: 'fast' is not a number\n");
  EXPECT_EQ(run(LinearDecay(), {"-p", "a"}).exitCode, 2);
  EXPECT_EQ(run(LinearDecay(), {"--interval", "0.1", "--intervals", "5"}).exitCode, 2);
  EXPECT_EQ(run(LinearDecay(), {"--no-such-option"}).exitCode, 2);
  const Outcome times = run(LinearDecay(), {"--stop-time", "-1"});
  EXPECT_EQ(times.exitCode, 2);
  EXPECT_EQ(times.err, "LinearDecay: error: the stop time must be greater than the start time\n");
  const Outcome format = run(LinearDecay(), {"-r", "out.txt"});
  EXPECT_EQ(format.exitCode, 2);
  EXPECT_EQ(format.err, "LinearDecay: error: -r out.txt: the result file must end in .mat or .csv\n");
  const Outcome regex = run(LinearDecay(), {"--vars", "(x"});
  EXPECT_EQ(regex.exitCode, 2);
  EXPECT_NE(regex.err.find("LinearDecay: error: --vars '(x': "), std::string::npos) << regex.err;
  EXPECT_EQ(run(LinearDecay(), {"--help"}).exitCode, 0);
}

TEST(RunModel, FailingModelExitsOneKeepingResults) {
  const std::string path = tempPath("failing.csv");
  const Outcome r = run(FailingModel(), {"-r", path});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("Failing: error: simulation failed at t = 0.4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("x = 0.6"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("equation Failing.mo:7"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("Failing: failed at t = 0.4"), std::string::npos) << r.out;
  const Csv csv = readCsv(path);
  ASSERT_GE(csv.rows.size(), 45u);
  EXPECT_LE(csv.rows.back()[0], 0.5);
  EXPECT_NEAR(csv.rows.back()[1], std::exp(-csv.rows.back()[0]), 1e-5);
}

// x' = -x with two external objects written as generated code would: the constructors and
// destructors append to `events`; the residual fails through vmt_external_error from the time
// p[0] on (0: never), and the destructor of object `failingDestructor` raises an error.
class ObjectsModel final : public Model {
 public:
  explicit ObjectsModel(std::string& events, int failingDestructor = -1) : events_(events), failingDestructor_(failingDestructor) {}
  const char* name() const override { return "Objects"; }
  Experiment experiment() const override { return {0, 1, 0.01, 1e-8}; }
  std::size_t parameterCount() const override { return 1; }
  const ParameterInfo* parameterInfo() const override {
    static const ParameterInfo info[] = {{"failAt", "", "s"}};
    return info;
  }
  void parameters(ModelData& data, const bool* overridden) const override {
    double* p = data.parameters;
    if (!overridden[0]) p[0] = 0;
  }
  std::size_t size() const override { return 1; }
  void differentialIds(double* id) const override { id[0] = 1; }
  void startValues(const ModelData&, double* y, double* yp) const override { y[0] = 1, yp[0] = -1; }
  int residual(ModelData& data, double t, const double* y, const double* yp, double* r) const override {
    const double* p = data.parameters;
    if (data.objects[0] == nullptr || data.objects[1] == nullptr) vmt_external_error("residual before construction");
    if (p[0] > 0 && t >= p[0]) vmt_external_error("the rate table ends here");
    r[0] = yp[0] + y[0];
    return 0;
  }
  const char* equationSource(std::size_t) const override { return "Objects.mo:3"; }
  std::size_t outputCount() const override { return 1; }
  const OutputInfo* outputInfo() const override {
    static const OutputInfo info[] = {{"x", "", "", -1, false}};
    return info;
  }
  void outputs(ModelData&, double, const double* y, const double*, double* out) const override { out[0] = y[0]; }
  ModelDataSizes dataSizes() const override {
    ModelDataSizes sizes;
    sizes.parameters = 1;
    sizes.externalObjects = 2;
    return sizes;
  }
  void constructExternalObjects(ModelData& data) const override {
    for (int k = 0; k < 2; ++k) {
      data.objects[k] = &data.objects[k];
      events_ += "c" + std::to_string(k) + " ";
    }
  }
  void destructExternalObjects(ModelData& data) const override {
    for (int k = 2; k-- > 0;) {
      if (data.objects[k] == nullptr) continue;
      data.objects[k] = nullptr;
      events_ += "d" + std::to_string(k) + " ";
      if (k == failingDestructor_) vmt_external_error("cannot close the table");
    }
  }

 private:
  std::string& events_;
  int failingDestructor_;
};

TEST(RunModel, ExternalObjectsAreConstructedOnceAndDestroyedLastFirst) {
  std::string events;
  const Outcome r = run(ObjectsModel(events), {"-r", tempPath("objects.csv"), "--quiet"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(events, "c0 c1 d1 d0 ");
}

TEST(RunModel, ExternalErrorInTheResidualEndsTheRunKeepingResults) {
  std::string events;
  const std::string path = tempPath("objects_error.csv");
  const Outcome r = run(ObjectsModel(events), {"-r", path, "--quiet", "-p", "failAt=0.5"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("Objects: error: external function error at t = 0."), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(": the rate table ends here"), std::string::npos) << r.err;
  EXPECT_EQ(events, "c0 c1 d1 d0 ");
  const Csv csv = readCsv(path);
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_GE(csv.rows.back()[0], 0.4);
  EXPECT_LE(csv.rows.back()[0], 0.5);
  EXPECT_NEAR(csv.rows.back()[1], std::exp(-csv.rows.back()[0]), 1e-6);
}

TEST(RunModel, DestructorErrorIsReportedAndTheOtherDestructorsRun) {
  std::string events;
  const Outcome r = run(ObjectsModel(events, 1), {"-r", tempPath("objects_destructor.csv"), "--quiet"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("Objects: error: destroying an external object: cannot close the table"), std::string::npos) << r.err;
  EXPECT_EQ(events, "c0 c1 d1 d0 ");
}

}  // namespace
}  // namespace vmt::runtime::test
