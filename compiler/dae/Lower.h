// Lowering: flat model -> scalar DAE (see Dae.h for the form and why it is scalar).
#pragma once

#include <optional>

#include "dae/Dae.h"
#include "flat/FlatModel.h"

namespace vmt::dae {

// Lowers `model`; reports what structural analysis cannot handle yet (U001) into `sink`.
std::optional<Dae> lower(const flat::FlatModel& model, DiagnosticSink& sink);

}  // namespace vmt::dae
