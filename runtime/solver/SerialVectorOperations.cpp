// See SerialVectorOperations.h.
#include "solver/SerialVectorOperations.h"

#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>

namespace vmt::runtime {
namespace {

std::size_t lengthOf(N_Vector v) { return static_cast<std::size_t>(NV_LENGTH_S(v)); }
double* dataOf(N_Vector v) { return NV_DATA_S(v); }

// z_j = element(j) for j in [0, n), four entries at a time: the four results are computed before
// any is stored, which lets -O2's straight-line (SLP) vectorizer use packed SSE2 arithmetic
// without knowing whether z overlaps the inputs (IDA updates in place: z = x + y with z == x).
template <typename Element>
void assign(double* z, std::size_t n, Element element) {
  std::size_t j = 0;
  for (; j + 4 <= n; j += 4) {
    const double r0 = element(j), r1 = element(j + 1), r2 = element(j + 2), r3 = element(j + 3);
    z[j] = r0;
    z[j + 1] = r1;
    z[j + 2] = r2;
    z[j + 3] = r3;
  }
  for (; j < n; ++j) z[j] = element(j);
}

// z = a x + b y. N_VLinearSum_Serial computes a (x + y) when a == b and a (x - y) when a == -b
// (apart from the coefficients +-1, where each of its special cases equals a x + b y exactly): the
// same here, so results do not depend on which implementation ran.
void linearSum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const double* xs = dataOf(x);
  const double* ys = dataOf(y);
  const bool unit = a == 1 || a == -1;
  if (a == b && !unit) assign(dataOf(z), lengthOf(z), [=](std::size_t j) { return a * (xs[j] + ys[j]); });
  else if (a == -b && !unit) assign(dataOf(z), lengthOf(z), [=](std::size_t j) { return a * (xs[j] - ys[j]); });
  else assign(dataOf(z), lengthOf(z), [=](std::size_t j) { return a * xs[j] + b * ys[j]; });
}

void scale(double c, N_Vector x, N_Vector z) {
  const double* xs = dataOf(x);
  assign(dataOf(z), lengthOf(z), [=](std::size_t j) { return c * xs[j]; });
}

void constant(double c, N_Vector z) { std::fill_n(dataOf(z), lengthOf(z), c); }

void absolute(N_Vector x, N_Vector z) {
  const double* xs = dataOf(x);
  assign(dataOf(z), lengthOf(z), [=](std::size_t j) { return std::fabs(xs[j]); });
}

void inverse(N_Vector x, N_Vector z) {
  const double* xs = dataOf(x);
  assign(dataOf(z), lengthOf(z), [=](std::size_t j) { return 1.0 / xs[j]; });
}

void addConstant(N_Vector x, double b, N_Vector z) {
  const double* xs = dataOf(x);
  assign(dataOf(z), lengthOf(z), [=](std::size_t j) { return xs[j] + b; });
}

// The smallest entry; like N_VMin_Serial, NaN entries after the first are skipped.
double minimum(N_Vector x) {
  const double* xs = dataOf(x);
  const std::size_t n = lengthOf(x);
  double lanes[4] = {xs[0], xs[0], xs[0], xs[0]};
  std::size_t j = 0;
  for (; j + 4 <= n; j += 4)
    for (std::size_t k = 0; k < 4; ++k) lanes[k] = xs[j + k] < lanes[k] ? xs[j + k] : lanes[k];
  for (; j < n; ++j) lanes[0] = xs[j] < lanes[0] ? xs[j] : lanes[0];
  return std::min(std::min(lanes[0], lanes[1]), std::min(lanes[2], lanes[3]));
}

// Weighted RMS norms, which IDA computes several times per step (error test, Newton convergence):
// N_VWrmsNorm_Serial sums into one accumulator, a chain of dependent additions (87 us for 25600
// entries, measured), a third of a step of the benchmark cascade before this file existed. Four
// partial sums pipeline and vectorize. The masked norm (N_VWrmsNormMask) sums the entries with
// mask > 0, still divided by the full length.
template <typename Term>
double rootMeanSquare(std::size_t n, Term term) {
  double sums[4] = {0, 0, 0, 0};
  std::size_t j = 0;
  for (; j + 4 <= n; j += 4)
    for (std::size_t k = 0; k < 4; ++k) sums[k] += term(j + k);
  for (; j < n; ++j) sums[j % 4] += term(j);
  return std::sqrt(((sums[0] + sums[1]) + (sums[2] + sums[3])) / static_cast<double>(n));
}

double wrmsNorm(N_Vector x, N_Vector w) {
  const double* xs = dataOf(x);
  const double* ws = dataOf(w);
  return rootMeanSquare(lengthOf(x), [=](std::size_t j) {
    const double p = xs[j] * ws[j];
    return p * p;
  });
}

double wrmsNormMask(N_Vector x, N_Vector w, N_Vector mask) {
  const double* xs = dataOf(x);
  const double* ws = dataOf(w);
  const double* ms = dataOf(mask);
  return rootMeanSquare(lengthOf(x), [=](std::size_t j) {
    const double p = ms[j] > 0 ? xs[j] * ws[j] : 0.0;
    return p * p;
  });
}

// z = sum c_i X_i in one pass over memory: the predictor (IDAPredict) and the interpolation of
// output points (IDAGetDky) combine up to maxord + 1 history vectors, which SUNDIALS' fallback
// does in one pass per vector. Here a block of 256 results stays in L1 (a local buffer, so z may
// be one of the X_i) while each X_i is read once; the sum runs in the fallback's order
// (z = c_0 X_0, then z += c_i X_i), so results are the same.
int linearCombination(int count, double* c, N_Vector* X, N_Vector z) {
  if (count < 1) return -1;
  constexpr std::size_t kBlock = 256;
  const std::size_t n = lengthOf(z);
  double* zs = dataOf(z);
  double block[kBlock];
  // A full block has a compile-time length, which -O2 vectorizes; the last one may be shorter.
  auto combine = [&](std::size_t start, auto length) {
    const double* x0 = dataOf(X[0]) + start;
    for (std::size_t j = 0; j < length; ++j) block[j] = c[0] * x0[j];
    for (int i = 1; i < count; ++i) {
      const double* xi = dataOf(X[i]) + start;
      const double ci = c[i];
      for (std::size_t j = 0; j < length; ++j) block[j] += ci * xi[j];
    }
    std::copy_n(block, static_cast<std::size_t>(length), zs + start);
  };
  std::size_t start = 0;
  for (; start + kBlock <= n; start += kBlock) combine(start, std::integral_constant<std::size_t, kBlock>{});
  if (start < n) combine(start, n - start);
  return 0;
}

// What SUNDIALS' fallbacks do (one operation per vector), without a call through the operation
// table each.
int linearSumVectorArray(int count, double a, N_Vector* X, double b, N_Vector* Y, N_Vector* Z) {
  if (count < 1) return -1;
  for (int i = 0; i < count; ++i) linearSum(a, X[i], b, Y[i], Z[i]);
  return 0;
}

int scaleVectorArray(int count, double* c, N_Vector* X, N_Vector* Z) {
  if (count < 1) return -1;
  for (int i = 0; i < count; ++i) scale(c[i], X[i], Z[i]);
  return 0;
}

}  // namespace

void installSerialVectorOperations(N_Vector vector) {
  N_Vector_Ops ops = vector->ops;
  ops->nvlinearsum = linearSum;
  ops->nvscale = scale;
  ops->nvconst = constant;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = addConstant;
  ops->nvmin = minimum;
  ops->nvwrmsnorm = wrmsNorm;
  ops->nvwrmsnormmask = wrmsNormMask;
  ops->nvlinearcombination = linearCombination;
  ops->nvlinearsumvectorarray = linearSumVectorArray;
  ops->nvscalevectorarray = scaleVectorArray;
}

}  // namespace vmt::runtime
