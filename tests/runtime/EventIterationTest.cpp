// The runtime's event iteration (EventIteration.h) on hand-written models, each written the way
// vmtc generates its pieces: expected values follow from the rules of MLS 8.6 worked by hand.
#include "solver/EventIteration.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vmt::runtime::test {
namespace {

// What a model with events only needs besides its events: no parameters, no outputs, a residual
// the tests never call.
class EventsOnly : public Model {
 public:
  Experiment experiment() const override { return {}; }
  std::size_t parameterCount() const override { return 0; }
  const ParameterInfo* parameterInfo() const override { return nullptr; }
  void parameters(ModelData&, const bool*) const override {}
  int residual(ModelData&, double, const double*, const double*, double*) const override { return 0; }
  const char* equationSource(std::size_t) const override { return name(); }
  std::size_t outputCount() const override { return 0; }
  const OutputInfo* outputInfo() const override { return nullptr; }
  void outputs(ModelData&, double, const double*, const double*, double*) const override {}
};

// No unknowns of its own beyond a ball height y[0] and velocity y[1] given by the test:
//   when h < 0 then n = pre(n) + 1; reinit(v, -0.5 * pre(v)); end when;     (clause 0)
//   when initial() then started = 1; end when;                              (clause 1)
//   when n >= 2 then stopped = 1; elsewhen n >= 1 then warned = 1; end when; (clause 2; the
//   relations n >= 2, n >= 1 are of discrete values, so not held)
// discretes: n, started, stopped, warned.
class Bounces final : public EventsOnly {
 public:
  const char* name() const override { return "Bounces"; }
  ModelDataSizes dataSizes() const override {
    ModelDataSizes sizes;
    sizes.discretes = 4;
    sizes.relations = 1;
    sizes.conditions = 4;
    return sizes;
  }
  std::size_t size() const override { return 2; }
  void differentialIds(double* id) const override { id[0] = id[1] = 1; }
  void startValues(const ModelData&, double* y, double* yp) const override { y[0] = y[1] = yp[0] = yp[1] = 0; }

  void zeroCrossings(ModelData&, double, const double* y, const double*, double* g) const override { g[0] = y[0] - 0.0; }
  const Relation* relations() const override {
    static constexpr Relation kRelations[] = {Relation::Less};
    return kRelations;
  }
  std::size_t whenClauseCount() const override { return 3; }
  const WhenConditionInfo* whenConditions() const override {
    static constexpr WhenConditionInfo kConditions[] = {{0, 0, false}, {1, 0, true}, {2, 0, false}, {2, 1, false}};
    return kConditions;
  }
  void conditions(ModelData& data, double, const double*, const double*, const ConditionContext& context,
                  double* c) const override {
    c[0] = data.relations[0];
    c[1] = context.initialActive ? 1.0 : 0.0;
    c[2] = data.discretes[0] >= 2 ? 1.0 : 0.0;
    c[3] = data.discretes[0] >= 1 ? 1.0 : 0.0;
  }
  BranchActions fireWhenBranches(ModelData& data, double, double* y, const double*, const int* fired,
                                 double* next) const override {
    BranchActions actions;
    if (fired[0] == 0) {
      next[0] = data.discretes[0] + 1;
      y[1] = -0.5 * y[1];
      actions.reinitialized = true;
    }
    if (fired[1] == 0) next[1] = 1;
    if (fired[2] == 0) next[2] = 1;
    if (fired[2] == 1) next[3] = 1;
    return actions;
  }
};

// One instance of Bounces, its discrete variables at their start values.
class BouncesEvents : public ::testing::Test {
 protected:
  const Bounces model;
  ModelData data{model.dataSizes()};
  EventIteration events{model};
  void SetUp() override { events.start(data); }
};

TEST_F(BouncesEvents, InitialEventFiresOnlyConditionsWithInitial) {
  double y[2] = {-1, 0}, yp[2] = {0, 0};  // h < 0 already at the start: not a crossing
  const EventOutcome outcome = events.iterate(data, 0, y, yp, nullptr, EventKind::Initial);
  EXPECT_TRUE(outcome.converged);
  EXPECT_TRUE(outcome.changed);
  EXPECT_EQ(data.discretes[0], 0.0);  // when h < 0 took its value (true) without firing
  EXPECT_EQ(data.discretes[1], 1.0);  // when initial() fired
  EXPECT_EQ(data.relations[0], 1.0);
  EXPECT_EQ(data.conditions[0], 1.0);
}

TEST_F(BouncesEvents, CrossingFiresOnceAndReinitializes) {
  double y[2] = {1, -2}, yp[2] = {0, 0};
  events.iterate(data, 0, y, yp, nullptr, EventKind::Initial);
  events.finish(data, 0, y, yp);
  EXPECT_EQ(data.conditions[1], 0.0);  // initial() is false once the initial event is over
  // The ball reaches the floor: IDA reports h falling through zero (direction -1).
  y[0] = 0;
  const int crossed[1] = {-1};
  const EventOutcome outcome = events.iterate(data, 0.5, y, yp, crossed, EventKind::Ordinary);
  EXPECT_TRUE(outcome.changed);
  EXPECT_EQ(data.relations[0], 1.0);  // at zero the direction decides: just after the root h < 0
  EXPECT_EQ(data.discretes[0], 1.0);  // one impact, not one per iteration
  EXPECT_DOUBLE_EQ(y[1], 1.0);       // reinit(v, -0.5 * pre(v)) once
  // n = 1 makes the elsewhen (n >= 1) rise in the next iteration of the same event.
  EXPECT_EQ(data.discretes[3], 1.0);
  EXPECT_EQ(data.discretes[2], 0.0);
}

TEST_F(BouncesEvents, FirstRisingBranchOfAClauseFires) {
  double y[2] = {1, 0}, yp[2] = {0, 0};
  events.iterate(data, 0, y, yp, nullptr, EventKind::Initial);
  // Both n >= 2 and n >= 1 rise at once: only the when branch fires (MLS 8.3.5: the first true).
  data.discretes[0] = 2;
  events.iterate(data, 1, y, yp, nullptr, EventKind::Ordinary);
  EXPECT_EQ(data.discretes[2], 1.0);
  EXPECT_EQ(data.discretes[3], 0.0);
}

// when mod(n, 2) == 0 then n = pre(n) + 1; end when;  when mod(n, 2) == 1 then n = pre(n) + 1;
// end when: every iteration makes the other condition rise, so the iteration never settles.
class Oscillating final : public EventsOnly {
 public:
  const char* name() const override { return "Oscillating"; }
  ModelDataSizes dataSizes() const override {
    ModelDataSizes sizes;
    sizes.discretes = 1;
    sizes.conditions = 2;
    return sizes;
  }
  std::size_t size() const override { return 0; }
  void differentialIds(double*) const override {}
  void startValues(const ModelData&, double*, double*) const override {}
  std::size_t whenClauseCount() const override { return 2; }
  const WhenConditionInfo* whenConditions() const override {
    static constexpr WhenConditionInfo kConditions[] = {{0, 0, false}, {1, 0, false}};
    return kConditions;
  }
  void conditions(ModelData& data, double, const double*, const double*, const ConditionContext&, double* c) const override {
    const bool even = std::fmod(data.discretes[0], 2.0) == 0;
    c[0] = even ? 1.0 : 0.0;
    c[1] = even ? 0.0 : 1.0;
  }
  BranchActions fireWhenBranches(ModelData& data, double, double*, const double*, const int* fired, double* next) const override {
    if (fired[0] == 0 || fired[1] == 0) next[0] = data.discretes[0] + 1;
    return {};
  }
};

TEST(EventIteration, ReportsAnIterationThatDoesNotSettle) {
  const Oscillating model;
  ModelData data(model.dataSizes());
  EventIteration events(model);
  events.start(data);
  const EventOutcome outcome = events.iterate(data, 1, nullptr, nullptr, nullptr, EventKind::Ordinary);
  EXPECT_FALSE(outcome.converged);
  EXPECT_EQ(data.discretes[0], static_cast<double>(kMaxEventIterations));
}

TEST(EventIteration, InstancesOfOneModelAreIndependent) {
  const Bounces model;
  ModelData first(model.dataSizes()), second(model.dataSizes());
  EventIteration events(model);
  events.start(first);
  events.start(second);
  double y[2] = {0, -2}, yp[2] = {0, 0};
  const int crossed[1] = {-1};
  events.iterate(first, 0.5, y, yp, crossed, EventKind::Ordinary);
  EXPECT_EQ(first.discretes[0], 1.0);
  EXPECT_EQ(second.discretes[0], 0.0);
  EXPECT_EQ(second.relations[0], 0.0);
}

}  // namespace
}  // namespace vmt::runtime::test
