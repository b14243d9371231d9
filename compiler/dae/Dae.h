// The DAE form: the flat model lowered to scalar unknowns and scalar residual equations.
//
// Structural analysis works on scalars: every array variable becomes its elements (x[1], x[2]),
// for-equations are unrolled, array equations split element-wise, if-equations with run-time
// conditions become one residual per branch row with if-expressions. Every residual is a node of
// the model's expression graph and keeps the source span of the equation it came from, so that
// diagnostics of later phases point into the user's file. Results of later passes (aliases,
// matching, index reduction, BLT) are kept beside the DAE, never inside it.
#pragma once

#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "ast/Ast.h"
#include "symbolic/ExpressionGraph.h"

namespace vmt::dae {

using symbolic::NodeId;
constexpr NodeId kNoNode = std::numeric_limits<NodeId>::max();

enum class StateSelect { Never, Avoid, Default, Prefer, Always };

struct Variable {
  std::string name;       // scalar flat name: a.b[2].x[3]
  bool discrete = false;  // Integer/Boolean/enumeration, or assigned only in when-equations
  NodeId start = kNoNode;
  bool fixed = false;
  NodeId nominal = kNoNode;
  StateSelect stateSelect = StateSelect::Default;
  std::string unit;
  std::string description;
  Span span;
};

struct Parameter {
  std::string name;
  NodeId binding = kNoNode;
  bool constant = false;
  bool input = false;  // a top-level input: known, but changes with time
  Span span;
};

struct Equation {
  NodeId residual = kNoNode;  // lhs - rhs = 0
  Span span;
  bool inWhen = false;        // from a when-equation: active at events only
  std::string text;           // the source equation as written, for diagnostics
  // When-equations: the variable the equation assigns, and the clock when its condition is
  // sample(start, interval) (kNoNode for other conditions, which code generation rejects).
  int assigned = -1;
  NodeId sampleStart = kNoNode;
  NodeId sampleInterval = kNoNode;
};

struct Dae {
  std::string name;
  symbolic::ExpressionGraph graph;
  std::vector<Variable> variables;
  std::vector<Parameter> parameters;
  std::vector<Equation> equations;
  std::vector<Equation> initialEquations;
  std::unordered_map<std::string, std::uint32_t> variableIndex;
  std::unordered_map<std::string, std::uint32_t> parameterIndex;

  std::string variableName(std::uint32_t index, std::uint32_t order) const;
  std::string toString(NodeId id) const;
};

}  // namespace vmt::dae
