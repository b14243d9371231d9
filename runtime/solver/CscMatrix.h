// Copies a Jacobian given in compressed sparse columns (the layout of Model::jacobianRows and
// Model::initialJacobianRows) into a SUNDIALS matrix, dense or CSC, for IDA and KINSOL alike.
#pragma once

#include <sundials/sundials_matrix.h>

#include <cstddef>

namespace vmt::runtime {

// The rows of column j are rows[starts[j] .. starts[j + 1]), with values in the same order.
void copyCompressedColumns(std::size_t columns, const int* starts, const int* rows, const double* values, SUNMatrix matrix);

}  // namespace vmt::runtime
