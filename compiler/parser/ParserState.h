// Private to the parser: the state the scanner (lexer.l), the grammar (parser.y) and the driver
// (ParseDriver.cpp) share, the small values the grammar passes between its rules, and the node
// builders the grammar actions call. Nothing outside compiler/parser and compiler/lexer includes it.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ast/Ast.h"

namespace vmt::parser {

// A component reference or function name as written: a.b[1].c, global with a leading dot.
struct RefPath {
  std::vector<ast::RefPart> parts;
  bool global = false;
};

// The arguments between the parentheses of a call: f(1, x, n = 2) or f(e for i in r).
struct CallArgs {
  std::vector<ast::ExprPtr> positional;
  std::vector<ast::NamedArg> named;
  std::vector<ast::ForIterator> iterators;
};

// string-comment [annotation-clause]
struct Comment {
  std::string description;
  ast::ModificationPtr annotation;
};

// [redeclare] [final] [inner] [outer] [replaceable] of one element (redeclare and replaceable are
// reported as unsupported where they are parsed).
struct ElementPrefix {
  bool final = false;
  bool inner = false;
  bool outer = false;
};

struct ClassPrefixes {
  ast::Restriction restriction = ast::Restriction::Class;
  bool partial = false;
  bool pure = true;
};

// A long class body under construction: the class and the visibility of the current section.
struct ClassBody {
  ast::ClassDefPtr cls;
  ast::Visibility visibility = ast::Visibility::Public;
};

// The extent of a grammar symbol: `a` and `b` joined, skipping the invalid spans of empty rules.
// Inline: YYLLOC_DEFAULT calls it for every symbol of every reduction.
inline Span joinSpans(const Span& a, const Span& b) {
  if (!b.valid()) return a;
  if (!a.valid()) return b;
  return {a.file, a.begin, b.end};
}

struct ParserState {
  ParserState(const SourceManager& sources, std::int32_t fileId, DiagnosticSink& sink, bool expressionMode);

  DiagnosticSink& sink;
  std::int32_t file;
  std::string_view text;
  bool expressionMode;

  // Scanner position: the next byte to read, and the span of the token just matched.
  std::size_t offset = 0;
  SourceLocation position{1, 1};
  Span token;
  Span lookahead;      // the last token handed to the parser
  Span previousToken;  // the one before it, for "missing ';'" hints
  int squareDepth = 0;   // open '[': 'end' inside is the End expression
  int nestingDepth = 0;  // open '(', '[' and '{'
  bool startSent = false;
  void* scanner = nullptr;
  // Tokens to hand out before scanning on: error recovery re-inserts a missing ';' and the token
  // after it. A std::vector<Parser::symbol_type> owned by ParseDriver.cpp (this header is included
  // by parser.tab.hpp, so it cannot name the token type).
  std::shared_ptr<void> replay;
  Span lastReplayed;  // the token re-inserted last, so that one token is never re-inserted twice

  int syntaxErrors = 0;
  bool stopped = false;  // too many errors or an unterminated token: no more tokens, no more errors

  ast::StoredDefinition definition;
  ast::ExprPtr expression;

  // Moves the position over a matched lexeme and makes it the current token.
  void advance(const char* lexeme, std::size_t length);
  // The first byte after the current token that is neither white space nor part of a comment.
  char nextSignificantChar() const;
  // Whether the `end` just read is the End expression of a subscript (see lexer.l).
  bool endIsSubscript();
  // Track bracket nesting; openBracket reports and stops the scan beyond kMaxNesting levels.
  bool openBracket(bool square);
  void closeBracket(bool square);
  void lexError(const Span& span, std::string message, std::string help = {});
  // Unescapes the body of a string literal (without its quotes), reporting invalid escapes.
  std::string unescape(std::string_view body, const Span& span);
};

// The scanner generated from lexer.l.
void openScanner(ParserState& state);
void closeScanner(ParserState& state);

// ---- node builders used by the grammar actions ---------------------------------------------

ast::ExprPtr integerLiteral(long long value, const Span& span);
ast::ExprPtr realLiteral(std::string text, const Span& span);
ast::ExprPtr stringLiteral(std::string text, const Span& span);
ast::ExprPtr booleanLiteral(bool value, const Span& span);
ast::ExprPtr leaf(ast::ExprKind kind, const Span& span);  // Colon, End
ast::ExprPtr unary(ast::Op op, ast::ExprPtr operand, const Span& span);
ast::ExprPtr binary(ast::Op op, ast::ExprPtr left, ast::ExprPtr right, const Span& span);
ast::ExprPtr reference(RefPath path, const Span& span);
ast::ExprPtr call(RefPath function, CallArgs args, const Span& span);
ast::ExprPtr builtinCall(const char* name, CallArgs args, const Span& span);
// children = cond1, then1, ..., else; Range, Array, Tuple take their children as given.
ast::ExprPtr withChildren(ast::ExprKind kind, std::vector<ast::ExprPtr> children, const Span& span);
ast::ExprPtr comprehension(ast::ExprPtr element, std::vector<ast::ForIterator> iterators, const Span& span);
ast::ExprPtr matrix(std::vector<std::vector<ast::ExprPtr>> rows, const Span& span);

RefPath singlePart(std::string name, std::vector<ast::ExprPtr> subscripts);
ast::Name singleName(std::string part, const Span& span);

ast::ModificationPtr modification(std::vector<ast::ElementModification> arguments, ast::ExprPtr binding,
                                  const Span& span);

ast::Equation equation(ast::EquationKind kind, const Span& span, Comment comment);
ast::Statement statement(ast::StatementKind kind, ParserState& state, const Span& span, Comment comment);

// Fills the prefix, type and type dimensions of each declaration of one component clause.
std::vector<ast::ComponentDecl> componentClause(ast::TypePrefix prefix, ast::Name typeName,
                                                std::vector<ast::ExprPtr> typeDimensions,
                                                std::vector<ast::ComponentDecl> declarations);

ClassBody newClassBody();
void addComponents(ClassBody& body, const ElementPrefix& prefix, std::vector<ast::ComponentDecl> components);
void addClass(ParserState& state, ClassBody& body, const ElementPrefix& prefix, ast::ClassDefPtr cls,
              const Span& span);
void addExtends(ClassBody& body, ast::ExtendsClause clause);
void addImport(ClassBody& body, ast::ImportClause clause);
void mergeAnnotation(ast::ClassDef& cls, const ast::ModificationPtr& annotation);
void addEquations(ClassBody& body, bool initial, std::vector<ast::Equation> equations);
void addAlgorithm(ClassBody& body, bool initial, std::vector<ast::Statement> statements, const Span& keyword);
// Names the class of a long body and checks `end Name;` (P002).
ast::ClassDefPtr longClass(ParserState& state, std::string name, const Span& nameSpan, std::string description,
                           ClassBody body, const std::string& endName, const Span& endSpan);
ast::ClassDefPtr newClass(std::string name, const Span& span, ast::ClassForm form);
void applyPrefixes(ast::ClassDef& cls, const ClassPrefixes& prefixes, bool encapsulated);

}  // namespace vmt::parser
