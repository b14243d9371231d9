// Faster implementations of the serial N_Vector operations that IDA calls on every step.
//
// A step of IDA is a few dozen passes over vectors of the model's size (predictor, Newton
// update, error test, history update, error weights), and on the benchmark cascade those passes,
// not the residual, are most of the cost of a step (docs/runtime.md). Debian's SUNDIALS builds the
// serial vector with loops that -O2 does not vectorize, and leaves the linear combination of
// several vectors to SUNDIALS' fallback, which makes one pass per vector. The versions here:
//   - compute four entries before storing any, which -O2's straight-line vectorizer turns into
//     packed SSE2 arithmetic (any x86-64) whether or not the result overlaps an input;
//   - do N_VLinearCombination in one pass: a block of the result stays in L1 while every input
//     vector is read once;
//   - compute the same floating-point operations in the same order as SUNDIALS' serial vector
//     (its special cases a == b, a == -b of N_VLinearSum included), so results are bitwise the
//     same; the weighted RMS norms sum in four partial sums (one accumulator was a third of a step).
// installSerialVectorOperations() sets them in a vector's operation table; clones (IDA's internal
// vectors) inherit it.
#pragma once

#include <sundials/sundials_nvector.h>

namespace vmt::runtime {

void installSerialVectorOperations(N_Vector vector);

}  // namespace vmt::runtime
