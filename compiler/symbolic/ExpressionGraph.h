// The symbolic expression core: one hash-consed expression DAG per model.
//
// Every node is interned, so equal sub-expressions are one node: differentiation, simplification
// and (later) Jacobian code generation share work through memo tables keyed by node id. Nodes are
// built through the factory functions, which simplify locally (constant folding, x + 0, x * 1,
// x * 0, -(-x), x - x) so that structural analysis sees the incidence a user would expect.
//
// Variables carry a derivative order: Variable(v, 0) is v, Variable(v, 1) is der(v), and so on,
// which is what index reduction needs when it differentiates equations with respect to time.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <iterator>
#include <memory>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

namespace vmt::symbolic {

using NodeId = std::uint32_t;

enum class Op : std::uint8_t {
  Constant,   // value
  Variable,   // index = DAE variable, order = derivative order
  Parameter,  // index = DAE parameter
  Time,
  Add, Sub, Mul, Div, Pow, Neg,
  Call,       // index = function id (builtin or user), args
  If,         // args = condition, then, else
  Less, LessEq, Greater, GreaterEq, Equal, NotEqual, And, Or, Not,
};

// Built-in functions known to the symbolic core (user functions get ids after these).
enum Builtin : std::uint32_t {
  Sin, Cos, Tan, Asin, Acos, Atan, Atan2, Sinh, Cosh, Tanh, Exp, Log, Log10, Sqrt, Abs, Sign,
  Min, Max, Floor, Ceil, Integer, Mod, Rem, Div_, Pre, Edge, Change, Sample, Initial, Terminal,
  NoEvent, Smooth, Homotopy, Delay,
  BuiltinCount
};

// The arguments of a node, a read-only range. Up to three (every operator and most calls) are
// stored in place, so that a node costs no allocation of its own; a longer list lives in its
// graph, and the place holds a pointer to it.
class NodeArgs {
 public:
  const NodeId* begin() const {
    if (count_ <= kInPlace) return inPlace_;
    const NodeId* list;
    std::memcpy(&list, inPlace_, sizeof list);
    return list;
  }
  const NodeId* end() const { return begin() + count_; }
  std::reverse_iterator<const NodeId*> rbegin() const { return std::reverse_iterator<const NodeId*>(end()); }
  std::reverse_iterator<const NodeId*> rend() const { return std::reverse_iterator<const NodeId*>(begin()); }
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  NodeId operator[](std::size_t i) const { return begin()[i]; }
  NodeId back() const { return begin()[count_ - 1]; }

 private:
  friend class ExpressionGraph;
  static constexpr std::uint32_t kInPlace = 3;
  static_assert(sizeof(const NodeId*) <= kInPlace * sizeof(NodeId));
  NodeId inPlace_[kInPlace] = {};
  std::uint32_t count_ = 0;
};

struct Node {
  Op op = Op::Constant;
  std::uint32_t index = 0;
  std::uint32_t order = 0;
  double value = 0;
  NodeArgs args;
};

class ExpressionGraph {
 public:
  ExpressionGraph();

  NodeId constant(double value);
  NodeId variable(std::uint32_t index, std::uint32_t order = 0);
  NodeId parameter(std::uint32_t index);
  NodeId time();
  NodeId add(NodeId a, NodeId b);
  NodeId sub(NodeId a, NodeId b);
  NodeId mul(NodeId a, NodeId b);
  NodeId div(NodeId a, NodeId b);
  NodeId pow(NodeId a, NodeId b);
  NodeId neg(NodeId a);
  NodeId call(std::uint32_t function, std::vector<NodeId> args);
  NodeId ifThenElse(NodeId condition, NodeId a, NodeId b);
  NodeId relation(Op op, NodeId a, NodeId b);
  NodeId logical(Op op, NodeId a, NodeId b);
  NodeId logicalNot(NodeId a);

  const Node& node(NodeId id) const { return nodes_[id]; }
  std::size_t size() const { return nodes_.size(); }
  bool isConstant(NodeId id, double value) const {
    return nodes_[id].op == Op::Constant && nodes_[id].value == value;
  }

  // User functions: registered by name; their ids start at BuiltinCount.
  std::uint32_t userFunction(const std::string& name);
  // A derivative annotation (MLS 12.7.1): d f(x) = derivative(x, dx for each input with
  // differentiated[i] set, i.e. the Real ones).
  void setDerivative(std::uint32_t function, std::uint32_t derivative, std::vector<bool> differentiated);
  // For a function without a derivative: why (a DifferentiationError through it says so).
  void setNoDerivativeReason(std::uint32_t function, std::string reason);
  const std::string& functionName(std::uint32_t function) const;

  // d/dt of an expression; variables of order k become order k+1, parameters and constants 0.
  // Throws DifferentiationError for functions without a known derivative.
  NodeId timeDerivative(NodeId id);
  // Partial derivative with respect to Variable(index, order).
  NodeId partial(NodeId id, std::uint32_t index, std::uint32_t order);

  // Every first partial derivative of `root` at once, by reverse accumulation over its DAG (one
  // sweep, instead of one forward pass per variable): (index, order) -> d root / d Variable(index,
  // order), for the variables root contains. Same rules as partial().
  std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, NodeId>> gradient(NodeId root);

  // Rebuilds `id` with every Variable(index, order) replaced by replacement(index, order)
  // (which returns kKeepVariable to keep it), simplifying on the way. With
  // `insidePre` false, arguments of pre() are kept: pre(v) is the value before an event, a
  // different quantity from v when solving an equation for v.
  NodeId substitute(NodeId id, const std::function<NodeId(std::uint32_t, std::uint32_t)>& replacement, bool insidePre = true);
  static constexpr NodeId kKeepVariable = static_cast<NodeId>(-1);

  // Whether `id` depends on neither variables (not even through pre()) nor time: a value known
  // before the simulation starts, from parameters and constants.
  bool isParametric(NodeId id) const;

  // Calls f(index, order) once per variable occurrence kind in `id` (each distinct pair once).
  void variables(NodeId id, const std::function<void(std::uint32_t, std::uint32_t)>& f) const;

  // Modelica text of an expression; names come from the callbacks.
  std::string toString(NodeId id, const std::function<std::string(std::uint32_t, std::uint32_t)>& variableName,
                       const std::function<std::string(std::uint32_t)>& parameterName) const;

 private:
  // The fields that identify a node, viewing its arguments: a lookup allocates nothing.
  struct NodeKey {
    Op op = Op::Constant;
    std::uint32_t index = 0;
    std::uint32_t order = 0;
    double value = 0;
    std::span<const NodeId> args;
  };

  // Nodes in fixed-size chunks, so that a `const Node&` stays valid while new nodes are interned
  // (differentiation and substitution hold one across the calls that build their result).
  class NodeStore {
   public:
    const Node& operator[](NodeId id) const { return chunks_[id >> kChunkBits][id & (kChunkSize - 1)]; }
    std::size_t size() const { return size_; }
    void push_back(Node node);

   private:
    static constexpr unsigned kChunkBits = 12;
    static constexpr std::size_t kChunkSize = std::size_t{1} << kChunkBits;
    std::vector<std::unique_ptr<Node[]>> chunks_;
    std::size_t size_ = 0;
  };

  // One slot of the open-addressing table of interned nodes: the node's hash and id.
  struct Slot {
    std::uint32_t hash = 0;
    NodeId id = static_cast<NodeId>(-1);
  };

  NodeId intern(NodeKey key);
  NodeArgs store(std::span<const NodeId> args);
  NodeId binary(Op op, NodeId a, NodeId b);
  static std::uint32_t hashOf(const NodeKey& key);
  static bool matches(const Node& node, const NodeKey& key);
  void growTable();
  NodeId callDerivative(const Node& n, const std::function<NodeId(NodeId)>& d);
  NodeId partialOf(NodeId id, std::uint32_t index, std::uint32_t order, std::uint32_t stamp);

  // A memo from node to node for one top-level call (of partial or substitute). Entries of earlier
  // calls carry older stamps, so a new call clears nothing; a call nested in another (through a
  // callback) takes a newer stamp, and the outer one then recomputes what the inner overwrote.
  struct NodeMemo {
    std::vector<NodeId> result;
    std::vector<std::uint32_t> stamp;
    std::uint32_t latest = 0;

    std::uint32_t begin();
    bool has(NodeId id, std::uint32_t current) const { return id < stamp.size() && stamp[id] == current; }
    void store(NodeId id, std::uint32_t current, NodeId value, std::size_t nodeCount);
  };

  static constexpr NodeId kNone = static_cast<NodeId>(-1);
  NodeId zero_ = kNone;
  NodeId one_ = kNone;
  NodeStore nodes_;
  std::vector<Slot> table_;                      // power-of-two size, at most half full
  std::vector<NodeId> timeDerivatives_;          // per node: d/dt, or kNone before it is asked for
  NodeMemo partials_;
  NodeMemo substituted_;
  // variables()' marks of visited nodes, valid where equal to variablesStamp_ (so variables(),
  // though const, must not run in two threads at once).
  mutable std::vector<std::uint32_t> visitedStamp_;
  mutable std::uint32_t variablesStamp_ = 0;
  std::vector<std::unique_ptr<NodeId[]>> longArgumentLists_;  // of nodes with more than NodeArgs::kInPlace
  std::vector<std::string> userFunctions_;
  struct Derivative {
    std::uint32_t function;
    std::vector<bool> differentiated;
  };
  std::unordered_map<std::uint32_t, Derivative> derivatives_;
  std::unordered_map<std::uint32_t, std::string> noDerivativeReasons_;
  std::unordered_map<std::string, std::uint32_t> userFunctionIds_;
};

struct DifferentiationError {
  std::string function;
  std::string message;
};

const char* builtinName(std::uint32_t function);
// The builtin id of a Modelica built-in function name, or BuiltinCount when it is none.
std::uint32_t builtinByName(const std::string& name);

}  // namespace vmt::symbolic
