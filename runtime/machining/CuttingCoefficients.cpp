// CuttingCoefficients: the shipped records (see the header for the model and the source).
#include "machining/CuttingCoefficients.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <stdexcept>

namespace vmt::machining {

namespace {
const std::string kReview =
    "Chinese J. Mech. Eng. 34 (2021), doi 10.1186/s10033-021-00536-9, Table 5 (carbide, dry)";

const std::array<CuttingCoefficients, 2> kBuiltin{{
    {"Al7075-T6", 767.01, 168.8, 222.0, 27.7, 26.6, 0.7, kReview},
    {"Al6082-T6", 631.0, 99.0, 273.0, 13.0, 10.0, 2.8, kReview},
}};

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text;
}
}  // namespace

std::span<const CuttingCoefficients> builtinCuttingCoefficients() { return kBuiltin; }

const CuttingCoefficients& findCuttingCoefficients(const std::string& name) {
  std::string known;
  for (const CuttingCoefficients& record : kBuiltin) {
    if (lowercase(record.name) == lowercase(name)) return record;
    known += (known.empty() ? "" : ", ") + record.name;
  }
  throw std::invalid_argument("unknown material '" + name + "' (known: " + known + ")");
}

}  // namespace vmt::machining
