// Functions with several outputs (MLS 12.4.3) as single-output functions for the passes after the
// flat model: f keeps its first output (the value of f(x) in an expression), and for each further
// output y_k a copy flat::outputFunctionName(f, k) (f$output<k>) returns y_k, the other outputs becoming protected variables. An
// equation (a, b) = f(x) then lowers to a = f(x), b = f$output2(x) (dae/Lower), and everything
// built for one-output functions (code generation, default arguments, derivatives generated from
// the body) applies to each. The cost: the body runs once per output used.
#pragma once

#include <string>

#include "flat/FlatModel.h"

namespace vmt::flatten {

void splitFunctionOutputs(flat::FlatModel& model);

}  // namespace vmt::flatten
