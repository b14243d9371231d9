// Prints expressions as Modelica text: every phase that names an expression in a message or a
// dump uses it (instantiate, flatten, the symbolic core, lowering, code generation).
//
// The output is valid Modelica and deterministic byte for byte: reals print in their shortest
// round-trip form (always with a '.' or an exponent so they stay Real) and parentheses appear
// exactly where MLS precedence needs them.
#pragma once

#include <string>
#include <vector>

#include "ast/Ast.h"

namespace vmt::ast {

std::string formatReal(double value);
std::string quoteString(const std::string& text);
std::string toString(const Expr& expr);
std::string toString(const ExprPtr& expr);
std::string toString(const std::vector<RefPart>& path);

}  // namespace vmt::ast
