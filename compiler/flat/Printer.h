// Prints expressions, equations and whole flat models as Modelica text (vmtc flatten, --dump=flat).
//
// The output is valid Modelica and deterministic byte for byte: reals print in their shortest
// round-trip form (always with a '.' or an exponent so they stay Real), parentheses appear exactly
// where MLS precedence needs them, and the order is the order of instantiation.
#pragma once

#include <iosfwd>
#include <string>

#include "ast/Ast.h"
#include "flat/FlatModel.h"

namespace vmt::flat {

std::string formatReal(double value);
std::string quoteString(const std::string& text);
std::string toString(const ast::Expr& expr);
std::string toString(const ast::ExprPtr& expr);
std::string toString(const std::vector<ast::RefPart>& path);

void printModel(std::ostream& out, const FlatModel& model);

}  // namespace vmt::flat
