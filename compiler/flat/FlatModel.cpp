#include "flat/FlatModel.h"

#include "ast/ArrayIndices.h"

namespace vmt::flat {

std::string outputFunctionName(const std::string& function, std::size_t k) {
  return k == 1 ? function : function + "$output" + std::to_string(k);
}

long long Variable::scalarCount() const { return ast::product(dimensions); }

const Attribute* Variable::attribute(std::string_view attributeName) const {
  for (const Attribute& a : attributes) {
    if (a.name == attributeName) return &a;
  }
  return nullptr;
}

}  // namespace vmt::flat
