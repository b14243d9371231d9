// Index tuples of array dimensions: how every phase walks the elements of an array (component
// arrays in instantiation, scalarization in lowering, shape checks of the flat model).
#pragma once

#include <functional>
#include <vector>

namespace vmt::ast {

// Array dimensions, outermost first; {} is a scalar.
using Dimensions = std::vector<long long>;

// The number of elements.
long long product(const Dimensions& dimensions);

// Calls f for every index tuple (1-based) of `dimensions` in row-major order.
void forEachIndex(const Dimensions& dimensions, const std::function<void(const std::vector<long long>&)>& f);

}  // namespace vmt::ast
