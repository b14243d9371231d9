// machining_bench: throughput of the cutting model, against the goals of issue 5.
//
// 1. Material removal on a 100 x 100 x 50 mm stock at 0.1 and 0.05 mm: a zig-zag of 2 mm deep
//    slots with a 10 mm flat end mill, cut into 0.5 mm steps as a machine model would
//    (moves/s and dexel ray updates/s).
// 2. One engagement (TWE) update in a slot at 0.05 mm, alone and with its 0.5 mm removal step.
// 3. One force evaluation (ns), for the engagement of that slot and for a cutter engaged along
//    its whole flute length.
// Goals: a force evaluation under 2 us and a TWE update under 1 ms at 0.05 mm, so that a 1-minute
// industrial part (about 142 000 solver steps) is never limited by the cutting model.
// Every figure is the median of several repetitions.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "machining/CuttingProcess.h"

using namespace vmt::machining;

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

const CuttingTool kTool(ToolShape::Flat, 10.0, 3, 30.0, 30.0);
constexpr double kStep_mm = 0.5;
constexpr double kDepth_mm = 2.0;

/// Zig-zag over the stock top: passes along x at y = 5, 13, 21, ... (8 mm stepover).
std::vector<Vector3> zigZag(int passes) {
  std::vector<Vector3> points;
  for (int pass = 0; pass < passes; ++pass) {
    const double y = 5.0 + 8.0 * pass;
    const double z = 50.0 - kDepth_mm;
    const bool forward = pass % 2 == 0;
    points.push_back({forward ? -6.0 : 106.0, y, z});
    points.push_back({forward ? 106.0 : -6.0, y, z});
  }
  return points;
}

void benchmarkRemoval(double resolution) {
  const auto buildStart = Clock::now();
  DexelWorkpiece workpiece = DexelWorkpiece::box({0, 0, 0}, {100, 100, 50}, resolution);
  const double buildTime = seconds(buildStart);
  const std::vector<Vector3> path = zigZag(12);
  RemovalStatistics statistics;
  std::vector<double> stepTimes;
  const auto cutStart = Clock::now();
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Vector3 from = path[k], to = path[k + 1];
    const int steps = std::max(1, static_cast<int>(std::ceil((to - from).norm() / kStep_mm)));
    for (int s = 0; s < steps; ++s) {
      const auto stepStart = Clock::now();
      removeLinearMove(workpiece, kTool, Vector3::UnitZ(), from + (to - from) * (double(s) / steps),
                       from + (to - from) * (double(s + 1) / steps), &statistics);
      stepTimes.push_back(seconds(stepStart));
    }
  }
  const double cutTime = seconds(cutStart);
  std::printf("removal  h=%.2f mm: stock %.2f s, %zu rays; %llu steps of %.1f mm in %.3f s: %.0f moves/s, "
              "%.3g ray updates/s, median step %.1f us; %zu intervals\n",
              resolution, buildTime,
              workpiece.grid(0).rays.size() + workpiece.grid(1).rays.size() + workpiece.grid(2).rays.size(),
              static_cast<unsigned long long>(statistics.moves), kStep_mm, cutTime, statistics.moves / cutTime,
              statistics.rayUpdates / cutTime, 1e6 * median(stepTimes), workpiece.intervalCount());
}

void benchmarkEngagementAndForces(double resolution) {
  const ToolPose start{{-6, 50, 50 - 5.0}, Vector3::UnitZ()};
  CuttingProcess process(DexelWorkpiece::box({0, 0, 0}, {100, 100, 50}, resolution), kTool,
                         findCuttingCoefficients("Al7075-T6"), EngagementSettings{}, start);
  for (double x = -5.5; x <= 40.0; x += kStep_mm) process.updateEngagement({{x, 50, 45}, Vector3::UnitZ()});

  const EngagementCalculator calculator(kTool, EngagementSettings{});
  ToolEngagement engagement = calculator.makeEngagement();
  std::vector<double> twe;
  for (int repeat = 0; repeat < 200; ++repeat) {
    const auto t = Clock::now();
    calculator.compute(process.workpiece(), process.pose(), Vector3::UnitX(), engagement);
    twe.push_back(seconds(t));
  }
  std::vector<double> update;
  double x = 40.0;
  for (int repeat = 0; repeat < 100; ++repeat) {
    x += kStep_mm;
    const auto t = Clock::now();
    process.updateEngagement({{x, 50, 45}, Vector3::UnitZ()});
    update.push_back(seconds(t));
  }
  std::printf("TWE      h=%.2f mm: compute %.1f us (goal 1000 us: %.2fx of budget), removal step + TWE %.1f us\n",
              resolution, 1e6 * median(twe), 1e6 * median(twe) / 1000.0, 1e6 * median(update));

  const ToolVelocity velocity{{1000.0 / 60.0, 0, 0}, 8000.0 * 2 * std::numbers::pi / 60.0};
  const MillingForceModel& model = process.forceModel();
  double forceEvaluation = 0.0;
  ToolEngagement fullLength = process.engagement();
  for (EngagementSlice& slice : fullLength.slices) {
    slice.intervals[0] = {0.0, std::numbers::pi};
    slice.intervalCount = 1;
  }
  for (const auto& [label, sample] : {std::pair{"slot 5 mm deep", &process.engagement()}, std::pair{"all 40 slices", static_cast<const ToolEngagement*>(&fullLength)}}) {
    std::vector<double> perCall;
    volatile double sink = 0.0;
    for (int repeat = 0; repeat < 21; ++repeat) {
      constexpr int kCalls = 20000;
      const auto t = Clock::now();
      for (int call = 0; call < kCalls; ++call)
        sink = sink + model.evaluate(*sample, 0.001 * call, 0.04, velocity.spindleSpeed_radps).force_W.x();
      perCall.push_back(seconds(t) / kCalls);
    }
    std::printf("forces   (%s): %.0f ns per evaluation (goal 2000 ns: %.2fx of budget)\n", label, 1e9 * median(perCall),
                1e9 * median(perCall) / 2000.0);
    forceEvaluation = std::max(forceEvaluation, median(perCall));
  }
  // The paper's 1-minute part: about 142 000 solver steps (one force evaluation each, more with
  // Newton iterations) and, at 2 m/min, 2 m of path, i.e. 4000 updates of 0.5 mm.
  const double budget = 142000 * forceEvaluation + 4000 * median(update);
  std::printf("1-minute part (142000 force evaluations, 4000 updates of 0.5 mm): %.1f s of cutting model\n", budget);
}

}  // namespace

int main() {
  std::printf("machining_bench: 100 x 100 x 50 mm Al7075-T6 stock, %s, %.1f mm steps\n", kTool.describe().c_str(), kStep_mm);
  for (double resolution : {0.1, 0.05}) benchmarkRemoval(resolution);
  benchmarkEngagementAndForces(0.05);
  return 0;
}
