#include "solver/ExternalObjectScope.h"

#include <cstdio>
#include <exception>

namespace vmt::runtime {

ExternalObjectScope::ExternalObjectScope(const Model& model, ModelData& data) : destroyer_{model, data} {
  model.constructExternalObjects(data);
}

ExternalObjectScope::~ExternalObjectScope() = default;

ExternalObjectScope::Destroyer::~Destroyer() {
  // destructExternalObjects forgets each handle before its destructor runs, so after a throw the
  // next call goes on with the objects left.
  for (;;) {
    try {
      model.destructExternalObjects(data);
      return;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: error: destroying an external object: %s\n", model.name(), e.what());
    }
  }
}

}  // namespace vmt::runtime
