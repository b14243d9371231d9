// Pivoting of a dynamic state set's Jacobian (runtime/solver/StateSelection).
#include "solver/StateSelection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace vmt::runtime {
namespace {

std::vector<std::size_t> chooseStates(const double* jacobian, const double* weights, std::size_t constraints, std::size_t candidates,
                                      const std::vector<std::size_t>& current) {
  std::vector<std::size_t> chosen;
  StatePivot(constraints, candidates).choose(jacobian, weights, current, chosen);
  return chosen;
}

// The position-level set of the Cartesian pendulum: the constraint x^2 + y^2 = L^2 differentiated,
// 2x der(x) + 2y der(y) = 0, has the Jacobian (2x, 2y) with respect to (der(x), der(y)). The state
// is the coordinate whose partner the constraint determines well: y where |x| is large.
std::vector<std::size_t> pendulumStates(double angle, const std::vector<std::size_t>& current) {
  const double jacobian[] = {2 * std::sin(angle), -2 * std::cos(angle)};
  const double weights[] = {1, 1};
  return chooseStates(jacobian, weights, 1, 2, current);
}

TEST(StateSelection, PendulumPicksTheWellDeterminedCoordinate) {
  const double pi = std::acos(-1.0);
  EXPECT_EQ(pendulumStates(pi / 2, {0}), std::vector<std::size_t>{1});  // horizontal: x = L, so y is the state
  EXPECT_EQ(pendulumStates(0, {1}), std::vector<std::size_t>{0});       // hanging: y = -L, so x is the state
}

TEST(StateSelection, KeepsTheCurrentChoiceWithinTheHysteresis) {
  // det ratio |2 cos a| / |2 sin a| for state x at angle a: it stays until the ratio falls below
  // kSwitchRatio, i.e. tan a > 1 / kSwitchRatio.
  const double limit = std::atan(1 / StateSelection::kSwitchRatio);
  EXPECT_EQ(pendulumStates(limit - 0.01, {0}), std::vector<std::size_t>{0});
  EXPECT_EQ(pendulumStates(limit + 0.01, {0}), std::vector<std::size_t>{1});
  // 45 degrees: both equally good, nothing to gain by switching either way.
  EXPECT_EQ(pendulumStates(std::atan(1.0), {0}), std::vector<std::size_t>{0});
  EXPECT_EQ(pendulumStates(std::atan(1.0), {1}), std::vector<std::size_t>{1});
}

TEST(StateSelection, PrefersDeclaredVariablesOverDerivatives) {
  // Velocity level of the pendulum at the bottom (x = 0, y = -1): rows d2/dt2 constraint,
  // der(der(x)) = der(vx), der(der(y)) = der(vy) over the candidates' derivatives
  // (der(vx), der(vy), der(der(x)), der(der(y))). States vx or der(x) are equally valid (both
  // leave a block with determinant 2|y|); the declared vx must win (the compiler weights
  // derivatives 10).
  const double jacobian[] = {0, 0, 0, -2,  //
                             -1, 0, 1, 0,  //
                             0, -1, 0, 1};
  const double weights[] = {1, 1, 10, 10};
  EXPECT_EQ(chooseStates(jacobian, weights, 3, 4, {1}), std::vector<std::size_t>{0});
}

TEST(StateSelection, WeightsFavourTheLighterCandidateAsState) {
  // Position level at 20 degrees from the vertical: |2x| = 0.68, |2y| = 1.88 (ratio 0.36, past
  // the hysteresis), so x is the state; x with stateSelect = avoid (weight 10: 6.84 against
  // 1.88) makes y the state instead.
  const double angle = 20 * std::acos(-1.0) / 180;
  const double jacobian[] = {2 * std::sin(angle), -2 * std::cos(angle)};
  const double plain[] = {1, 1}, avoidX[] = {10, 1};
  EXPECT_EQ(chooseStates(jacobian, plain, 1, 2, {1}), std::vector<std::size_t>{0});
  EXPECT_EQ(chooseStates(jacobian, avoidX, 1, 2, {0}), std::vector<std::size_t>{1});
}

TEST(StateSelection, SingularOrNonFiniteJacobianKeepsTheChoice) {
  const double zero[] = {0, 0};
  const double notANumber[] = {std::nan(""), 1};
  const double weights[] = {1, 1};
  EXPECT_EQ(chooseStates(zero, weights, 1, 2, {1}), std::vector<std::size_t>{1});
  EXPECT_EQ(chooseStates(notANumber, weights, 1, 2, {1}), std::vector<std::size_t>{1});
}

TEST(StateSelection, AMalformedSelectionIsReplaced) {
  const double jacobian[] = {1, 0.1};
  const double weights[] = {1, 1};
  EXPECT_EQ(chooseStates(jacobian, weights, 1, 2, {}), std::vector<std::size_t>{1});
}

}  // namespace
}  // namespace vmt::runtime
