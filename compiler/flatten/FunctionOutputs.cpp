// See FunctionOutputs.h.
#include "flatten/FunctionOutputs.h"

namespace vmt::flatten {

void splitFunctionOutputs(flat::FlatModel& model) {
  const std::size_t count = model.functions.size();
  for (std::size_t i = 0; i < count; ++i) {
    if (model.functions[i].outputs.size() < 2 || model.functions[i].external) continue;
    const flat::Function original = model.functions[i];
    for (std::size_t k = 0; k < original.outputs.size(); ++k) {
      flat::Function single = original;
      single.name = flat::outputFunctionName(original.name, k + 1);
      single.outputs = {original.outputs[k]};
      for (std::size_t j = 0; j < original.outputs.size(); ++j) {
        if (j == k) continue;
        flat::Variable other = original.outputs[j];
        other.isProtected = true;
        other.causality = ast::Causality::None;
        single.locals.push_back(std::move(other));
      }
      // A derivative annotation is for the function with all its outputs: it does not carry over.
      if (k > 0) single.derivative.clear();
      if (k == 0) model.functions[i] = std::move(single);
      else model.functions.push_back(std::move(single));
    }
  }
}

}  // namespace vmt::flatten
