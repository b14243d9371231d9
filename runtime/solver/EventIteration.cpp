#include "solver/EventIteration.h"

#include <algorithm>

namespace vmt::runtime {

EventIteration::EventIteration(const Model& model)
    : model_(model), relations_(model.relations()), conditionInfo_(model.whenConditions()) {
  const ModelDataSizes sizes = model.dataSizes();
  crossings_.resize(sizes.relations);
  conditions_.resize(sizes.conditions);
  fired_.resize(model.whenClauseCount());
  next_.resize(sizes.discretes);
}

void EventIteration::start(ModelData& data) const {
  std::fill(data.relations, data.relations + crossings_.size(), 0.0);
  std::fill(data.conditions, data.conditions + conditions_.size(), 0.0);
  model_.initializeDiscrete(data);
}

bool EventIteration::updateRelations(ModelData& data, double t, const double* y, const double* yp, const int* crossed) {
  if (crossings_.empty()) return false;
  model_.zeroCrossings(data, t, y, yp, crossings_.data());
  bool changed = false;
  for (std::size_t k = 0; k < crossings_.size(); ++k) {
    const double value = relationValue(relations_[k], crossings_[k], crossed ? crossed[k] : 0);
    changed = changed || value != data.relations[k];
    data.relations[k] = value;
  }
  return changed;
}

EventOutcome EventIteration::iterate(ModelData& data, double t, double* y, const double* yp, const int* crossed,
                                     EventKind kind) {
  EventOutcome outcome;
  // The terminal event is no sample instant: the one at the stop time has been handled.
  const ConditionContext context{kind != EventKind::Terminal, kind == EventKind::Initial, kind == EventKind::Terminal};
  for (int iteration = 0; iteration < kMaxEventIterations; ++iteration) {
    bool changed = updateRelations(data, t, y, yp, crossed);
    model_.conditions(data, t, y, yp, context, conditions_.data());
    const bool atStart = kind == EventKind::Initial && iteration == 0;
    std::fill(fired_.begin(), fired_.end(), -1);
    for (std::size_t j = 0; j < conditions_.size(); ++j) {
      const WhenConditionInfo& info = conditionInfo_[j];
      const bool wasFalse = data.conditions[j] == 0.0;
      const bool rises = conditions_[j] != 0.0 && (info.activeAtStart ? atStart || wasFalse : !atStart && wasFalse);
      int& fired = fired_[info.clause];
      if (rises && fired < 0) fired = static_cast<int>(info.branch);
    }
    std::copy(conditions_.begin(), conditions_.end(), data.conditions);
    std::copy(data.discretes, data.discretes + next_.size(), next_.begin());
    const BranchActions actions = model_.fireWhenBranches(data, t, y, yp, fired_.data(), next_.data());
    changed = changed || actions.reinitialized;
    if (actions.terminate) {
      outcome.terminate = true;
      outcome.message = actions.message;
    }
    for (std::size_t k = 0; k < next_.size(); ++k) {
      changed = changed || next_[k] != data.discretes[k];
      data.discretes[k] = next_[k];
    }
    outcome.changed = outcome.changed || changed;
    if (!changed) return outcome;
  }
  outcome.converged = false;
  return outcome;
}

void EventIteration::finish(ModelData& data, double t, const double* y, const double* yp) {
  model_.conditions(data, t, y, yp, {false, false, false}, conditions_.data());
  std::copy(conditions_.begin(), conditions_.end(), data.conditions);
}

}  // namespace vmt::runtime
