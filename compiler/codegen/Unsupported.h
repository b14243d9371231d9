// A construct that code generation does not handle yet: reported as U002 at `where` (or at what
// the generator was working on when `where` is not set). Broken invariants are InternalErrors.
#pragma once

#include <string>

#include "diagnostics/Diagnostics.h"

namespace vmt::codegen {

struct Unsupported {
  std::string message;
  Span where = {};
};

inline constexpr const char* kStringsOnlyInConstructors = " (Strings are supported as arguments of external object constructors only)";

}  // namespace vmt::codegen
