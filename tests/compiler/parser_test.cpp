// Tests of the lexer (lexer/lexer.l), the grammar (parser/parser.y) and the parse driver: the AST
// shape of every supported construct, spans, every diagnostic the parser emits, error recovery.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>

#include "parser/ParseDriver.h"

namespace vmt {
namespace {

using namespace ast;

// "line:col: CODE message" per diagnostic, one per line.
std::string describe(const DiagnosticSink& sink) {
  std::string out;
  for (const Diagnostic& d : sink.diagnostics()) {
    out += std::to_string(d.span.begin.line) + ':' + std::to_string(d.span.begin.column) + ": " + d.code + ' ' +
           d.message + '\n';
  }
  return out;
}

struct Parsed {
  SourceManager sources;
  DiagnosticSink sink;
  std::optional<StoredDefinition> definition;

  const ClassDef& cls(std::size_t i = 0) const { return *definition->classes.at(i); }
  std::string diagnostics() const { return describe(sink); }
  const Diagnostic& first() const { return sink.diagnostics().at(0); }
};

Parsed parse(const std::string& text) {
  Parsed parsed;
  std::int32_t file = parsed.sources.addFile("test.mo", text);
  parsed.definition = parser::parseFile(parsed.sources, file, parsed.sink);
  return parsed;
}

// Parses `body` as the inside of `model M ... end M;` and expects no diagnostics.
Parsed model(const std::string& body) {
  Parsed parsed = parse("model M\n" + body + "\nend M;\n");
  EXPECT_EQ(parsed.diagnostics(), "") << body;
  return parsed;
}

const char* opName(Op op) {
  switch (op) {
    case Op::Add: return "+";
    case Op::Sub: return "-";
    case Op::Mul: return "*";
    case Op::Div: return "/";
    case Op::Pow: return "^";
    case Op::ElemAdd: return ".+";
    case Op::ElemSub: return ".-";
    case Op::ElemMul: return ".*";
    case Op::ElemDiv: return "./";
    case Op::ElemPow: return ".^";
    case Op::Neg: return "neg";
    case Op::Plus: return "plus";
    case Op::Not: return "not";
    case Op::And: return "and";
    case Op::Or: return "or";
    case Op::Less: return "<";
    case Op::LessEq: return "<=";
    case Op::Greater: return ">";
    case Op::GreaterEq: return ">=";
    case Op::Equal: return "==";
    case Op::NotEqual: return "<>";
    case Op::None: return "?";
  }
  return "?";
}

std::string show(const ExprPtr& e);

std::string showList(const std::vector<ExprPtr>& list) {
  std::string out;
  for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + show(list[i]);
  return out;
}

std::string showPath(const Expr& e) {
  std::string out = e.global ? "." : "";
  for (std::size_t i = 0; i < e.path.size(); ++i) {
    out += (i ? "." : "") + e.path[i].name;
    if (!e.path[i].subscripts.empty()) out += '[' + showList(e.path[i].subscripts) + ']';
  }
  return out;
}

std::string showIterators(const std::vector<ForIterator>& iterators) {
  std::string out;
  for (std::size_t i = 0; i < iterators.size(); ++i) {
    out += (i ? ", " : " for ") + iterators[i].name + " in " + show(iterators[i].range);
  }
  return out;
}

// A compact S-expression of an expression tree.
std::string show(const ExprPtr& e) {
  if (!e) return "_";
  switch (e->kind) {
    case ExprKind::Real: return "real:" + e->text;
    case ExprKind::Integer: return std::to_string(e->intValue);
    case ExprKind::Boolean: return e->boolValue ? "true" : "false";
    case ExprKind::String: return '"' + e->text + '"';
    case ExprKind::Ref: return showPath(*e);
    case ExprKind::Unary: return std::string("(") + opName(e->op) + ' ' + show(e->children[0]) + ')';
    case ExprKind::Binary:
      return std::string("(") + opName(e->op) + ' ' + show(e->children[0]) + ' ' + show(e->children[1]) + ')';
    case ExprKind::Call: {
      std::string out = showPath(*e) + '(' + showList(e->children);
      for (const NamedArg& arg : e->namedArgs) out += (out.back() == '(' ? "" : ", ") + arg.name + '=' + show(arg.value);
      return out + showIterators(e->iterators) + ')';
    }
    case ExprKind::If: return "(if " + showList(e->children) + ')';
    case ExprKind::Array: return '{' + showList(e->children) + showIterators(e->iterators) + '}';
    case ExprKind::Matrix: {
      std::string out = "[";
      for (std::size_t i = 0; i < e->rows.size(); ++i) out += (i ? "; " : "") + showList(e->rows[i]);
      return out + ']';
    }
    case ExprKind::Range: return "(: " + showList(e->children) + ')';
    case ExprKind::Colon: return ":";
    case ExprKind::End: return "end";
    case ExprKind::Tuple: return "(tuple " + showList(e->children) + ')';
  }
  return "?";
}

// Parses one expression; returns its S-expression, or the diagnostics when there are any.
std::string expr(const std::string& text) {
  SourceManager sources;
  DiagnosticSink sink;
  ExprPtr e = parser::parseExpression(sources, sources.addFile("<expr>", text), sink);
  return sink.hasErrors() ? describe(sink) : show(e);
}

// Checks `function(input) == expected` for each pair.
void expectEach(std::string (*function)(const std::string&),
                std::initializer_list<std::pair<const char*, const char*>> cases) {
  for (const auto& [input, expected] : cases) EXPECT_EQ(function(input), expected) << input;
}

std::string spanText(const Span& s) {
  std::ostringstream out;
  out << s.begin.line << ':' << s.begin.column << '-' << s.end.line << ':' << s.end.column;
  return out.str();
}

// ---- lexing ----------------------------------------------------------------------------------

TEST(Lexer, Numbers) {
  expectEach(expr, {
      {"42", "42"},
      {"1.5", "real:1.5"},
      {"1e-3", "real:1e-3"},
      {"1.E3", "real:1.E3"},
      {".5", "real:.5"},
      {"2.", "real:2."},
      {"9223372036854775807", "9223372036854775807"},
      {"9223372036854775808", "real:9223372036854775808"},
  });
}

TEST(Lexer, RealValueIsConverted) {
  Parsed p = model("parameter Real a = 1.25e2;");
  EXPECT_DOUBLE_EQ(p.cls().components[0].modification->binding->realValue, 125.0);
  EXPECT_EQ(p.cls().components[0].modification->binding->kind, ExprKind::Real);
}

TEST(Lexer, Identifiers) {
  expectEach(expr, {
      {"'a b'.c_1 + _x", "(+ 'a b'.c_1 _x)"},
      {"'it\\'s'", "'it\\'s'"},
  });
}

TEST(Lexer, StringsWithEscapes) {
  expectEach(expr, {
      {R"("a\"b\\c\n\td")", "\"a\"b\\c\n\td\""},
      {"\"two\nlines\" + \"x\"", "(+ \"two\nlines\" \"x\")"},
  });
}

TEST(Lexer, CommentsAreSkipped) {
  expectEach(expr, {
      {"1 /* one\n two */ + // rest\n 2", "(+ 1 2)"},
      {"/**/ 3 /* ** / */", "3"},
  });
}

TEST(Lexer, ElementwiseOperators) {
  expectEach(expr, {
      {"a .+ b .- c", "(.- (.+ a b) c)"},
      {"a .* b ./ c", "(./ (.* a b) c)"},
      {"a .^ 2", "(.^ a 2)"},
      {"a == b", "(== a b)"},
      {"a <> b", "(<> a b)"},
      {"a <= b", "(<= a b)"},
      {"a >= b", "(>= a b)"},
  });
}

TEST(Lexer, KeywordsAreReserved) {
  Parsed p = parse("model M\n  Real loop;\nend M;\n");
  EXPECT_EQ(p.diagnostics(), "2:8: P001 syntax error: unexpected 'loop', expected '[', '.' or identifier\n");
}

TEST(Lexer, InitialAndDerAreCalls) {
  expectEach(expr, {
      {"initial()", "initial()"},
      {"initial /* c */ ()", "initial()"},
      {"der(x) + der(y.z)", "(+ der(x) der(y.z))"},
  });
  Parsed p = model("Real x;\ninitial equation\n  x = 1;\nequation\n  when initial() then reinit(x, 2); end when;");
  EXPECT_EQ(p.cls().initialEquations.size(), 1u);
  EXPECT_EQ(show(p.cls().equations[0].branches[0].condition), "initial()");
}

TEST(Lexer, EndInSubscripts) {
  expectEach(expr, {
      {"a[end, end - 1]", "a[end, (- end 1)]"},
      {"a[size(b, 1):end]", "a[(: size(b, 1), end)]"},
  });
}

TEST(Lexer, UnclosedBracketDoesNotSwallowEnd) {
  Parsed p = parse("model M\nequation\n  x = a[1;\n  y = b[end];\nend M;\n");
  EXPECT_EQ(p.diagnostics(), "3:10: P001 syntax error: unexpected ';', expected ',', ']', ':', 'and', 'or', ...\n");
  EXPECT_EQ(p.cls().equations.size(), 1u);
}

TEST(Lexer, NestingIsLimited) {
  Parsed p = parse("model M\n  Real x = " + std::string(1001, '(') + "1" + std::string(1001, ')') + ";\nend M;\n");
  EXPECT_EQ(p.diagnostics(), "2:1012: P003 brackets nested more than 1000 levels deep\n");
  EXPECT_EQ(expr(std::string(1000, '{') + "1" + std::string(1000, '}')).substr(0, 3), "{{{");
}

TEST(Lexer, UnterminatedString) {
  Parsed p = parse("model M\n  parameter String s = \"abc\n");
  EXPECT_EQ(p.diagnostics(), "2:24: P003 unterminated string\n");
  EXPECT_EQ(p.first().help, "close the string with '\"'");
}

TEST(Lexer, UnterminatedComment) {
  Parsed p = parse("model M /* no end\nend M;\n");
  EXPECT_EQ(p.diagnostics(), "1:9: P003 unterminated comment\n");
}

TEST(Lexer, BadCharacters) {
  Parsed p = parse("model M\n  Real x ? ;\n  Real y\x01;\nend M;\n");
  EXPECT_EQ(p.diagnostics(),
            "2:10: P003 unexpected character '?'\n"
            "3:9: P003 unexpected character byte 0x01\n");
  EXPECT_EQ(p.cls().components.size(), 2u);
}

TEST(Lexer, InvalidEscapeAndQuotedIdentifier) {
  Parsed p = parse("model M\n  String s = \"\\q\";\n  Real 'ab\n;\nend M;\n");
  EXPECT_EQ(p.diagnostics(),
            "2:14: P003 invalid escape sequence '\\q' in string\n"
            "3:8: P003 unterminated quoted identifier\n");
}

// ---- spans -----------------------------------------------------------------------------------

TEST(Spans, NodesCoverTheirText) {
  Parsed p = parse("within;\npackage P\n  model M\n    Real x(start = 1), yy;\n  equation\n    x = 2 * yy + 1 \"d\";\n"
                   "  end M;\nend P;\n");
  ASSERT_EQ(p.diagnostics(), "");
  const ClassDef& pkg = p.cls();
  EXPECT_EQ(spanText(pkg.span), "2:9-2:9");
  EXPECT_EQ(pkg.span.file, 0);
  const ClassDef& m = *pkg.classes[0];
  EXPECT_EQ(spanText(m.span), "3:9-3:9");
  EXPECT_EQ(spanText(m.components[0].span), "4:10-4:10");
  EXPECT_EQ(spanText(m.components[1].span), "4:24-4:25");
  const Equation& eq = m.equations[0];
  EXPECT_EQ(spanText(eq.span), "6:5-6:22");
  EXPECT_EQ(spanText(eq.lhs->span), "6:5-6:5");
  EXPECT_EQ(spanText(eq.rhs->span), "6:9-6:18");
  EXPECT_EQ(spanText(eq.rhs->children[0]->span), "6:9-6:14");
  EXPECT_EQ(spanText(m.components[0].modification->span), "4:11-4:21");
}

TEST(Spans, MultiLineTokensAdvanceLines) {
  Parsed p = parse("model M \"multi\nline\" /* c\n c */ Real x;\nend M;");
  ASSERT_EQ(p.diagnostics(), "");
  EXPECT_EQ(p.cls().description, "multi\nline");
  EXPECT_EQ(spanText(p.cls().components[0].span), "3:12-3:12");
}

// ---- classes and elements --------------------------------------------------------------------

TEST(Classes, ComponentClauseSplitsDeclarations) {
  Parsed p = model("parameter Real[2] a = {1, 2}, b[3](each start = 0) \"d\";");
  const auto& c = p.cls().components;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].name, "a");
  EXPECT_EQ(c[1].name, "b");
  for (const ComponentDecl& d : c) {
    EXPECT_EQ(d.prefix.variability, Variability::Parameter);
    EXPECT_EQ(d.typeName.str(), "Real");
    ASSERT_EQ(d.typeDimensions.size(), 1u);
    EXPECT_EQ(show(d.typeDimensions[0]), "2");
  }
  EXPECT_EQ(show(c[0].modification->binding), "{1, 2}");
  EXPECT_EQ(show(c[1].dimensions[0]), "3");
  EXPECT_TRUE(c[1].modification->arguments[0].each);
  EXPECT_EQ(c[1].modification->arguments[0].path.str(), "start");
  EXPECT_EQ(c[1].description, "d");
  EXPECT_EQ(c[0].description, "");
}

TEST(Classes, PrefixesAndConditions) {
  Parsed p = model("flow Real f;\ndiscrete input Integer i;\nconstant output Real k = 1;\nfinal inner outer M2 m if b "
                   "annotation(x = 1);\nReal r := 2;");
  const auto& c = p.cls().components;
  EXPECT_TRUE(c[0].prefix.flow);
  EXPECT_EQ(c[1].prefix.variability, Variability::Discrete);
  EXPECT_EQ(c[1].prefix.causality, Causality::Input);
  EXPECT_EQ(c[2].prefix.variability, Variability::Constant);
  EXPECT_EQ(c[2].prefix.causality, Causality::Output);
  EXPECT_TRUE(c[3].final && c[3].inner && c[3].outer);
  EXPECT_EQ(show(c[3].condition), "b");
  EXPECT_EQ(c[3].annotation->arguments[0].path.str(), "x");
  EXPECT_EQ(show(c[4].modification->binding), "2");
}

TEST(Classes, ModificationsNest) {
  Parsed p = model("R r(a(b = 1, final c) = 3, d.e = \"s\" \"doc\");");
  const Modification& m = *p.cls().components[0].modification;
  ASSERT_EQ(m.arguments.size(), 2u);
  const ElementModification& a = m.arguments[0];
  EXPECT_EQ(show(a.modification->binding), "3");
  EXPECT_EQ(a.modification->arguments[1].path.str(), "c");
  EXPECT_TRUE(a.modification->arguments[1].final);
  EXPECT_EQ(a.modification->arguments[1].modification, nullptr);
  EXPECT_EQ(m.arguments[1].path.str(), "d.e");
  EXPECT_EQ(m.arguments[1].description, "doc");
}

TEST(Classes, VisibilityAndNesting) {
  Parsed p = parse("encapsulated partial package P \"pkg\"\n  import A.B;\n  import D = A.C;\n  import A.*;\n"
                   "  import A.{E, F};\nprotected\n  extends Base(k = 2) annotation(z);\n  Real h;\n"
                   "  model Inner Real q; end Inner;\npublic\n  Real v;\nend P;\n");
  ASSERT_EQ(p.diagnostics(), "");
  const ClassDef& c = p.cls();
  EXPECT_TRUE(c.encapsulated && c.partial);
  EXPECT_EQ(c.restriction, Restriction::Package);
  EXPECT_EQ(c.description, "pkg");
  ASSERT_EQ(c.imports.size(), 4u);
  EXPECT_EQ(c.imports[0].kind, ImportKind::Qualified);
  EXPECT_EQ(c.imports[0].path.str(), "A.B");
  EXPECT_EQ(c.imports[1].kind, ImportKind::Renaming);
  EXPECT_EQ(c.imports[1].alias, "D");
  EXPECT_EQ(c.imports[2].kind, ImportKind::Unqualified);
  EXPECT_EQ(c.imports[2].path.str(), "A");
  EXPECT_EQ(c.imports[3].kind, ImportKind::Multiple);
  EXPECT_EQ(c.imports[3].names, (std::vector<std::string>{"E", "F"}));
  ASSERT_EQ(c.extends.size(), 1u);
  EXPECT_EQ(c.extends[0].visibility, Visibility::Protected);
  EXPECT_EQ(c.extends[0].baseName.str(), "Base");
  EXPECT_EQ(c.extends[0].modification->arguments[0].path.str(), "k");
  EXPECT_EQ(c.extends[0].annotation->arguments[0].path.str(), "z");
  EXPECT_EQ(c.components[0].visibility, Visibility::Protected);
  EXPECT_EQ(c.components[1].visibility, Visibility::Public);
  ASSERT_EQ(c.classes.size(), 1u);
  EXPECT_EQ(c.classes[0]->parent, &c);
  EXPECT_EQ(c.classes[0]->visibility, Visibility::Protected);
  EXPECT_EQ(c.classes[0]->components[0].name, "q");
  EXPECT_EQ(c.parent, nullptr);
}

TEST(Classes, AnnotationsAreMerged) {
  Parsed p = model("annotation(a = 1);\nReal x;\nequation\n  x = 1;\nannotation(b = 2, c);");
  const ClassDef& c = p.cls();
  ASSERT_NE(c.annotation, nullptr);
  ASSERT_EQ(c.annotation->arguments.size(), 3u);
  EXPECT_EQ(c.annotation->arguments[2].path.str(), "c");
  EXPECT_EQ(c.components.size(), 1u);
}

TEST(Classes, RestrictionsAndFlags) {
  Parsed p = parse("within A.B;\nfinal record R end R;\nblock B end B;\nconnector C end C;\nclass K end K;\n"
                   "impure function f end f;\npure function g end g;\ntype T = Real;\n");
  ASSERT_EQ(p.diagnostics(), "");
  EXPECT_EQ(p.definition->within->str(), "A.B");
  EXPECT_EQ(p.definition->file, 0);
  EXPECT_TRUE(p.cls(0).final);
  EXPECT_EQ(p.cls(0).restriction, Restriction::Record);
  EXPECT_EQ(p.cls(1).restriction, Restriction::Block);
  EXPECT_EQ(p.cls(2).restriction, Restriction::Connector);
  EXPECT_EQ(p.cls(3).restriction, Restriction::Class);
  EXPECT_FALSE(p.cls(4).pure);
  EXPECT_TRUE(p.cls(5).pure);
  EXPECT_EQ(p.cls(6).restriction, Restriction::Type);
}

TEST(Classes, EmptyWithin) {
  Parsed p = parse("within;\nmodel M end M;");
  ASSERT_EQ(p.diagnostics(), "");
  ASSERT_TRUE(p.definition->within.has_value());
  EXPECT_TRUE(p.definition->within->parts.empty());
  EXPECT_FALSE(parse("model M end M;").definition->within.has_value());
}

TEST(Classes, ShortClasses) {
  Parsed p = parse("type L = Real(unit = \"m\") \"length\";\nconnector RI = input Real;\ntype V = .Real[3];\n");
  ASSERT_EQ(p.diagnostics(), "");
  const ClassDef& l = p.cls(0);
  EXPECT_EQ(l.form, ClassForm::Short);
  EXPECT_EQ(l.shortBase.str(), "Real");
  EXPECT_EQ(l.description, "length");
  EXPECT_EQ(show(l.shortModification->arguments[0].modification->binding), "\"m\"");
  EXPECT_EQ(p.cls(1).shortPrefix.causality, Causality::Input);
  EXPECT_EQ(p.cls(1).restriction, Restriction::Connector);
  EXPECT_TRUE(p.cls(2).shortBase.global);
  EXPECT_EQ(show(p.cls(2).shortDimensions[0]), "3");
  EXPECT_EQ(p.cls(2).shortModification, nullptr);
}

TEST(Classes, Enumerations) {
  Parsed p = parse("type E = enumeration(a \"first\", b) \"e\";\ntype F = enumeration();\n");
  ASSERT_EQ(p.diagnostics(), "");
  const ClassDef& e = p.cls();
  EXPECT_EQ(e.form, ClassForm::Enumeration);
  ASSERT_EQ(e.literals.size(), 2u);
  EXPECT_EQ(e.literals[0].name, "a");
  EXPECT_EQ(e.literals[0].description, "first");
  EXPECT_EQ(spanText(e.literals[1].span), "1:33-1:33");
  EXPECT_EQ(e.description, "e");
  EXPECT_TRUE(p.cls(1).literals.empty());
}

TEST(Classes, ExternalFunctions) {
  Parsed p = parse("function f\n  input Real x;\n  output Real y;\nexternal \"C\" y = c_f(x, 2) annotation(Library = \"m\");\n"
                   "annotation(Inline = true);\nend f;\n"
                   "function g\n  input Real x;\nexternal \"C\";\nend g;\n"
                   "function h\nexternal;\nend h;\n");
  ASSERT_EQ(p.diagnostics(), "");
  const ExternalDecl& f = *p.cls(0).external;
  EXPECT_EQ(f.language, "C");
  EXPECT_TRUE(f.hasCall);
  EXPECT_EQ(f.functionName, "c_f");
  EXPECT_EQ(show(f.output), "y");
  EXPECT_EQ(showList(f.arguments), "x, 2");
  EXPECT_EQ(f.annotation->arguments[0].path.str(), "Library");
  EXPECT_EQ(p.cls(0).annotation->arguments[0].path.str(), "Inline");
  EXPECT_FALSE(p.cls(1).external->hasCall);
  EXPECT_EQ(p.cls(2).external->language, "C");
  EXPECT_FALSE(p.cls(2).external->hasCall);
}

TEST(Classes, EndNameMustMatch) {
  Parsed p = parse("model A\n  Real x;\nend B;\n");
  EXPECT_EQ(p.diagnostics(), "3:5: P002 class 'A' ends with 'end B'\n");
  EXPECT_EQ(p.first().help, "write 'end A;'");
  EXPECT_EQ(spanText(p.first().span), "3:5-3:5");
}

// ---- equations and statements ----------------------------------------------------------------

TEST(Equations, Kinds) {
  Parsed p = model("equation\n  a = b;\n  connect(p.n, q[2].p);\n  for i in 1:n, j in v loop x[i, j] = 0; end for;\n"
                   "  if c then x = 1; elseif d then x = 2; else x = 3; end if;\n"
                   "  when s then reinit(x, 0); elsewhen t then terminate(\"t\"); end when;\n"
                   "  assert(x > 0, \"m\");\n  (a, , b) = f(x);\n  userFunction(1) \"call\";");
  const auto& eqs = p.cls().equations;
  ASSERT_EQ(eqs.size(), 8u);
  EXPECT_EQ(eqs[0].kind, EquationKind::Simple);
  EXPECT_EQ(eqs[1].kind, EquationKind::Connect);
  EXPECT_EQ(show(eqs[1].lhs) + " " + show(eqs[1].rhs), "p.n q[2].p");
  EXPECT_EQ(eqs[2].kind, EquationKind::For);
  ASSERT_EQ(eqs[2].iterators.size(), 2u);
  EXPECT_EQ(eqs[2].iterators[0].name, "i");
  EXPECT_EQ(show(eqs[2].iterators[0].range), "(: 1, n)");
  EXPECT_EQ(show(eqs[2].iterators[1].range), "v");
  EXPECT_EQ(show(eqs[2].body[0].lhs), "x[i, j]");
  EXPECT_EQ(eqs[3].kind, EquationKind::If);
  ASSERT_EQ(eqs[3].branches.size(), 3u);
  EXPECT_EQ(show(eqs[3].branches[1].condition), "d");
  EXPECT_EQ(eqs[3].branches[2].condition, nullptr);
  EXPECT_EQ(show(eqs[3].branches[2].body[0].rhs), "3");
  EXPECT_EQ(eqs[4].kind, EquationKind::When);
  ASSERT_EQ(eqs[4].branches.size(), 2u);
  EXPECT_EQ(show(eqs[4].branches[0].body[0].call), "reinit(x, 0)");
  EXPECT_EQ(show(eqs[4].branches[1].body[0].call), "terminate(\"t\")");
  EXPECT_EQ(eqs[5].kind, EquationKind::Call);
  EXPECT_EQ(show(eqs[5].call), "assert((> x 0), \"m\")");
  EXPECT_EQ(eqs[6].kind, EquationKind::Simple);
  EXPECT_EQ(show(eqs[6].lhs), "(tuple a, _, b)");
  EXPECT_EQ(eqs[7].kind, EquationKind::Call);
  EXPECT_EQ(eqs[7].description, "call");
}

TEST(Equations, BranchAndEquationSpans) {
  Parsed p = model("equation\n  if c then\n    x = 1;\n  else\n    x = 2;\n  end if;");
  const Equation& eq = p.cls().equations[0];
  EXPECT_EQ(spanText(eq.span), "3:3-7:8");
  EXPECT_EQ(spanText(eq.branches[0].span), "3:3-4:10");
  EXPECT_EQ(spanText(eq.branches[1].span), "5:3-6:10");
}

TEST(Statements, Kinds) {
  Parsed p = model("algorithm\n  x := 1;\n  (a, b) := f(x);\n  print(\"s\");\n  (c) := g();\n  () := h();\n"
                   "  if c then x := 2; elseif d then x := 3; else x := 4; end if;\n"
                   "  for i in 1:3 loop y[i] := i; end for;\n  while x < 10 loop x := x + 1; if x > 5 then break; end if; "
                   "end while;\n  when s then y := 0; elsewhen t then y := 1; end when;\n  return;\n"
                   "initial algorithm\n  z := 0;");
  ASSERT_EQ(p.cls().algorithms.size(), 1u);
  std::vector<Statement> st = p.cls().algorithms[0];
  ASSERT_EQ(st.size(), 10u);
  EXPECT_EQ(st[0].kind, StatementKind::Assign);
  EXPECT_EQ(show(st[0].lhs) + " := " + show(st[0].rhs), "x := 1");
  EXPECT_EQ(st[1].kind, StatementKind::Assign);
  EXPECT_EQ(show(st[1].lhs) + " := " + show(st[1].rhs), "(tuple a, b) := f(x)");
  EXPECT_EQ(st[2].kind, StatementKind::Call);
  EXPECT_EQ(show(st[2].call), "print(\"s\")");
  EXPECT_EQ(show(st[3].lhs) + " := " + show(st[3].rhs), "(tuple c) := g()");
  EXPECT_EQ(show(st[4].lhs) + " := " + show(st[4].rhs), "(tuple _) := h()");
  st.erase(st.begin() + 3, st.begin() + 5);
  EXPECT_EQ(st[3].kind, StatementKind::If);
  EXPECT_EQ(st[3].branches.size(), 3u);
  EXPECT_EQ(st[3].branches[2].condition, nullptr);
  EXPECT_EQ(st[4].kind, StatementKind::For);
  EXPECT_EQ(st[4].iterators[0].name, "i");
  EXPECT_EQ(st[4].body.size(), 1u);
  EXPECT_EQ(st[5].kind, StatementKind::While);
  EXPECT_EQ(show(st[5].branches[0].condition), "(< x 10)");
  EXPECT_EQ(st[5].branches[0].body[1].branches[0].body[0].kind, StatementKind::Break);
  EXPECT_EQ(st[6].kind, StatementKind::When);
  EXPECT_EQ(st[6].branches.size(), 2u);
  EXPECT_EQ(st[7].kind, StatementKind::Return);
  ASSERT_EQ(p.cls().initialAlgorithms.size(), 1u);
  EXPECT_EQ(p.cls().initialAlgorithms[0].size(), 1u);
}

TEST(Statements, SeveralAlgorithmSections) {
  Parsed p = model("algorithm\n  x := 1;\nalgorithm\n  y := 2;\nequation\n  z = 3;\nequation\n  w = 4;");
  EXPECT_EQ(p.cls().algorithms.size(), 2u);
  EXPECT_EQ(p.cls().equations.size(), 2u);
}

// ---- expressions -----------------------------------------------------------------------------

TEST(Expressions, Precedence) {
  expectEach(expr, {
      {"-a^2", "(neg (^ a 2))"},
      {"-a*b + c", "(+ (neg (* a b)) c)"},
      {"+a", "(plus a)"},
      {"1 + 2 * 3 - 4 / 5", "(- (+ 1 (* 2 3)) (/ 4 5))"},
      {"a or b and not c", "(or a (and b (not c)))"},
      {"a + 1 < b or c", "(or (< (+ a 1) b) c)"},
      {"1:2:n", "(: 1, 2, n)"},
      {"a:b + 1", "(: a, (+ b 1))"},
      {"if a then 1 elseif b then 2 else 3 + 4", "(if a, 1, b, 2, (+ 3 4))"},
      {"(a + b) * c", "(* (+ a b) c)"},
      {"2 ^ (-1)", "(^ 2 (neg 1))"},
  });
}

TEST(Expressions, InvalidOperatorChains) {
  EXPECT_EQ(expr("a - -b"),
            "1:5: P001 syntax error: unexpected '-', expected '(', '[', '{', '.', identifier, ...\n");
  EXPECT_EQ(expr("a ^ b ^ c"),
            "1:7: P001 syntax error: unexpected '^', expected end of file, '(', '[', '.', ':', ...\n");
  EXPECT_EQ(expr("a < b < c"),
            "1:7: P001 syntax error: unexpected '<', expected end of file, '(', '[', '.', ':', ...\n");
}

TEST(Expressions, ReferencesAndCalls) {
  expectEach(expr, {
      {"a.b[1, :].c", "a.b[1, :].c"},
      {".A.b", ".A.b"},
      {"f(x, n = 2)", "f(x, n=2)"},
      {"f(n = 2, m = g())", "f(n=2, m=g())"},
      {"sum(x[i] for i in 1:n)", "sum(x[i] for i in (: 1, n))"},
      {"Modelica.Math.sin(x)", "Modelica.Math.sin(x)"},
      {"true and false", "(and true false)"},
  });
}

TEST(Expressions, ArraysAndMatrices) {
  expectEach(expr, {
      {"{a, b}", "{a, b}"},
      {"{i * 2 for i in 1:3, j in v}", "{(* i 2) for i in (: 1, 3), j in v}"},
      {"[a, b; c, d]", "[a, b; c, d]"},
      {"[1; 2]", "[1; 2]"},
  });
}

TEST(Expressions, TupleOnlyOnTheLeft) {
  EXPECT_EQ(expr("(a, b)"), "1:3: P001 syntax error: unexpected ',', expected ')', '(', '[', '.', ':', ...\n");
  Parsed p = parse("model M\nequation\n  x = (a, b);\nend M;\n");
  EXPECT_EQ(p.diagnostics(), "3:9: P001 syntax error: unexpected ',', expected ')', '(', '[', '.', ':', ...\n");
}

TEST(Expressions, Spans) {
  SourceManager sources;
  DiagnosticSink sink;
  ExprPtr e = parser::parseExpression(sources, sources.addFile("<expr>", "-x^2 + f(y)"), sink);
  EXPECT_EQ(spanText(e->span), "1:1-1:11");
  EXPECT_EQ(spanText(e->children[0]->span), "1:1-1:4");
  EXPECT_EQ(spanText(e->children[1]->span), "1:8-1:11");
}

TEST(Expressions, ParseExpressionRejectsTrailingText) {
  expectEach(expr, {
      {"1 2", "1:3: P001 syntax error: unexpected integer, expected end of file, ':', 'and', 'or', '+', ...\n"},
      {"", "1:1: P001 syntax error: unexpected end of file, expected '(', '[', '{', '.', identifier, ...\n"},
  });
}

// ---- unsupported constructs ------------------------------------------------------------------

std::string unsupported(const std::string& text) { return parse(text).diagnostics(); }

TEST(Unsupported, ReportedAtTheirLocation) {
  EXPECT_EQ(unsupported("model M\n  redeclare Real x;\nend M;"), "2:3: U001 not supported: redeclare\n");
  EXPECT_EQ(unsupported("model M\n  replaceable model K = L constrainedby L;\nend M;"),
            "2:3: U001 not supported: replaceable\n2:27: U001 not supported: constrainedby\n");
  EXPECT_EQ(unsupported("model M\n  M2 m(redeclare Real x = 1, replaceable Real y);\nend M;"),
            "2:8: U001 not supported: redeclare\n2:30: U001 not supported: replaceable\n");
  expectEach(unsupported, {
      {"connector C\n  stream Real h;\nend C;", "2:3: U001 not supported: stream\n"},
      {"expandable connector C\nend C;", "1:1: U001 not supported: expandable connector\n"},
      {"operator record C\nend C;", "1:1: U001 not supported: operator record\n"},
      {"operator function C\nend C;", "1:1: U001 not supported: operator function\n"},
      {"operator C\nend C;", "1:1: U001 not supported: operator\n"},
      {"model extends M(x = 1)\nend M;", "1:7: U001 not supported: class extends\n"},
      {"type D = der(f, x);", "1:10: U001 not supported: der(...) short class definition\n"},
      {"type E = enumeration(:);", "1:10: U001 not supported: enumeration(:)\n"},
  });
  EXPECT_EQ(unsupported("model M\nequation\n  for i loop x[i] = 0; end for;\nend M;"),
            "3:7: U001 not supported: implicit iteration range\n");
  EXPECT_EQ(unsupported("model M\n  Real x = f(function g(a = 1));\nend M;"),
            "2:14: U001 not supported: function partial application\n");
  EXPECT_EQ(unsupported("model M\n  Real x = pure(f(1));\nend M;"), "2:12: U001 not supported: pure(...)\n");
  EXPECT_EQ(unsupported("model M\nalgorithm\n  x := 1 annotation(a);\nend M;"),
            "3:10: U001 not supported: annotations on statements\n");
  EXPECT_EQ(unsupported("model M\n  inner model K end K;\nend M;"), "2:9: U001 not supported: inner/outer classes\n");
  EXPECT_EQ(unsupported("model M\n  Real x(start = break);\nend M;"),
            "2:18: U001 not supported: break in modifications\n");
  EXPECT_EQ(unsupported("model M\n  extends B(break x, break connect(a, b));\nend M;"),
            "2:13: U001 not supported: break in extends modifications\n"
            "2:22: U001 not supported: break in extends modifications\n");
  EXPECT_EQ(unsupported("model M\n  Real x = (y)[1];\nend M;"),
            "2:15: U001 not supported: subscripts on a parenthesized expression\n");
}

TEST(Unsupported, ParsingContinuesAfterwards) {
  Parsed p = parse("model M\n  redeclare Real x;\n  Real y;\nequation\n  y = 1;\nend M;");
  EXPECT_EQ(p.sink.errorCount(), 1u);
  EXPECT_EQ(p.cls().components.size(), 2u);
  EXPECT_EQ(p.cls().equations.size(), 1u);
}

// ---- syntax errors and recovery --------------------------------------------------------------

// One error each: the exact message and the help line.
TEST(SyntaxErrors, MessagesAndHelp) {
  struct Case {
    const char* text;
    const char* diagnostics;
    const char* help;
  };
  const Case cases[] = {
      {"model M\n  Real x\nequation\n  x = 1;\nend M;\n",
       "3:1: P001 syntax error: unexpected 'equation', expected ';', '=', ':=', ',', '(', ...\n",
       "add ';' at the end of line 2"},
      {"model M\n  Real x;\nequation\n  x := 1;\nend M;\n",
       "4:5: P001 syntax error: unexpected ':=', expected '=', '(', '[', '.', ':', ...\n",
       "use '=' in equation sections"},
      {"model M\nalgorithm\n  x = 1;\nend M;\n",
       "3:5: P001 syntax error: unexpected '=', expected ':=', '(', '[' or '.'\n",
       "use ':=' in algorithm sections"},
      {"model M\n  Real x y;\nend M;\n",
       "2:10: P001 syntax error: unexpected identifier 'y', expected ';', '=', ':=', ',', '(', ...\n",
       ""},
  };
  for (const Case& c : cases) {
    Parsed p = parse(c.text);
    EXPECT_EQ(p.diagnostics(), c.diagnostics) << c.text;
    EXPECT_EQ(p.first().help, c.help) << c.text;
  }
}

TEST(SyntaxErrors, MissingSemicolonOnTheSameLine) {
  Parsed p = parse("model M\nequation\n  x = 1 end M;\n");
  // The ';' is re-inserted, so `end M;` still closes the class: one error, not a cascade.
  EXPECT_EQ(p.diagnostics(),
            "3:9: P001 syntax error: unexpected 'end', expected ';', ':', string, 'and', 'annotation', ...\n");
  EXPECT_EQ(p.first().help, "add ';' before 'end'");
  ASSERT_TRUE(p.definition.has_value());
  EXPECT_EQ(p.cls().name, "M");
}

TEST(SyntaxErrors, MissingSemicolonKeepsTheNextElement) {
  Parsed p = parse("model M\n  Real x\n  Real y;\nequation\n  y = 1\nend M;\n");
  EXPECT_EQ(p.sink.errorCount(), 2u) << p.diagnostics();
  ASSERT_TRUE(p.definition.has_value());
  ASSERT_EQ(p.cls().components.size(), 1u);
  EXPECT_EQ(p.cls().components[0].name, "y");
}

TEST(SyntaxErrors, UnexpectedEndOfFile) {
  Parsed p = parse("model M\n  Real x;\n");
  EXPECT_EQ(p.diagnostics(), "3:1: P001 syntax error: unexpected end of file, expected '.', identifier, 'algorithm', "
                             "'annotation', 'block', ...\n");
  EXPECT_FALSE(p.definition.has_value());
}

TEST(SyntaxErrors, RecoveryReportsSeveralErrors) {
  Parsed p = parse("model M\n  Real x = ;\n  Real y;\n  Real z z;\nequation\n  x = ;\n  y = 2;\n"
                   "  if x then z = ; end if;\nalgorithm\n  x := := 1;\nend M;\nmodel N\n  Real a b;\nend N;\n");
  EXPECT_EQ(p.sink.errorCount(), 6u) << p.diagnostics();
  std::string lines;
  for (const Diagnostic& d : p.sink.diagnostics()) lines += std::to_string(d.span.begin.line) + ' ';
  EXPECT_EQ(lines, "2 4 6 8 10 13 ");
  ASSERT_TRUE(p.definition.has_value());
  ASSERT_EQ(p.definition->classes.size(), 2u);
  EXPECT_EQ(p.cls().components.size(), 1u);  // y
  EXPECT_EQ(p.cls().equations.size(), 2u);   // y = 2 and the if
}

TEST(SyntaxErrors, CappedAtFifty) {
  std::string text = "model M\n";
  for (int i = 0; i < 80; ++i) text += "  Real = ;\n";
  text += "end M;\n";
  Parsed p = parse(text);
  EXPECT_EQ(p.sink.errorCount(), 51u);
  EXPECT_EQ(p.sink.diagnostics().back().message, "too many syntax errors, giving up on this file");
}

// ---- performance -----------------------------------------------------------------------------

// A guard against accidental quadratic behaviour; the 10^5-line benchmark runs in release builds.
TEST(Performance, TenThousandLines) {
  std::string text = "model Big\n";
  for (int i = 0; i < 5000; ++i) text += "  Real x" + std::to_string(i) + "(start = 1) \"d\";\n";
  text += "equation\n";
  for (int i = 0; i < 5000; ++i) {
    text += "  der(x" + std::to_string(i) + ") = -0.5 * x" + std::to_string(i) + " + sin(time) ^ 2;\n";
  }
  text += "end Big;\n";
  auto start = std::chrono::steady_clock::now();
  Parsed p = parse(text);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(p.diagnostics(), "");
  EXPECT_EQ(p.cls().equations.size(), 5000u);
  EXPECT_LT(seconds, 10.0);  // about 2 s in the sanitized Debug build
}

}  // namespace
}  // namespace vmt
