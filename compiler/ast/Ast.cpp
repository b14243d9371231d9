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

ExprPtr integerLiteral(long long value, const Span& span) {
  auto e = std::make_shared<Expr>();
  e->kind = ExprKind::Integer;
  e->intValue = value;
  e->span = span;
  return e;
}

ExprPtr flatRef(const std::string& name, std::vector<ExprPtr> subscripts, const Span& span) {
  auto e = std::make_shared<Expr>();
  e->kind = ExprKind::Ref;
  e->path.push_back({name, std::move(subscripts)});
  e->span = span;
  return e;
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
