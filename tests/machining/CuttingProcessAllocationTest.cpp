// The coupling contract promises no allocation in steady state: counts every operator new of this
// test program while the contract's calls run.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "machining/CuttingProcess.h"

namespace {
std::atomic<long> allocationCount{0};
}  // namespace

void* operator new(std::size_t size) {
  ++allocationCount;
  if (void* memory = std::malloc(size == 0 ? 1 : size)) return memory;
  throw std::bad_alloc();
}
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }

namespace vmt::machining {
namespace {

TEST(CuttingProcessAllocation, SteadyStateCallsDoNotAllocate) {
  const CuttingTool tool(ToolShape::BullNose, 8.0, 3, 30.0, 20.0, 1.0);
  DexelWorkpiece stock = DexelWorkpiece::box({0, 0, 0}, {40, 30, 10}, 0.2);
  stock.reserveIntervalsPerRay(3);
  CuttingProcess process(std::move(stock), tool, findCuttingCoefficients("Al6082-T6"), EngagementSettings{},
                         ToolPose{{-6, 15, 7}, Vector3::UnitZ()});
  const ToolVelocity velocity{{15.0, 0, 0}, 900.0};
  const long before = allocationCount.load();
  for (double x = -5.5; x <= 30.0; x += 0.5) {
    process.updateEngagement({{x, 15, 7}, Vector3::UnitZ()});
    for (int k = 0; k < 50; ++k) process.forces(0.1 * k, process.pose(), velocity);
  }
  ArcMove arc;
  arc.startTip_W = process.pose().p_WTip;
  arc.centre_W = {30, 10, 7};
  arc.sweep_rad = -1.0;
  process.updateEngagementAlongArc(arc);
  EXPECT_EQ(allocationCount.load() - before, 0);
  EXPECT_GT(process.removalStatistics().rayUpdates, 0u);
}

}  // namespace
}  // namespace vmt::machining
