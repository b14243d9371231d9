// The step loop allocates nothing (STYLE.md, after MuJoCo): global operator new is replaced to
// count allocations between the first step and the end of the run, with both linear solvers and
// both writers. A program of its own, so that the other tests keep the sanitizers' allocator.
#include "TestModels.h"
#include "solver/CsvWriter.h"
#include "solver/MatWriter.h"
#include "solver/Simulator.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

namespace {

std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

}  // namespace

void* operator new(std::size_t size) {
  if (counting.load()) ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace vmt::runtime::test {
namespace {

long allocationsInStepLoop(ResultWriter& writer, std::size_t denseLimit) {
  const LinearDecay model;
  ModelData data(model.dataSizes());
  const auto overridden = std::make_unique<bool[]>(model.parameterCount());
  model.parameters(data, overridden.get());
  writer.begin(OutputSelection(model, ""), data.parameters, 0, 1);
  SimulationOptions options;
  options.interval = 0.001;
  options.denseLimit = denseLimit;
  Simulator simulator(model, data, options);
  allocations = 0;
  const SimulationResult result = simulator.run(writer, nullptr, [](double, long) { counting = true; });
  counting = false;
  EXPECT_EQ(result.status, SimulationStatus::Completed) << result.message;
  EXPECT_GT(result.statistics.steps, 20);
  return allocations.load();
}

// The replacement is in effect (a global keeps the allocation from being elided).
std::vector<int>* sink = nullptr;
TEST(StepLoop, CounterSeesAllocations) {
  allocations = 0;
  counting = true;
  sink = new std::vector<int>(100);
  counting = false;
  delete sink;
  EXPECT_EQ(allocations.load(), 2);
}

TEST(StepLoop, AllocatesNothingDenseMat) {
  MatWriter writer(testing::TempDir() + "vmtrt_allocation.mat");
  EXPECT_EQ(allocationsInStepLoop(writer, 50), 0);
}

TEST(StepLoop, AllocatesNothingKluCsv) {
  CsvWriter writer(testing::TempDir() + "vmtrt_allocation.csv");
  EXPECT_EQ(allocationsInStepLoop(writer, 0), 0);
}

}  // namespace
}  // namespace vmt::runtime::test
