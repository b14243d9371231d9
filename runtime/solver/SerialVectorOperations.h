// Faster implementations of the serial N_Vector operations that IDA calls on every step.
//
// A step of IDA is a few dozen passes over vectors of the model's size (predictor, Newton
// update, error test, history update, error weights), and on the benchmark cascade those passes,
// not the residual, are most of the cost of a step. Debian's SUNDIALS builds the serial vector
// with loops over a run-time length, which -O2 does not vectorize, and leaves the fused
// operations (a linear combination of several vectors, a linear sum of vector arrays) to
// SUNDIALS' fallback, which makes one pass per vector. The versions here:
//   - work in blocks of a fixed length, which -O2 vectorizes (SSE2 on any x86-64), with a scalar
//     tail;
//   - do the fused operations in one pass: a block of the result stays in L1 while every input
//     vector is read once (N_VLinearCombination, the phi updates of N_VLinearSumVectorArray);
//   - compute the same floating-point operations in the same order as SUNDIALS' serial vector
//     (its special cases a == b, a == -b included), so results are bitwise the same.
// installSerialVectorOperations() sets them in a vector's operation table; clones (IDA's internal
// vectors) inherit it.
#pragma once

#include <sundials/sundials_nvector.h>

namespace vmt::runtime {

void installSerialVectorOperations(N_Vector vector);

}  // namespace vmt::runtime
