// Which names go into the result file, and where their values come from.
//
// Both result formats need the same decisions: which outputs and parameters the --vars regular
// expression keeps (std::regex_match on the full flat name, like OpenModelica's -variableFilter),
// and which outputs must be stored for them. An alias stores nothing of its own: it resolves,
// through any chain of aliases, to the output it equals and a sign, and that output is stored even
// when its own name is filtered out. The writers then only copy values.
#pragma once

#include "solver/Model.h"

#include <string>
#include <vector>

namespace vmt::runtime {

class OutputSelection {
 public:
  struct Signal {
    std::string name;
    std::string description;  // with " [unit]" appended when the unit is not empty
    std::size_t index;        // variables: position in storedOutputs(); parameters: parameter index
    bool negated;
  };

  // `pattern` empty keeps everything; throws std::regex_error for a malformed pattern and
  // std::invalid_argument for an alias cycle or an alias index out of range.
  OutputSelection(const Model& model, const std::string& pattern);

  const std::vector<Signal>& variables() const { return variables_; }
  const std::vector<Signal>& parameters() const { return parameters_; }
  // Output indices whose values are stored, in storage order.
  const std::vector<std::size_t>& storedOutputs() const { return storedOutputs_; }
  // The value of variable `signal` of this selection in Model::outputs() (`outputs`).
  double value(const Signal& signal, const double* outputs) const {
    const double stored = outputs[storedOutputs_[signal.index]];
    return signal.negated ? -stored : stored;
  }

 private:
  std::vector<Signal> variables_, parameters_;
  std::vector<std::size_t> storedOutputs_;
};

}  // namespace vmt::runtime
