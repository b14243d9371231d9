// A ResultWriter in front of another that keeps, for the variables a second selection chooses,
// the final value and the smallest and largest over the output points: the figures a sweep's
// summary reports per run (the peak following error of each feed, say) without reading the files.
#pragma once

#include "solver/ResultWriter.h"

#include <vector>

namespace vmt::runtime {

class SummaryWriter final : public ResultWriter {
 public:
  struct Statistic {
    double final = 0, min = 0, max = 0;
  };

  // `chosen` null: no variables.
  SummaryWriter(ResultWriter& results, const OutputSelection* chosen);

  void begin(const OutputSelection& selection, const double* parameters, double startTime, double stopTime) override;
  void write(double time, const double* outputs) override;
  void flush() override;

  // One per chosen variable, in the order of chosen->variables(); zeros before the first point.
  const std::vector<Statistic>& statistics() const { return statistics_; }

 private:
  ResultWriter& results_;
  const OutputSelection* chosen_;
  std::vector<Statistic> statistics_;
  bool first_ = true;
};

}  // namespace vmt::runtime
