#include "ast/ArrayIndices.h"

namespace vmt::ast {

long long product(const Dimensions& dimensions) {
  long long n = 1;
  for (long long d : dimensions) n *= d;
  return n;
}

void forEachIndex(const Dimensions& dimensions, const std::function<void(const std::vector<long long>&)>& f) {
  const long long total = product(dimensions);
  std::vector<long long> index(dimensions.size(), 1);
  for (long long n = 0; n < total; ++n) {
    f(index);
    for (std::size_t k = dimensions.size(); k-- > 0;) {
      if (++index[k] <= dimensions[k]) break;
      index[k] = 1;
    }
  }
}

}  // namespace vmt::ast
