// See StateSelection.h.
#include "solver/StateSelection.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace vmt::runtime {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct StatePivot::Workspace {
  Matrix jacobian, block;
  Eigen::FullPivLU<Matrix> lu, blockLu;
  std::vector<char> dummy;
  std::vector<std::size_t> best;

  // |det| of the columns of the (weighted) J that are not selected: the dummies' block.
  double dummyDeterminant(const std::vector<std::size_t>& selected) {
    Eigen::Index column = 0;
    for (Eigen::Index j = 0; j < jacobian.cols(); ++j) {
      if (std::binary_search(selected.begin(), selected.end(), static_cast<std::size_t>(j))) continue;
      block.col(column++) = jacobian.col(j);
    }
    return std::fabs(blockLu.compute(block).determinant());
  }
};

StatePivot::StatePivot(std::size_t constraints, std::size_t candidates) : workspace_(std::make_unique<Workspace>()) {
  const auto m = static_cast<Eigen::Index>(constraints), n = static_cast<Eigen::Index>(candidates);
  workspace_->jacobian.resize(m, n);
  workspace_->block.resize(m, m);
  workspace_->lu = Eigen::FullPivLU<Matrix>(m, n);
  workspace_->blockLu = Eigen::FullPivLU<Matrix>(m, m);
  workspace_->dummy.resize(candidates);
  workspace_->best.reserve(candidates);
}

StatePivot::~StatePivot() = default;
StatePivot::StatePivot(StatePivot&&) noexcept = default;
StatePivot& StatePivot::operator=(StatePivot&&) noexcept = default;

void StatePivot::choose(const double* values, const double* weights, const std::vector<std::size_t>& current,
                        std::vector<std::size_t>& chosen) {
  Workspace& w = *workspace_;
  const Eigen::Index m = w.jacobian.rows(), n = w.jacobian.cols();
  chosen = current;
  w.jacobian = Eigen::Map<const Matrix>(values, m, n);
  if (!w.jacobian.allFinite()) return;
  for (Eigen::Index j = 0; j < n; ++j) w.jacobian.col(j) *= weights[j];
  w.lu.compute(w.jacobian);
  if (w.lu.rank() < m) return;  // singular: no better choice to make
  std::fill(w.dummy.begin(), w.dummy.end(), 0);
  for (Eigen::Index k = 0; k < m; ++k) w.dummy[static_cast<std::size_t>(w.lu.permutationQ().indices()[k])] = 1;
  w.best.clear();
  for (std::size_t j = 0; j < w.dummy.size(); ++j) {
    if (!w.dummy[j]) w.best.push_back(j);
  }
  if (w.best == current) return;
  if (current.size() != w.best.size()) {
    chosen = w.best;
    return;
  }
  const double now = w.dummyDeterminant(current);
  if (!std::isfinite(now) || now < StateSelection::kSwitchRatio * w.dummyDeterminant(w.best)) chosen = w.best;
}

StateSelection::StateSelection(const Model& model) : model_(model) {
  const StateSetInfo* sets = model.stateSets();
  std::size_t largest = 0, widest = 0;
  for (std::size_t k = 0; k < model.stateSetCount(); ++k) {
    const StateSetInfo& set = sets[k];
    largest = std::max(largest, set.candidates * set.constraints);
    widest = std::max(widest, set.candidates);
    sets_.push_back({StatePivot(set.constraints, set.candidates), {}, {}});
    sets_.back().selected.reserve(set.candidates);
    sets_.back().chosen.reserve(set.candidates);
  }
  jacobian_.resize(largest);
  values_.resize(widest);
  derivatives_.resize(widest);
}

bool StateSelection::update(ModelData& data, double t, double* y, double* yp) {
  double* p = data.parameters;
  const StateSetInfo* info = model_.stateSets();
  bool switched = false;
  for (std::size_t k = 0; k < sets_.size(); ++k) {
    const StateSetInfo& set = info[k];
    Set& state = sets_[k];
    const std::size_t states = set.candidates - set.constraints;
    // The selection in force: from A (the compiler's static choice before the first update).
    state.selected.clear();
    for (std::size_t i = 0; i < states; ++i) {
      for (std::size_t j = 0; j < set.candidates; ++j) {
        if (p[set.firstSelection + i * set.candidates + j] != 0) state.selected.push_back(j);
      }
    }
    std::sort(state.selected.begin(), state.selected.end());
    model_.stateSetJacobian(data, k, t, y, yp, jacobian_.data());
    state.pivot.choose(jacobian_.data(), set.candidateWeights, state.selected, state.chosen);
    if (state.chosen == state.selected && state.selected.size() == states) continue;
    model_.stateSetCandidates(data, k, t, y, yp, values_.data(), derivatives_.data());
    for (std::size_t i = 0; i < states; ++i) {
      for (std::size_t j = 0; j < set.candidates; ++j) p[set.firstSelection + i * set.candidates + j] = j == state.chosen[i] ? 1.0 : 0.0;
      y[set.stateSlots[i]] = values_[state.chosen[i]];
      yp[set.stateSlots[i]] = derivatives_[state.chosen[i]];
    }
    switched = true;
    ++switches_;
  }
  return switched;
}

}  // namespace vmt::runtime
