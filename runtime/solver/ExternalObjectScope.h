// The external objects of one model instance (MLS 12.9.7) for the life of a scope: constructed
// once when it begins, after the parameters are known, and destroyed once when it ends, however
// the run ends (normally, failed, interrupted, or by an exception). A destructor's error is
// reported and the others still run.
#pragma once

#include "solver/Model.h"

namespace vmt::runtime {

class ExternalObjectScope {
 public:
  // A constructor that throws leaves the objects made before it to the destructor of this scope's
  // members: the scope counts as begun once the constructors are called.
  ExternalObjectScope(const Model& model, ModelData& data);
  ~ExternalObjectScope();
  ExternalObjectScope(const ExternalObjectScope&) = delete;
  ExternalObjectScope& operator=(const ExternalObjectScope&) = delete;

 private:
  // Destroys on the way out of the constructor too, when a constructor threw.
  struct Destroyer {
    const Model& model;
    ModelData& data;
    ~Destroyer();
  };
  Destroyer destroyer_;
};

}  // namespace vmt::runtime
