// Prints whole flat models as Modelica text (vmtc flatten, --dump=flat), expressions by
// ast/Printer.h: valid Modelica, deterministic byte for byte, in the order of instantiation.
#pragma once

#include <iosfwd>
#include <string>

#include "ast/Printer.h"
#include "flat/FlatModel.h"

namespace vmt::flat {

void printModel(std::ostream& out, const FlatModel& model);

}  // namespace vmt::flat
