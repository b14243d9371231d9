// Where output points go. Its owner calls begin() once with the selection (the owner chose the
// names); the simulator then calls write() for every output point and flush() at least once a
// second of wall time and before it returns for any reason; the destructor completes the file. A writer allocates only in begin(), so the step loop
// stays allocation-free. Implementations: MatWriter (MAT v4, the Dymola/OpenModelica layout) and
// CsvWriter.
#pragma once

#include "solver/OutputSelection.h"

namespace vmt::runtime {

class ResultWriter {
 public:
  virtual ~ResultWriter() = default;

  // `parameters` holds all the model's parameter values; the run goes from startTime to stopTime.
  virtual void begin(const OutputSelection& selection, const double* parameters, double startTime,
                     double stopTime) = 0;
  // `outputs` holds Model::outputs() for this time (alias entries unset).
  virtual void write(double time, const double* outputs) = 0;
  // After flush() the file is complete and readable up to the last point written.
  virtual void flush() = 0;
};

// Keeps nothing: for runs whose results are not the point (a linearization's operating point).
class DiscardingWriter final : public ResultWriter {
 public:
  void begin(const OutputSelection&, const double*, double, double) override {}
  void write(double, const double*) override {}
  void flush() override {}
};

}  // namespace vmt::runtime
