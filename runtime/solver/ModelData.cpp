#include "solver/ModelData.h"

namespace vmt::runtime {

ModelData::ModelData(const ModelDataSizes& sizes)
    : sizes_(sizes),
      values_(sizes.parameters + sizes.work + sizes.discretes + sizes.relations + sizes.conditions, 0.0),
      objectStorage_(sizes.externalObjects, nullptr),
      parameters(values_.data()),
      work(parameters + sizes.parameters),
      discretes(work + sizes.work),
      relations(discretes + sizes.discretes),
      conditions(relations + sizes.relations),
      objects(objectStorage_.data()) {}

}  // namespace vmt::runtime
