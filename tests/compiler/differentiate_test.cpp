// Tests of compiler/differentiate: derivative functions generated from function bodies. The
// derivatives are checked by evaluating the generated expressions at a point against rules worked
// out by hand (not against the symbolic core's term order), and the refusals by their reasons.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

#include "differentiate/FunctionDerivatives.h"
#include "ast/Printer.h"
#include "flatten/Flatten.h"
#include "instantiate/Instantiate.h"
#include "load/Loader.h"

namespace vmt {
namespace {

// The flat model of `model` in `text`, with the derivatives added.
flat::FlatModel derive(const std::string& text, const std::string& model) {
  const std::string path = ::testing::TempDir() + "/differentiate_test.mo";
  std::ofstream(path) << text;
  SourceManager sources;
  DiagnosticSink sink;
  load::Loader loader(sources, sink, {});
  EXPECT_TRUE(loader.loadFile(path));
  instantiate::Instantiator instantiator(loader, sink);
  instantiate::Instance* top = instantiator.instantiateModel(model);
  EXPECT_NE(top, nullptr);
  flat::FlatModel flat = flatten::flatten(instantiator, *top, model);
  EXPECT_FALSE(sink.hasErrors());
  differentiate::addFunctionDerivatives(flat);
  return flat;
}

const flat::Function& function(const flat::FlatModel& model, const std::string& name) {
  for (const auto& f : model.functions) {
    if (f.name == name) return f;
  }
  throw std::runtime_error("no function " + name);
}

// The value of a generated expression (literals, variables, + - * / ^, sin, cos) at `values`:
// derivatives are checked against rules worked out by hand, not against the core's term order.
double evaluate(const ast::Expr& e, const std::map<std::string, double>& values) {
  auto child = [&](std::size_t k) { return evaluate(*e.children[k], values); };
  switch (e.kind) {
    case ast::ExprKind::Real: return e.realValue;
    case ast::ExprKind::Integer: return static_cast<double>(e.intValue);
    case ast::ExprKind::Ref: return values.at(e.path[0].name);
    case ast::ExprKind::Unary: return e.op == ast::Op::Neg ? -child(0) : child(0);
    case ast::ExprKind::Binary:
      switch (e.op) {
        case ast::Op::Add: return child(0) + child(1);
        case ast::Op::Sub: return child(0) - child(1);
        case ast::Op::Mul: return child(0) * child(1);
        case ast::Op::Div: return child(0) / child(1);
        case ast::Op::Pow: return std::pow(child(0), child(1));
        default: break;
      }
      break;
    case ast::ExprKind::Call:
      if (e.path[0].name == "sin") return std::sin(child(0));
      if (e.path[0].name == "cos") return std::cos(child(0));
      break;
    default: break;
  }
  throw std::runtime_error("cannot evaluate " + ast::toString(e));
}

// The assignments' targets, in order.
std::vector<std::string> targets(const flat::Function& f) {
  std::vector<std::string> out;
  for (const auto& algorithm : f.algorithms) {
    for (const auto& s : algorithm) out.push_back(ast::toString(*s.lhs));
  }
  return out;
}

const ast::Expr& assigned(const flat::Function& f, std::size_t k) { return *f.algorithms.at(0).at(k).rhs; }

TEST(FunctionDerivatives, ProductRuleBeforeTheAssignment) {
  auto model = derive(R"(
model M
  function f
    input Real x;
    input Integer n;
    output Real y;
  algorithm
    y := x;
    y := y * sin(x);
  end f;
  Real z = f(time, 2);
end M;
)",
                      "M");
  const auto& f = function(model, "M.f");
  EXPECT_EQ(f.derivative, "M.f$der");
  const auto& d = function(model, "M.f$der");
  // Inputs: x, n, then der_x (Real inputs only, MLS 12.7.1); output der_y.
  ASSERT_EQ(d.inputs.size(), 3u);
  EXPECT_EQ(d.inputs[2].name, "der_x");
  ASSERT_EQ(d.outputs.size(), 1u);
  EXPECT_EQ(d.outputs[0].name, "der_y");
  // Each derivative comes before its assignment (it reads the old y): d(x) = der_x, then
  // d(y sin x) = der_y sin x + y cos x der_x (the product rule).
  EXPECT_EQ(targets(d), (std::vector<std::string>{"der_y", "y", "der_y", "y"}));
  const std::map<std::string, double> at = {{"x", 0.7}, {"der_x", 1.3}, {"y", -0.4}, {"der_y", 2.1}};
  EXPECT_DOUBLE_EQ(evaluate(assigned(d, 0), at), 1.3);
  EXPECT_DOUBLE_EQ(evaluate(assigned(d, 2), at), 2.1 * std::sin(0.7) - 0.4 * std::cos(0.7) * 1.3);
  // Differentiated again (f$der$der), up to kDepth.
  EXPECT_EQ(d.derivative, "M.f$der$der");
}

TEST(FunctionDerivatives, IntegerVariablesHaveNoDerivative) {
  auto model = derive(R"(
model M
  function g
    input Real x;
    output Real y;
  protected
    Integer i;
  algorithm
    i := 2;
    y := i * x;
  end g;
  Real z = g(time);
end M;
)",
                      "M");
  // No der_i: d(i * x) = i der_x, the Integer factor constant.
  const auto& d = function(model, "M.g$der");
  EXPECT_EQ(targets(d), (std::vector<std::string>{"i", "der_y", "y"}));
  EXPECT_DOUBLE_EQ(evaluate(assigned(d, 1), {{"i", 2}, {"x", 0.3}, {"der_x", 1.7}}), 2 * 1.7);
}

TEST(FunctionDerivatives, RefusalsSayWhy) {
  auto model = derive(R"(
model M
  function ext
    input Real x;
    output Real y;
  external "C" y = sin(x);
  end ext;
  function caller
    input Real x;
    output Real y;
  algorithm
    y := ext(x);
  end caller;
  function ranged
    input Real x;
    output Real y;
  algorithm
    y := 0;
    for k in 1:integer(x) loop
      y := y + x;
    end for;
  end ranged;
  function twoOutputs
    input Real x;
    output Real a;
    output Real b;
  algorithm
    a := x;
    b := x;
  end twoOutputs;
  Real z = ext(time) + caller(time) + ranged(time) + twoOutputs(time);
end M;
)",
                      "M");
  EXPECT_EQ(function(model, "M.ext").noDerivative, "it is an external function");
  EXPECT_NE(function(model, "M.caller").noDerivative.find("no derivative is known for function 'M.ext'"), std::string::npos);
  EXPECT_EQ(function(model, "M.ranged").noDerivative, "the range of its for-loop over 'k' depends on Real variables");
  EXPECT_EQ(function(model, "M.twoOutputs").noDerivative, "it has 2 outputs");
  EXPECT_TRUE(function(model, "M.caller").derivative.empty());
}

TEST(FunctionDerivatives, AnnotatedDerivativesAreKept) {
  auto model = derive(R"(
model M
  function f
    input Real x;
    output Real y;
  algorithm
    y := x ^ 2;
    annotation(derivative = fd);
  end f;
  function fd
    input Real x;
    input Real dx;
    output Real dy;
  algorithm
    dy := 2 * x * dx;
  end fd;
  Real z = f(time);
end M;
)",
                      "M");
  EXPECT_EQ(function(model, "M.f").derivative, "M.fd");
  for (const auto& f : model.functions) EXPECT_NE(f.name, "M.f$der");
}

}  // namespace
}  // namespace vmt
