// The abstract syntax tree of the Modelica subset, as the parser builds it.
//
// The tree mirrors the grammar of MLS 3.6 appendix A, minus what VMT does not support (the parser
// rejects those constructs with a U001 diagnostic instead of building nodes for them). Every node
// carries the Span of its source text so that later phases can point into the user's file.
//
// Expressions are immutable and shared (ExprPtr = shared_ptr<const Expr>): instantiation substitutes
// loop indices and splits array modifications by building new nodes around unchanged subtrees, and
// the flat model reuses the same node type with every component reference fully qualified.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "diagnostics/Diagnostics.h"

namespace vmt::ast {

struct Expr;
using ExprPtr = std::shared_ptr<const Expr>;

// A dotted name such as Modelica.SIunits.Length; global = written with a leading dot.
struct Name {
  std::vector<std::string> parts;
  bool global = false;
  Span span;
  std::string str() const;
};

// One part of a component reference: name plus optional subscripts, a[1, :].
struct RefPart {
  std::string name;
  std::vector<ExprPtr> subscripts;
};

enum class ExprKind {
  Real,        // realValue (text keeps the literal as written)
  Integer,     // intValue
  Boolean,     // boolValue
  String,      // text (unescaped)
  Ref,         // path (component reference), global
  Unary,       // op, children[0]
  Binary,      // op, children[0], children[1]
  Call,        // path = function name, children = positional args, namedArgs; iterators for f(e for i in r)
  If,          // children = cond1, then1, cond2, then2, ..., else
  Array,       // children = elements {a, b, c}; iterators for {e for i in r} (children[0] = e)
  Matrix,      // rows = [a, b; c, d]
  Range,       // children = start, stop  or  start, step, stop
  Colon,       // ':' as a subscript
  End,         // 'end' inside a subscript
  Tuple,       // (a, , b) on the left of a multi-output call; empty slots are nullptr
};

enum class Op {
  None,
  Add, Sub, Mul, Div, Pow,                      // + - * / ^
  ElemAdd, ElemSub, ElemMul, ElemDiv, ElemPow,  // .+ .- .* ./ .^
  Neg, Plus,                                    // unary - and +
  Not, And, Or,
  Less, LessEq, Greater, GreaterEq, Equal, NotEqual,
};

struct NamedArg {
  std::string name;
  ExprPtr value;
  Span span;
};

struct ForIterator {
  std::string name;
  ExprPtr range;  // never null: implicit ranges (for i loop) are rejected by the parser
  Span span;
};

struct Expr {
  ExprKind kind = ExprKind::Integer;
  Span span;
  Op op = Op::None;
  double realValue = 0;
  long long intValue = 0;
  bool boolValue = false;
  bool global = false;
  std::string text;
  std::vector<RefPart> path;
  std::vector<ExprPtr> children;
  std::vector<NamedArg> namedArgs;
  std::vector<ForIterator> iterators;
  std::vector<std::vector<ExprPtr>> rows;
};

// Expressions the compiler writes: an Integer literal, and a reference to the flat variable
// `name` (one path part) with subscripts.
ExprPtr integerLiteral(long long value, const Span& span);
ExprPtr flatRef(const std::string& name, std::vector<ExprPtr> subscripts, const Span& span);

// ---- modifications ---------------------------------------------------------------------------

struct Modification;

// One argument of a class modification: [each] [final] a.b.c [modification] ["description"].
struct ElementModification {
  bool each = false;
  bool final = false;
  Name path;
  std::shared_ptr<const Modification> modification;  // may be null: a(b) with just a name
  std::string description;
  Span span;
};

// (arguments) = binding, or := binding (only in annotations of functions / defaults).
struct Modification {
  std::vector<ElementModification> arguments;
  ExprPtr binding;  // null if no '= expr'
  Span span;
};

using ModificationPtr = std::shared_ptr<const Modification>;

// ---- equations and statements ----------------------------------------------------------------

struct Equation;
struct Statement;

enum class EquationKind {
  Simple,   // lhs = rhs
  Connect,  // connect(lhs, rhs): lhs, rhs are Ref expressions
  For,      // for iterators loop body end for
  If,       // branches: condition + body; the else branch has a null condition
  When,     // branches: condition + body (elsewhen = further branches)
  Call,     // a call used as an equation: assert(...), terminate(...), reinit(...), f(...)
};

struct Equation {
  EquationKind kind = EquationKind::Simple;
  Span span;
  ExprPtr lhs;
  ExprPtr rhs;
  ExprPtr call;
  std::vector<ForIterator> iterators;
  std::vector<Equation> body;
  struct Branch {
    ExprPtr condition;  // null for else
    std::vector<Equation> body;
    Span span;
  };
  std::vector<Branch> branches;
  std::string description;
  ModificationPtr annotation;
};

enum class StatementKind {
  Assign,  // lhs := rhs; lhs may be a Tuple for (a, b) := f(x)
  Call,    // call expression as a statement
  If,
  For,
  While,   // branches[0] = condition + body
  When,
  Return,
  Break,
};

struct Statement {
  StatementKind kind = StatementKind::Assign;
  Span span;
  ExprPtr lhs;
  ExprPtr rhs;
  ExprPtr call;
  std::vector<ForIterator> iterators;
  std::vector<Statement> body;
  struct Branch {
    ExprPtr condition;  // null for else
    std::vector<Statement> body;
    Span span;
  };
  std::vector<Branch> branches;
  std::string description;
};

// ---- elements --------------------------------------------------------------------------------

enum class Visibility { Public, Protected };
enum class Variability { Continuous, Discrete, Parameter, Constant };
enum class Causality { None, Input, Output };

// The prefixes shared by the component declarations of one component clause.
struct TypePrefix {
  bool flow = false;
  Variability variability = Variability::Continuous;
  Causality causality = Causality::None;
};

struct ClassDef;
using ClassDefPtr = std::shared_ptr<ClassDef>;

struct ComponentDecl {
  std::string name;
  Span span;                       // the declared name
  Visibility visibility = Visibility::Public;
  TypePrefix prefix;
  bool final = false;
  bool inner = false;
  bool outer = false;
  Name typeName;
  std::vector<ExprPtr> typeDimensions;  // Real[3] x: dimensions written on the type
  std::vector<ExprPtr> dimensions;      // Real x[3]: dimensions written on the name
  ModificationPtr modification;         // may be null
  ExprPtr condition;                    // if cond, may be null
  std::string description;
  ModificationPtr annotation;
};

struct ExtendsClause {
  Name baseName;
  Span span;
  Visibility visibility = Visibility::Public;
  ModificationPtr modification;  // class modification only (no binding), may be null
  ModificationPtr annotation;
};

enum class ImportKind {
  Qualified,     // import A.B.C;      -> C
  Renaming,      // import D = A.B.C;  -> D
  Unqualified,   // import A.B.*;
  Multiple,      // import A.B.{C, D};
};

struct ImportClause {
  ImportKind kind = ImportKind::Qualified;
  Name path;                       // A.B.C, or A.B for Unqualified/Multiple
  std::string alias;               // Renaming: D
  std::vector<std::string> names;  // Multiple: C, D
  Span span;
  Visibility visibility = Visibility::Public;
};

// ---- classes ---------------------------------------------------------------------------------

enum class Restriction {
  Class, Model, Record, Block, Connector, Type, Package, Function,
};

enum class ClassForm {
  Long,         // class A ... end A;
  Short,        // class A = B[dims](mods) "description";
  Enumeration,  // type E = enumeration(a, b "d");
};

struct EnumerationLiteral {
  std::string name;
  std::string description;
  Span span;
};

struct ExternalDecl {
  std::string language;             // "C" (default when omitted)
  ExprPtr output;                   // optional ... = ; a Ref
  std::string functionName;         // empty when the call is omitted (default external call)
  std::vector<ExprPtr> arguments;
  bool hasCall = false;
  ModificationPtr annotation;
  Span span;
};

struct ClassDef {
  std::string name;
  Span span;  // the class name at its declaration
  Restriction restriction = Restriction::Class;
  ClassForm form = ClassForm::Long;
  bool partial = false;
  bool encapsulated = false;
  bool final = false;
  bool pure = true;  // functions: false when declared impure
  Visibility visibility = Visibility::Public;  // inside the enclosing class
  std::string description;

  // Long form. Elements keep their declaration order across public/protected sections.
  std::vector<ClassDefPtr> classes;
  std::vector<ComponentDecl> components;
  std::vector<ExtendsClause> extends;
  std::vector<ImportClause> imports;
  std::vector<Equation> equations;
  std::vector<Equation> initialEquations;
  std::vector<std::vector<Statement>> algorithms;         // one entry per algorithm section
  std::vector<std::vector<Statement>> initialAlgorithms;
  // Where each section's `algorithm` (`initial algorithm`) keyword is, parallel to the lists above:
  // diagnostics about a whole section point there.
  std::vector<Span> algorithmKeywords;
  std::vector<Span> initialAlgorithmKeywords;
  std::optional<ExternalDecl> external;
  ModificationPtr annotation;  // class annotation (all annotation clauses merged), may be null

  // Short form: type A = input Real[3](unit = "m").
  TypePrefix shortPrefix;
  Name shortBase;
  std::vector<ExprPtr> shortDimensions;
  ModificationPtr shortModification;

  // Enumeration form.
  std::vector<EnumerationLiteral> literals;

  // Lexically enclosing class; null for a top-level class (set by the parser).
  ClassDef* parent = nullptr;

  Span extent;  // the whole definition, from its prefixes to its end name
  // Constructs outside the subset written in this class (not in its nested classes) of a library
  // file: reported when the class is used, so that the rest of the library stays usable.
  std::vector<Diagnostic> deferredUnsupported;
};

// One parsed file: [within A.B;] followed by class definitions.
struct StoredDefinition {
  std::optional<Name> within;
  std::vector<ClassDefPtr> classes;
  std::int32_t file = -1;
};

const char* restrictionName(Restriction restriction);

}  // namespace vmt::ast
