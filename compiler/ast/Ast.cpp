#include "ast/Ast.h"

namespace vmt::ast {

std::string Name::str() const {
  std::string out = global ? "." : "";
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i) out += '.';
    out += parts[i];
  }
  return out;
}

const char* restrictionName(Restriction restriction) {
  switch (restriction) {
    case Restriction::Class: return "class";
    case Restriction::Model: return "model";
    case Restriction::Record: return "record";
    case Restriction::Block: return "block";
    case Restriction::Connector: return "connector";
    case Restriction::Type: return "type";
    case Restriction::Package: return "package";
    case Restriction::Function: return "function";
  }
  return "class";
}

}  // namespace vmt::ast
