#include "solver/SummaryWriter.h"

#include <algorithm>

namespace vmt::runtime {

SummaryWriter::SummaryWriter(ResultWriter& results, const OutputSelection* chosen)
    : results_(results), chosen_(chosen), statistics_(chosen ? chosen->variables().size() : 0) {}

void SummaryWriter::begin(const OutputSelection& selection, const double* parameters, double startTime, double stopTime) {
  results_.begin(selection, parameters, startTime, stopTime);
}

void SummaryWriter::write(double time, const double* outputs) {
  results_.write(time, outputs);
  if (chosen_ == nullptr) return;
  const auto& variables = chosen_->variables();
  for (std::size_t k = 0; k < variables.size(); ++k) {
    const double value = chosen_->value(variables[k], outputs);
    Statistic& s = statistics_[k];
    s.final = value;
    s.min = first_ ? value : std::min(s.min, value);
    s.max = first_ ? value : std::max(s.max, value);
  }
  first_ = false;
}

void SummaryWriter::flush() { results_.flush(); }

}  // namespace vmt::runtime
