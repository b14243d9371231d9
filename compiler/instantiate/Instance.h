// The instance tree: what instantiation builds and flattening walks.
//
// An Instance is one component (or the top model) with its elements merged from the class and all
// its base classes; an Element is one declared component inside it, with the merged modification
// that applies to it (outer modifications override extends modifications, which override the
// declaration's own, MLS 7.2). Every expression keeps the Env it was written in: the instance whose
// elements it can name and the class whose text holds it (for imports and enclosing packages).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "ast/Ast.h"
#include "instantiate/Evaluate.h"

namespace vmt::instantiate {

struct Instance;

struct Env {
  Instance* instance = nullptr;           // null in a pure class scope (package constants, types)
  const ast::ClassDef* lexical = nullptr;  // the class whose text holds the expression
};

// A merged modification tree. The binding keeps the Env it must be resolved in.
struct ModNode {
  std::string name;
  ast::ExprPtr binding;
  Env env;
  bool each = false;
  bool final = false;
  Span span;
  std::vector<ModNode> children;

  const ModNode* find(const std::string& childName) const;
  ModNode* find(const std::string& childName);
  bool empty() const { return !binding && children.empty(); }
};

enum class LeafKind { None, Real, Integer, Boolean, String, Enumeration, ExternalObject };

struct Element {
  std::string name;
  const ast::ComponentDecl* decl = nullptr;
  const ast::ClassDef* lexical = nullptr;  // the class that declares it (a base class when inherited)
  ModNode mod;
  ast::TypePrefix prefix;  // declaration prefix merged with those of short class definitions

  enum class State { Pending, Active, Done };
  State state = State::Pending;
  bool enabled = true;                       // false when its condition evaluated to false
  bool connector = false;                    // its class (or a short class on the way) is a connector
  const ast::ClassDef* typeClass = nullptr;  // after following short class definitions
  LeafKind leaf = LeafKind::None;
  std::string typeName;  // leaf type name as printed (Real, or the enumeration's full name)
  std::vector<long long> dims;
  // Per dimension, Boolean or the enumeration whose values index it (Real z[E]); null (or absent)
  // for an Integer-indexed dimension.
  std::vector<const ast::ClassDef*> dimensionTypes;
  std::vector<std::unique_ptr<Instance>> children;  // structured components: one per array element
  Element* inner = nullptr;                         // for an outer element: the matching inner

  std::optional<Value> value;  // cached structural value
  bool evaluating = false;

  bool isParameterOrConstant() const {
    return prefix.variability == ast::Variability::Parameter || prefix.variability == ast::Variability::Constant;
  }
};

template <typename T>
struct InClass {
  const T* item;
  const ast::ClassDef* lexical;  // where its names are looked up
};

struct Instance {
  std::string path;  // flat name prefix: "" for the top model, else "a.b[2]"
  const ast::ClassDef* cls = nullptr;
  Instance* parent = nullptr;
  Element* owner = nullptr;  // the element this instance is (an element of) ; null at the top

  std::vector<std::unique_ptr<Element>> elements;
  std::unordered_map<std::string, Element*> byName;
  std::vector<InClass<ast::Equation>> equations;
  std::vector<InClass<ast::Equation>> initialEquations;
  std::vector<InClass<std::vector<ast::Statement>>> algorithms;
  std::vector<InClass<std::vector<ast::Statement>>> initialAlgorithms;

  Element* find(const std::string& name) const {
    auto it = byName.find(name);
    return it == byName.end() ? nullptr : it->second;
  }
  std::string childPath(const std::string& name) const { return path.empty() ? name : path + "." + name; }
};

}  // namespace vmt::instantiate
