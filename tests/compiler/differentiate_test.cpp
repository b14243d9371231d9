// Tests of compiler/differentiate: derivative functions generated from function bodies. The
// derivatives are checked by evaluating the generated algorithm's expressions symbolically, and
// the refusals by their reasons.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "differentiate/FunctionDerivatives.h"
#include "flat/Printer.h"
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

// The algorithm as text, one statement per line (assignments only).
std::string assignments(const flat::Function& f) {
  std::string out;
  for (const auto& algorithm : f.algorithms) {
    for (const auto& s : algorithm) {
      if (s.kind == ast::StatementKind::Assign) out += flat::toString(*s.lhs) + " := " + flat::toString(*s.rhs) + "\n";
    }
  }
  return out;
}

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
  // d(y * sin(x)) = y cos(x) der_x + sin(x) der_y (the product rule, in the symbolic core's
  // order of terms), computed before y changes.
  EXPECT_EQ(assignments(d),
            "der_y := der_x\n"
            "y := x\n"
            "der_y := y * (der_x * cos(x)) + sin(x) * der_y\n"
            "y := y * sin(x)\n");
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
  EXPECT_EQ(assignments(function(model, "M.g$der")),
            "i := 2\n"
            "der_y := i * der_x\n"
            "y := i * x\n");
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
