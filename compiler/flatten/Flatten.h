// Flattening: the instance tree -> the flat model (MLS 5.6, 8, 9).
//
// Walks the instance tree in declaration order and emits one flat variable per leaf component
// (arrays of primitive types stay arrays), with every name in bindings, attributes and equations
// resolved to a flat variable, a folded constant or a function. Structural decisions happen here:
// for-equations are kept as loops over evaluated ranges unless their body holds connect() or
// if-equations or indexes a component array, in which case they are unrolled; if-equations with
// parameter conditions select their branch; connect() equations build connection sets (MLS 9.2)
// that become potential equalities and flow sums, and unconnected flows of inside connectors get
// f = 0. Functions called from the model are flattened beside it.
#pragma once

#include <optional>
#include <string>

#include "flat/FlatModel.h"
#include "instantiate/Instantiate.h"

namespace vmt::flatten {

// Flattens the instantiated model `top` named `modelName`; errors go to the instantiator's sink.
flat::FlatModel flatten(instantiate::Instantiator& instantiator, instantiate::Instance& top, const std::string& modelName);

}  // namespace vmt::flatten
