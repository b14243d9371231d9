// Dynamic state selection at run time (the compiler's side: index_reduce::StateSet).
//
// Each state set integrates s = A x, where A picks n - m of the n candidates x and the other m
// derivatives der(x) are computed from the m constraints. That is well-posed while the
// constraints' Jacobian J (m x n, with respect to der(x)) restricted to the unselected columns
// is well-conditioned. The steps, after every solver step and once before the start:
//   1. evaluate J at the current point;
//   2. pivot it (LU with complete pivoting): its m pivot columns are the best dummy derivatives,
//      the other n - m candidates the best states. Each column counts as much as its candidate's
//      weight (StateSetInfo::candidateWeights), so that, as in the compiler's static choice,
//      declared variables stay states (their start values are the user's) and stateSelect =
//      avoid is honoured unless that is much worse;
//   3. keep the current selection unless |det J[:, current dummies]| has fallen below
//      kSwitchRatio times |det J[:, best dummies]| (the hysteresis that stops chattering);
//   4. on a switch, write the new A into the parameters and set s = A x, der(s) = A der(x) from
//      the current values, which keeps every equation satisfied: the solver restarts from there.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "solver/Model.h"

namespace vmt::runtime {

// Steps 2-3 for one set, with its workspace allocated once (they run after every solver step).
class StatePivot {
 public:
  StatePivot(std::size_t constraints, std::size_t candidates);
  ~StatePivot();
  StatePivot(StatePivot&&) noexcept;
  StatePivot& operator=(StatePivot&&) noexcept;

  // Given J (m x n, row-major), the candidates' weights and the currently selected columns
  // (ascending), writes the columns to select into `chosen`: the current ones when they are good
  // enough or J is singular.
  void choose(const double* jacobian, const double* weights, const std::vector<std::size_t>& current,
              std::vector<std::size_t>& chosen);

 private:
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
};

class StateSelection {
 public:
  explicit StateSelection(const Model& model);

  bool empty() const { return sets_.empty(); }
  // Steps 1-4 at (t, y, yp); true when a set switched (y, yp and p then hold the new states and
  // selection).
  bool update(ModelData& data, double t, double* y, double* yp);
  long switches() const { return switches_; }

  // The error test controls the states only; a dummy computed through a block whose determinant
  // is a fraction r of the best one carries up to about 1/r times their error (x from
  // x^2 + y^2 = 1 given y: dx/dy = -y/x). Measured on tests/e2e/PendulumSwing.mo at rtol 1e-8
  // over 10 s (32 switches either way): r = 0.1 gives a largest error in x of 1.5e-4, 0.3 3.0e-5,
  // 0.5 1.5e-5, 0.9 3.9e-5 (more restarts).
  static constexpr double kSwitchRatio = 0.5;

 private:
  struct Set {
    StatePivot pivot;
    std::vector<std::size_t> selected, chosen;  // candidate columns, ascending
  };
  const Model& model_;
  std::vector<Set> sets_;
  std::vector<double> jacobian_, values_, derivatives_;
  long switches_ = 0;
};

}  // namespace vmt::runtime
