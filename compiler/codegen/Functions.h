// Modelica functions called by a simulated model -> C++ functions of doubles.
//
// Scalar Real, Integer and Boolean inputs, one scalar output, protected scalars; algorithm
// sections with assignments, if/elseif/else, for over ranges, while, break and return; calls of
// built-ins and other functions (recursion included). Every value is a double, as in the rest of
// the generated code (Integer and Boolean values are exact in a double). A call with fewer
// arguments than inputs gets the input's default binding, computed from the earlier inputs by a
// wrapper per arity. `external "C"` functions are declared with C linkage and called directly
// (Real as double, Integer and Boolean as int); their Library annotations become link flags.
// External objects (MLS 12.9.7) are `void*` handles: inputs of that type take the handle, the
// constructor `T.constructor` returns one and the destructor `T.destructor` returns nothing; a
// String input (only constructors are given Strings, by the model's code) is a `const char*`.
// Anything else is UnsupportedFunction, naming the function.
#pragma once

#include <deque>
#include <initializer_list>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "dae/Dae.h"
#include "flat/FlatModel.h"

namespace vmt::codegen {

struct UnsupportedFunction {
  std::string message;
};

class FunctionWriter {
 public:
  explicit FunctionWriter(const flat::FlatModel& model);

  // The C++ call of Modelica function `name` with the given argument texts; generates the function
  // (and those it calls) on first use.
  std::string call(const std::string& name, const std::vector<std::string>& arguments);
  // The call of a specialization (dae/Dae.h: array arguments or an element of an array result)
  // named `name`, with the arguments' elements as `arguments`.
  std::string callSpecialization(const std::string& name, const dae::FunctionSpecialization& specialization,
                                 const std::vector<std::string>& arguments);

  bool empty() const { return definitions_.empty(); }
  // Declarations first (so that functions may call each other in any order), then definitions.
  std::string code() const;
  // -l and -L flags from the Library / LibraryDirectory annotations of external functions.
  const std::vector<std::string>& linkFlags() const { return linkFlags_; }

  // The function `name` (also "T.constructor" / "T.destructor" of an external object class T).
  const flat::Function& function(const std::string& name) const;
  // Whether `v` (a function's input or output) holds an external object.
  bool isExternalObject(const flat::Variable& v) const { return objectTypes_.count(v.typeName) != 0; }

 private:
  using Shape = std::vector<long long>;
  // The names visible in a function body, their C++ spelling, and the dimensions of the arrays
  // among them (stored row-major in a C++ array of doubles).
  struct Scope {
    const flat::Function* function = nullptr;
    std::map<std::string, std::string> names;
    std::map<std::string, Shape> shapes;
    std::string returnStatement;  // what `return` does
    std::string* prelude = nullptr;  // statements the current statement needs first (array temporaries)
  };
  std::string cppType(const flat::Variable& v) const;
  std::string identifier(const std::string& name) const;
  std::string inputParameters(const flat::Function& f, Scope& scope) const;
  void define(const flat::Function& f);
  void defineExternal(const flat::Function& f);
  void wrapper(const flat::Function& f, std::size_t arity);
  std::string expression(const ast::Expr& e, const Scope& scope);
  void statements(const std::vector<ast::Statement>& list, const Scope& scope, const std::string& indent, std::string& out);
  void tupleAssignment(const ast::Statement& s, const Scope& scope, const std::string& indent, std::string& out);
  // The external declaration's and the function's annotations: a LibraryDirectory in either
  // replaces the default directory.
  void libraries(const flat::Function& f, std::initializer_list<ast::ModificationPtr> annotations);
  // Arrays (ArrayFunctions.cpp): the core of a function for given input shapes, writing every
  // element of its output through a pointer; the expressions and assignments of array values.
  std::string core(const flat::Function& f, const std::vector<Shape>& inputShapes);
  std::optional<Shape> shapeOf(const ast::Expr& e, const Scope& scope);
  std::vector<std::string> elements(const ast::Expr& e, const Scope& scope);
  std::string element(const ast::Expr& e, const Scope& scope);
  std::string arrayCall(const ast::Expr& e, const Scope& scope);
  void arrayAssignment(const ast::Statement& s, const Scope& scope, const std::string& indent, std::string& out);
  std::string temporary();
  std::string directoryOfUri(const std::string& uri) const;
  void addLinkFlag(const std::string& flag);

  std::map<std::string, const flat::Function*> functions_;
  std::deque<flat::Function> objectFunctions_;  // constructors and destructors under their full names
  std::set<std::string> objectTypes_;  // the ExternalObject classes
  std::set<std::string> destructors_;  // their destructors, the only functions without an output
  std::set<std::string> defined_;                        // function names generated (or being generated)
  std::set<std::pair<std::string, std::size_t>> wrappers_;  // (function, arity) wrappers generated
  std::vector<std::string> declarations_, definitions_;
  std::vector<std::string> linkFlags_;
  std::map<std::string, std::string> cores_;  // core name -> generated (or being generated)
  std::size_t temporaries_ = 0;
  const std::map<std::string, std::string>& packageDirectories_;
};

}  // namespace vmt::codegen
