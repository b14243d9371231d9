// See StateSelection.h.
#include "solver/StateSelection.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace vmt::runtime {

namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// |det| of the columns of J that are not selected: the dummy derivatives' block.
double dummyDeterminant(const Matrix& jacobian, const std::vector<std::size_t>& selected) {
  Matrix block(jacobian.rows(), jacobian.rows());
  Eigen::Index column = 0;
  for (Eigen::Index j = 0; j < jacobian.cols(); ++j) {
    if (std::binary_search(selected.begin(), selected.end(), static_cast<std::size_t>(j))) continue;
    block.col(column++) = jacobian.col(j);
  }
  return std::fabs(block.fullPivLu().determinant());
}

}  // namespace

std::vector<std::size_t> chooseStates(const double* values, const int* orders, std::size_t constraints, std::size_t candidates,
                                      const std::vector<std::size_t>& current) {
  Matrix jacobian = Eigen::Map<const Matrix>(values, static_cast<Eigen::Index>(constraints), static_cast<Eigen::Index>(candidates));
  if (!jacobian.allFinite()) return current;
  for (std::size_t j = 0; j < candidates; ++j) {
    if (orders[j] > 0) jacobian.col(static_cast<Eigen::Index>(j)) *= StateSelection::kDerivativeWeight;
  }
  const Eigen::FullPivLU<Matrix> lu(jacobian);
  if (lu.rank() < static_cast<Eigen::Index>(constraints)) return current;  // singular: no better choice to make
  std::vector<char> dummy(candidates, 0);
  for (std::size_t k = 0; k < constraints; ++k) dummy[static_cast<std::size_t>(lu.permutationQ().indices()[static_cast<Eigen::Index>(k)])] = 1;
  std::vector<std::size_t> best;
  for (std::size_t j = 0; j < candidates; ++j) {
    if (!dummy[j]) best.push_back(j);
  }
  if (best == current || current.size() != best.size()) return best;
  const double now = dummyDeterminant(jacobian, current);
  return std::isfinite(now) && now >= StateSelection::kSwitchRatio * dummyDeterminant(jacobian, best) ? current : best;
}

StateSelection::StateSelection(const Model& model) : model_(model) {
  const StateSetInfo* sets = model.stateSets();
  std::size_t largest = 0;
  for (std::size_t k = 0; k < model.stateSetCount(); ++k) {
    const StateSetInfo& set = sets[k];
    largest = std::max(largest, set.candidates * set.constraints);
    values_.resize(std::max(values_.size(), set.candidates));
    selected_.emplace_back();
  }
  jacobian_.resize(largest);
  derivatives_.resize(values_.size());
}

bool StateSelection::update(double t, double* y, double* yp, double* p) {
  const StateSetInfo* sets = model_.stateSets();
  bool switched = false;
  for (std::size_t k = 0; k < selected_.size(); ++k) {
    const StateSetInfo& set = sets[k];
    const std::size_t states = set.candidates - set.constraints;
    std::vector<std::size_t>& selected = selected_[k];
    // The selection in force: from A (the compiler's static choice before the first update).
    selected.clear();
    for (std::size_t i = 0; i < states; ++i) {
      for (std::size_t j = 0; j < set.candidates; ++j) {
        if (p[set.firstSelection + i * set.candidates + j] != 0) selected.push_back(j);
      }
    }
    std::sort(selected.begin(), selected.end());
    model_.stateSetJacobian(k, t, y, yp, p, jacobian_.data());
    std::vector<std::size_t> chosen = chooseStates(jacobian_.data(), set.candidateOrders, set.constraints, set.candidates, selected);
    if (chosen == selected && selected.size() == states) continue;
    model_.stateSetCandidates(k, t, y, yp, p, values_.data(), derivatives_.data());
    for (std::size_t i = 0; i < states; ++i) {
      for (std::size_t j = 0; j < set.candidates; ++j) p[set.firstSelection + i * set.candidates + j] = j == chosen[i] ? 1.0 : 0.0;
      y[set.stateSlots[i]] = values_[chosen[i]];
      yp[set.stateSlots[i]] = derivatives_[chosen[i]];
    }
    selected = std::move(chosen);
    switched = true;
    ++switches_;
  }
  return switched;
}

}  // namespace vmt::runtime
