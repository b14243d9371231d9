// The generator of one model's C++ source (a vmt::runtime::Model; CodeGen.h is the entry point),
// private to codegen. Its methods are split by concern, one file each:
//   Generator.cpp   the class definition: sizes, parameters, start values, initial conditions,
//                   external objects, residual, outputs;
//   Expressions.cpp the C++ expression emitter: tokens of the solver slots and ModelData, shared
//                   sub-expressions as temporaries, the explicit unknowns (locals);
//   Tables.cpp      the static tables: parameter and output names, sources, the experiment;
//   Jacobian.cpp    the iteration matrix and the initialization system's Jacobian;
//   Events.cpp      the relations that generate events, the when-clauses' pieces, assertions;
//   StateSets.cpp   dynamic state sets.
// Where each unknown lives is decided before, by Layout.h.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "codegen/CodeGen.h"
#include "codegen/Functions.h"
#include "codegen/Layout.h"
#include "codegen/LoopRolling.h"
#include "codegen/Unsupported.h"

namespace vmt::codegen {

using dae::NodeId;
using symbolic::Builtin;
using symbolic::Node;
using symbolic::Op;

// C++ text of a double (with infinities and NaN) and of a string literal.
std::string literal(double v);
std::string quoted(const std::string& s);

class Generator {
 public:
  Generator(const flat::FlatModel& model, structure::StructuralAnalysis& a, const SolverLayout& layout,
            const std::function<std::string(const Span&)>& location)
      : model_(model), a_(a), d_(a.dae), g_(a.dae.graph), r_(a.reduced), layout_(layout), location_(location), functions_(model) {
    // p[] holds the numeric parameters in DAE order; external objects (which lowering numbers
    // after them) and the selections of dynamic state sets (which index reduction adds after
    // those) are not in the same places in both.
    for (const dae::Parameter& parameter : d_.parameters) {
      parameterSlot_.push_back(parameter.externalObject >= 0 ? -1 : static_cast<int>(numeric_.size()));
      if (parameter.externalObject < 0) numeric_.push_back(static_cast<std::uint32_t>(parameterSlot_.size() - 1));
    }
  }

  GeneratedCode run();

 private:
  void classDefinition(std::ostream& out);

  // The start of a generated method: p, and with `locals` the explicit unknowns in w.
  static std::string readData(bool locals);

  // What one instance's ModelData holds (the runtime allocates it): the parameters, the scratch
  // of the explicit unknowns, and, held between events, the discrete variables, the relations that
  // generate events, the when-conditions (for their rising edges) and the external objects.
  void dataSizes(std::ostream& out) const;

  // A Jacobian is generated aside, so that a failure leaves no half of it: a user function
  // without a derivative, or a derivative function that cannot be generated, makes the runtime
  // difference the residual instead.
  void optionalJacobian(std::ostream& out, void (Generator::*generateJacobian)(std::ostream&), const char* what);

  std::string variableToken(std::uint32_t v, std::uint32_t order) const;

  // C++ text of one node given the text of its children.
  std::string operation(const Node& n, const std::vector<std::string>& c) const;

  std::string call(const Node& n, const std::vector<std::string>& c) const;

  // In equations a String exists only as a constructor argument, and an external object only as
  // itself: each argument must match the kind of its input.
  void checkArguments(const flat::Function& f, const Node& n) const;

  // Parameters are numbered numeric ones first, then the external objects (Lower.cpp).
  std::size_t numericParameters() const { return numeric_.size(); }
  std::string parameterToken(std::uint32_t index) const { return "p[" + std::to_string(parameterSlot_[index]) + "]"; }

  // The constructors, once before the run in declaration order, and the destructors, last first
  // (Model.h). A constructor's numeric arguments are expressions of the parameters (flatten
  // rejects others, T022).
  void externalObjects(std::ostream& out);

  // Objects are constructed in declaration order: an argument may use the objects before it only.
  void usesLaterObject(NodeId id, std::size_t object, const std::string& name) const;

  // pre(v) of a discrete v: the value before the event, data.discretes[k], in every context.
  int preOfDiscrete(NodeId id) const;

  // The relation `id` as one of the held, event-generating relations (data.relations[k]), or -1:
  // relations are computed afresh only where assertions are checked.
  int heldRelation(NodeId id) const;

  std::string leafToken(NodeId id) const;

  bool isLeaf(NodeId id) const;

  // Small expressions (parameters, start values, outputs): written inline.
  std::string inlineExpression(NodeId id) const;

  // One NameBlock per parameter array whose elements follow each other in row-major order (how
  // lowering scalarizes them), one per other parameter.
  void parameterNames(std::ostream& out) const;

  void tables(std::ostream& out) const;

  void experiment(std::ostream& out) const;

  void parameters(std::ostream& out);

  // Conditions that fix a state to an expression of parameters give its start value (the first
  // guess of the initialization system, or the value itself when that is all there is).
  void initialValues();

  void initialConditions(std::ostream& out) const;

  // The nominal attribute of each solver unknown (1 for derivatives and where none is given).
  void nominalValues(std::ostream& out) const;

  void startValues(std::ostream& out) const;

  struct Assignment {
    std::string target;
    NodeId value;
    std::string comment;
    NodeId subtracted = dae::kNoNode;  // target = value - subtracted
    Span span = {};                    // the source equation, for errors
    NodeId timesCj = dae::kNoNode;     // target = value + cj * timesCj
  };

  // Emits `target = value;` for each assignment, computing every interior node once as a
  // numbered temporary, in node order (children first) and only before its first use.
  void statements(std::ostream& out, const std::vector<Assignment>& assignments, const std::string& indent = "    ") const;

  void locals(std::ostream& out) const;

  // The assignments of the explicit unknowns, in BLT order: all of them, or (with `roots`) only
  // those the expressions `roots` need, directly or through other explicit unknowns.
  std::vector<Assignment> localAssignments(const std::vector<NodeId>* roots) const;

  // The relations that generate state events (MLS 8.5): every <, <=, >, >= reachable from the
  // residual, the explicit unknowns or a when-condition without passing through noEvent(), whose
  // operands change continuously (contain time or a continuous unknown). Each gets a zero-crossing
  // function lhs - rhs and a held value data.relations[k]. Also numbers the when-conditions.
  void collectCrossings();

  // The value of the when-equation `branch` for discrete variable `variable`.
  static NodeId assignedValue(const dae::WhenBranch& branch, std::uint32_t variable);

  // The C++ text of an attribute expression free of variables (start, nominal), or nullopt when
  // it is absent or depends on variables.
  std::optional<std::string> parameterExpression(NodeId id) const;

  // The model's pieces of the event iteration (runtime/solver/EventIteration.h runs it): discrete
  // start values, sample() clocks, zero-crossing functions with their relations, the
  // when-conditions and the bodies of the branches that fire. A model without events keeps
  // Model's defaults.
  void events(std::ostream& out);

  // Collects the sample(start, interval) calls in `id`; true when there is one.
  bool samples(NodeId id, std::set<NodeId>& found) const;

  bool calls(NodeId id, std::uint32_t function) const;

  void assertions(std::ostream& out);

  void residual(std::ostream& out) const;

  // The solver slots of every (variable, order) node: y first, y' second (states only).
  struct SolverSlots {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> y, yp;
  };
  SolverSlots solverSlots() const;

  // (variable, order) of an explicit unknown -> its value in terms of the solver's unknowns.
  using Expansion = std::map<std::pair<std::uint32_t, std::uint32_t>, NodeId>;
  NodeId expand(NodeId id, const Expansion& expanded);

  // The explicit unknowns are functions of the solver's unknowns: each is expanded in BLT order
  // (its solution with the earlier ones substituted) and registered in expandedLocal_, so that
  // generated derivatives read its value from w, as computed by locals().
  Expansion expandLocals();

  // The nonzero partial derivatives of `residual` (explicit unknowns expanded) by the solver's
  // y and y', per slot.
  struct Partials {
    std::map<int, NodeId> y, yp;
  };
  Partials partials(NodeId residual, const SolverSlots& slots, const Expansion& expanded);

  // One entry of a generated sparse Jacobian: value + cj * timesCj (kNoNode: value alone).
  struct Entry {
    int row;
    NodeId value, timesCj;
  };
  using Columns = std::vector<std::vector<Entry>>;
  // The Model methods of one generated Jacobian, and the names of its rows and columns in the
  // comments of the generated code.
  struct JacobianMethods {
    std::string has, nonZeros, columnStarts, rows, evaluate, parameters, unusedParameters, rowName, columnName;
  };

  // The row of each Jacobian entry, written as code that fills the table once, so that the rows
  // of a dense block roll into loops: `row[i]` is i, an index the loop roller can advance.
  void jacobianRows(std::ostream& out, const Columns& columns, std::size_t count) const;

  // The CSC tables and the function that fills the values in their order.
  void writeJacobian(std::ostream& out, const JacobianMethods& methods, const Columns& columns);

  // The iteration matrix dF/dy + cj dF/dy' from the symbolic core, sparse (CSC): the partial
  // derivatives of the residual rows with the explicit unknowns expanded.
  void jacobian(std::ostream& out);

  // The Jacobian of the initialization system [F; C] by its unknowns (y, then the states' y':
  // the states are the first slots, so y'_k is column layout_.slots + k): the residual rows and the
  // initial conditions differentiated like jacobian() does.
  void initialJacobian(std::ostream& out);

  void outputs(std::ostream& out) const;


  static constexpr double kDummyPreference = 10;

  // Dynamic state sets: their tables, the constraints' Jacobian with respect to the candidate
  // derivatives (partial derivatives of the residuals, the explicit unknowns read from w), and
  // the candidates' values.
  void stateSets(std::ostream& out) const;

 public:
  // The source of what is being generated, for the location of an Unsupported error.
  const Span& where() const { return where_; }

 private:
  mutable Span where_ = {};
  const flat::FlatModel& model_;
  const structure::StructuralAnalysis& a_;
  const dae::Dae& d_;
  symbolic::ExpressionGraph& g_;  // the same graph as d_.graph, for the Jacobian's new nodes
  const index_reduce::IndexReduction& r_;
  const SolverLayout& layout_;
  const std::function<std::string(const Span&)>& location_;
  mutable FunctionWriter functions_;  // the user functions the generated code calls
  std::vector<int> parameterSlot_;      // per DAE parameter: its index in p[], or -1 for an external object
  std::vector<std::uint32_t> numeric_;  // the DAE parameters in p[], in order
  std::vector<bool> fromObject_;        // per DAE parameter: computed from an external object (objectParameters)
  // Which values a generated function reads: held relations and discrete values between events,
  // the new discrete values inside an event, when-conditions with their clocks, or relations
  // computed afresh (assertions).
  enum class Context { Continuous, Event, Conditions, Live };
  std::map<int, NodeId> initialValue_;  // per state node: its value from an initial equation
  std::map<NodeId, int> crossingOf_;    // relation node -> index into crossings_ (data.relations)
  std::vector<NodeId> crossings_;       // the relations that generate state events
  std::size_t conditionCount_ = 0;      // when-condition entries (data.conditions)
  // In the Jacobian: an explicit unknown's value written in terms of the solver's unknowns -> its
  // index in w (the derivatives reuse the computed value instead of expanding it again).
  std::map<NodeId, int> expandedLocal_;
  mutable Context context_ = Context::Continuous;
};

}  // namespace vmt::codegen
