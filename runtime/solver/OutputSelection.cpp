// See OutputSelection.h.
#include "solver/OutputSelection.h"

#include <regex>
#include <stdexcept>

namespace vmt::runtime {
namespace {

std::string describe(const char* description, const char* unit) {
  std::string text = description;
  if (unit[0] != '\0') text += std::string(text.empty() ? "[" : " [") + unit + "]";
  return text;
}

}  // namespace

OutputSelection::OutputSelection(const Model& model, const std::string& pattern) {
  const std::regex filter(pattern.empty() ? ".*" : pattern);
  const std::size_t outputCount = model.outputCount();
  const OutputInfo* outputs = model.outputInfo();

  std::vector<std::size_t> storedRow(outputCount, outputCount);  // outputCount: not stored yet
  for (std::size_t k = 0; k < outputCount; ++k) {
    if (!std::regex_match(outputs[k].name, filter)) continue;
    std::size_t root = k;
    bool negated = false;
    for (std::size_t hops = 0; outputs[root].aliasOf >= 0; ++hops) {
      const auto target = static_cast<std::size_t>(outputs[root].aliasOf);
      if (target >= outputCount || hops == outputCount)
        throw std::invalid_argument(std::string("output '") + outputs[k].name + "': alias out of range or cyclic");
      negated ^= outputs[root].negated;
      root = target;
    }
    if (storedRow[root] == outputCount) {
      storedRow[root] = storedOutputs_.size();
      storedOutputs_.push_back(root);
    }
    variables_.push_back({outputs[k].name, describe(outputs[k].description, outputs[k].unit), storedRow[root], negated});
  }

  const ParameterInfo* parameters = model.parameterInfo();
  for (std::size_t i = 0; i < model.parameterCount(); ++i)
    if (std::regex_match(parameters[i].name, filter))
      parameters_.push_back({parameters[i].name, describe(parameters[i].description, parameters[i].unit), i, false});
}

}  // namespace vmt::runtime
