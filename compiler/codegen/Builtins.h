// C++ spelling of the Modelica built-in functions that need no context (math, sign, mod, ...),
// shared by the model's generated code and the generated user functions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vmt::codegen {

// The C++ expression of builtin `function` (symbolic::Builtin) applied to `args`, or nullopt when
// it needs the model's context (pre, sample, initial, ...) or is not a builtin.
std::optional<std::string> builtinCall(std::uint32_t function, const std::vector<std::string>& args);

}  // namespace vmt::codegen
