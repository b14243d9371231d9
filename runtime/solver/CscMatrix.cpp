// See CscMatrix.h.
#include "solver/CscMatrix.h"

#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

namespace vmt::runtime {

void copyCompressedColumns(std::size_t columns, const int* starts, const int* rows, const double* values, SUNMatrix matrix) {
  const auto count = static_cast<sunindextype>(columns);
  if (SUNMatGetID(matrix) == SUNMATRIX_DENSE) {
    SUNMatZero(matrix);
    for (sunindextype j = 0; j < count; ++j) {
      double* column = SUNDenseMatrix_Column(matrix, j);
      for (int k = starts[j]; k < starts[j + 1]; ++k) column[rows[k]] = values[k];
    }
    return;
  }
  sunindextype* pointers = SUNSparseMatrix_IndexPointers(matrix);
  sunindextype* indices = SUNSparseMatrix_IndexValues(matrix);
  double* data = SUNSparseMatrix_Data(matrix);
  for (sunindextype j = 0; j <= count; ++j) pointers[j] = starts[j];
  for (int k = 0; k < starts[count]; ++k) {
    indices[k] = rows[k];
    data[k] = values[k];
  }
}

}  // namespace vmt::runtime
