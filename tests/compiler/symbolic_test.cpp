// Unit tests of the symbolic core: hash-consing, simplification, and differentiation checked
// against textbook derivatives evaluated at sample points (independent of the graph's printer).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "symbolic/ExpressionGraph.h"

namespace vmt::symbolic {
namespace {

// Numeric evaluation of a node with x = Variable(0, 0), x' = Variable(0, 1), t = time.
double evaluate(const ExpressionGraph& g, NodeId id, double x, double xdot, double t) {
  const Node& n = g.node(id);
  auto arg = [&](std::size_t i) { return evaluate(g, n.args[i], x, xdot, t); };
  switch (n.op) {
    case Op::Constant: return n.value;
    case Op::Variable: return n.order == 0 ? x : xdot;
    case Op::Time: return t;
    case Op::Add: return arg(0) + arg(1);
    case Op::Sub: return arg(0) - arg(1);
    case Op::Mul: return arg(0) * arg(1);
    case Op::Div: return arg(0) / arg(1);
    case Op::Pow: return std::pow(arg(0), arg(1));
    case Op::Neg: return -arg(0);
    case Op::Call:
      switch (n.index) {
        case Sin: return std::sin(arg(0));
        case Cos: return std::cos(arg(0));
        case Exp: return std::exp(arg(0));
        case Log: return std::log(arg(0));
        case Sqrt: return std::sqrt(arg(0));
        case Atan: return std::atan(arg(0));
        default: break;
      }
      break;
    default: break;
  }
  ADD_FAILURE() << "unexpected node in test evaluation";
  return 0;
}

TEST(ExpressionGraph, InternsEqualNodesAndSimplifies) {
  ExpressionGraph g;
  NodeId x = g.variable(0);
  EXPECT_EQ(g.add(x, g.constant(1)), g.add(g.constant(1), x));  // commutative operands are ordered
  EXPECT_EQ(g.add(x, g.constant(0)), x);
  EXPECT_EQ(g.mul(x, g.constant(1)), x);
  EXPECT_TRUE(g.isConstant(g.mul(x, g.constant(0)), 0));
  EXPECT_TRUE(g.isConstant(g.sub(x, x), 0));
  EXPECT_EQ(g.neg(g.neg(x)), x);
  EXPECT_TRUE(g.isConstant(g.add(g.constant(2), g.constant(3)), 5));
}

TEST(ExpressionGraph, TimeDerivativeRaisesTheOrderOfVariables) {
  ExpressionGraph g;
  NodeId x = g.variable(3, 1);
  const Node& d = g.node(g.timeDerivative(x));
  EXPECT_EQ(d.op, Op::Variable);
  EXPECT_EQ(d.index, 3u);
  EXPECT_EQ(d.order, 2u);
  EXPECT_TRUE(g.isConstant(g.timeDerivative(g.parameter(0)), 0));
  EXPECT_TRUE(g.isConstant(g.timeDerivative(g.time()), 1));
}

// d/dt f(x(t)) = f'(x) x', compared with the analytic derivative at several points.
TEST(ExpressionGraph, ChainRuleMatchesAnalyticDerivatives) {
  struct Case {
    const char* name;
    std::function<NodeId(ExpressionGraph&, NodeId)> build;
    std::function<double(double)> derivative;  // df/dx, by hand
  };
  std::vector<Case> cases = {
      {"x^3", [](ExpressionGraph& g, NodeId x) { return g.pow(x, g.constant(3)); }, [](double x) { return 3 * x * x; }},
      {"sin(x)*x", [](ExpressionGraph& g, NodeId x) { return g.mul(g.call(Sin, {x}), x); },
       [](double x) { return std::cos(x) * x + std::sin(x); }},
      {"exp(2x)/x", [](ExpressionGraph& g, NodeId x) { return g.div(g.call(Exp, {g.mul(g.constant(2), x)}), x); },
       [](double x) { return std::exp(2 * x) * (2 * x - 1) / (x * x); }},
      {"log(sqrt(x))", [](ExpressionGraph& g, NodeId x) { return g.call(Log, {g.call(Sqrt, {x})}); }, [](double x) { return 0.5 / x; }},
      {"atan(x)", [](ExpressionGraph& g, NodeId x) { return g.call(Atan, {x}); }, [](double x) { return 1 / (1 + x * x); }},
      {"x^x", [](ExpressionGraph& g, NodeId x) { return g.pow(x, x); }, [](double x) { return std::pow(x, x) * (std::log(x) + 1); }},
  };
  for (const Case& c : cases) {
    ExpressionGraph g;
    NodeId x = g.variable(0);
    NodeId f = c.build(g, x);
    NodeId dfdt = g.timeDerivative(f);
    NodeId dfdx = g.partial(f, 0, 0);
    for (double at : {0.3, 1.1, 2.5}) {
      double xdot = 0.7;
      EXPECT_NEAR(evaluate(g, dfdt, at, xdot, 0), c.derivative(at) * xdot, 1e-9 * (1 + std::abs(c.derivative(at)))) << c.name << " at " << at;
      EXPECT_NEAR(evaluate(g, dfdx, at, xdot, 0), c.derivative(at), 1e-9 * (1 + std::abs(c.derivative(at)))) << c.name << " at " << at;
    }
  }
}

TEST(ExpressionGraph, PartialDerivativeSeesStructuralCancellation) {
  ExpressionGraph g;
  NodeId x = g.variable(0), y = g.variable(1);
  NodeId f = g.sub(g.add(x, y), x);  // x + y - x
  EXPECT_TRUE(g.isConstant(g.partial(f, 0, 0), 0));
  EXPECT_TRUE(g.isConstant(g.partial(f, 1, 0), 1));
}

TEST(ExpressionGraph, UserFunctionsWithoutDerivativeAreReported) {
  ExpressionGraph g;
  NodeId f = g.call(g.userFunction("Pkg.f"), {g.variable(0)});
  try {
    g.timeDerivative(f);
    FAIL() << "expected a DifferentiationError";
  } catch (const DifferentiationError& e) {
    EXPECT_EQ(e.function, "Pkg.f");
  }
}

}  // namespace
}  // namespace vmt::symbolic
