// The parser driver: runs the scanner (lexer/lexer.l) and the grammar (parser/parser.y) over one
// source text and owns everything they share.
//
// The grammar actions call the node builders below, so the rules stay one line of intent each;
// the checks that span several rules (the name after `end`, merging class annotations, keeping the
// visibility of a section) are made here. Syntax errors are worded here too (parse.error custom):
// bison's error context gives the unexpected token and, thanks to LAC, exactly the tokens that
// could follow; a few well-known mistakes get a help line. After kMaxSyntaxErrors errors the
// scanner is told to stop.
#include "parser/ParseDriver.h"

#include <cctype>
#include <cstdlib>

#include "parser.tab.hpp"

// The scanner proper, generated from lexer.l (YY_DECL).
vmt::parser::Parser::symbol_type vmtScan(void* scanner);

namespace vmt::parser {

namespace {

constexpr int kMaxSyntaxErrors = 50;
constexpr int kMaxExpectedShown = 5;
// Deeper nesting is surely not a hand-written model, and later phases walk expressions recursively.
constexpr int kMaxNesting = 1000;

std::shared_ptr<ast::Expr> node(ast::ExprKind kind, const Span& span) {
  auto expr = std::make_shared<ast::Expr>();
  expr->kind = kind;
  expr->span = span;
  return expr;
}

bool isKeyword(Parser::symbol_kind_type kind) {
  return kind >= Parser::symbol_kind::S_ALGORITHM && kind <= Parser::symbol_kind::S_WITHIN;
}

}  // namespace

ParserState::ParserState(const SourceManager& sources, std::int32_t fileId, DiagnosticSink& diagnostics,
                         bool expression)
    : sink(diagnostics), file(fileId), text(sources.file(fileId).text), expressionMode(expression) {}

void ParserState::advance(const char* lexeme, std::size_t length) {
  token.file = file;
  token.begin = position;
  for (std::size_t i = 0; i < length; ++i) {
    token.end = position;
    if (lexeme[i] == '\n') {
      ++position.line;
      position.column = 1;
    } else {
      ++position.column;
    }
  }
  offset += length;
}

// The offset of the first byte at or after `i` that is neither white space nor part of a comment.
static std::size_t skipBlanks(std::string_view text, std::size_t i) {
  while (i < text.size()) {
    char c = text[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
      ++i;
    } else if (text.compare(i, 2, "//") == 0) {
      i = text.find('\n', i);
    } else if (text.compare(i, 2, "/*") == 0) {
      i = text.find("*/", i + 2);
      if (i != std::string_view::npos) i += 2;
    } else {
      return i;
    }
  }
  return text.size();
}

char ParserState::nextSignificantChar() const {
  std::size_t i = skipBlanks(text, offset);
  return i < text.size() ? text[i] : '\0';
}

// Inside '[...]' `end` is the End expression, unless what follows can only end a block (`end;`,
// `end Name;`, `end if`, `end when`, `end while`): then a '[' was left open by a syntax error, and
// forgetting it keeps one mistake from turning every later `end` into an expression.
bool ParserState::endIsSubscript() {
  if (squareDepth == 0) return false;
  std::size_t i = skipBlanks(text, offset);
  std::size_t stop = i;
  while (stop < text.size() && (std::isalnum(static_cast<unsigned char>(text[stop])) || text[stop] == '_')) ++stop;
  std::string_view word = text.substr(i, stop - i);
  bool blockEnd = (i < text.size() && (text[i] == ';' || text[i] == '\'')) ||
                  (!word.empty() && !std::isdigit(static_cast<unsigned char>(word[0])) && word != "then" &&
                   word != "else" && word != "elseif" && word != "and" && word != "or" && word != "for");
  if (!blockEnd) return true;
  squareDepth = 0;
  nestingDepth = 0;
  return false;
}

bool ParserState::openBracket(bool square) {
  if (++nestingDepth > kMaxNesting) {
    lexError(token, "brackets nested more than " + std::to_string(kMaxNesting) + " levels deep",
             "split the expression with intermediate variables");
    stopped = true;
    return false;
  }
  if (square) ++squareDepth;
  return true;
}

void ParserState::closeBracket(bool square) {
  if (nestingDepth > 0) --nestingDepth;
  if (square && squareDepth > 0) --squareDepth;
}

void ParserState::lexError(const Span& span, std::string message, std::string help) {
  sink.error("P003", span, std::move(message), std::move(help));
}

std::string ParserState::unescape(std::string_view body, const Span& span) {
  std::string out;
  out.reserve(body.size());
  for (std::size_t i = 0; i < body.size(); ++i) {
    if (body[i] != '\\') {
      out += body[i];
      continue;
    }
    char escaped = body[++i];  // the lexer guarantees a character after every backslash
    switch (escaped) {
      case '\'': case '"': case '?': case '\\': out += escaped; break;
      case 'a': out += '\a'; break;
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case 't': out += '\t'; break;
      case 'v': out += '\v'; break;
      default:
        lexError(span, std::string("invalid escape sequence '\\") + escaped + "' in string",
                 "valid escapes are \\' \\\" \\? \\\\ \\a \\b \\f \\n \\r \\t \\v");
        out += escaped;
    }
  }
  return out;
}

// ---- expressions -----------------------------------------------------------------------------

ast::ExprPtr integerLiteral(long long value, const Span& span) {
  auto expr = node(ast::ExprKind::Integer, span);
  expr->intValue = value;
  return expr;
}

ast::ExprPtr realLiteral(std::string text, const Span& span) {
  auto expr = node(ast::ExprKind::Real, span);
  expr->realValue = std::strtod(text.c_str(), nullptr);
  expr->text = std::move(text);
  return expr;
}

ast::ExprPtr stringLiteral(std::string text, const Span& span) {
  auto expr = node(ast::ExprKind::String, span);
  expr->text = std::move(text);
  return expr;
}

ast::ExprPtr booleanLiteral(bool value, const Span& span) {
  auto expr = node(ast::ExprKind::Boolean, span);
  expr->boolValue = value;
  return expr;
}

ast::ExprPtr leaf(ast::ExprKind kind, const Span& span) { return node(kind, span); }

ast::ExprPtr unary(ast::Op op, ast::ExprPtr operand, const Span& span) {
  auto expr = node(ast::ExprKind::Unary, span);
  expr->op = op;
  expr->children.push_back(std::move(operand));
  return expr;
}

ast::ExprPtr binary(ast::Op op, ast::ExprPtr left, ast::ExprPtr right, const Span& span) {
  auto expr = node(ast::ExprKind::Binary, span);
  expr->op = op;
  expr->children.reserve(2);
  expr->children.push_back(std::move(left));
  expr->children.push_back(std::move(right));
  return expr;
}

ast::ExprPtr reference(RefPath path, const Span& span) {
  auto expr = node(ast::ExprKind::Ref, span);
  expr->path = std::move(path.parts);
  expr->global = path.global;
  return expr;
}

ast::ExprPtr call(RefPath function, CallArgs args, const Span& span) {
  auto expr = node(ast::ExprKind::Call, span);
  expr->path = std::move(function.parts);
  expr->global = function.global;
  expr->children = std::move(args.positional);
  expr->namedArgs = std::move(args.named);
  expr->iterators = std::move(args.iterators);
  return expr;
}

ast::ExprPtr builtinCall(const char* name, CallArgs args, const Span& span) {
  return call(singlePart(name, {}), std::move(args), span);
}

ast::ExprPtr withChildren(ast::ExprKind kind, std::vector<ast::ExprPtr> children, const Span& span) {
  auto expr = node(kind, span);
  expr->children = std::move(children);
  return expr;
}

ast::ExprPtr comprehension(ast::ExprPtr element, std::vector<ast::ForIterator> iterators, const Span& span) {
  auto expr = node(ast::ExprKind::Array, span);
  expr->children.push_back(std::move(element));
  expr->iterators = std::move(iterators);
  return expr;
}

ast::ExprPtr matrix(std::vector<std::vector<ast::ExprPtr>> rows, const Span& span) {
  auto expr = node(ast::ExprKind::Matrix, span);
  expr->rows = std::move(rows);
  return expr;
}

RefPath singlePart(std::string name, std::vector<ast::ExprPtr> subscripts) {
  RefPath path;
  path.parts.push_back({std::move(name), std::move(subscripts)});
  return path;
}

ast::Name singleName(std::string part, const Span& span) {
  ast::Name name;
  name.parts.push_back(std::move(part));
  name.span = span;
  return name;
}

ast::ModificationPtr modification(std::vector<ast::ElementModification> arguments, ast::ExprPtr binding,
                                  const Span& span) {
  auto mod = std::make_shared<ast::Modification>();
  mod->arguments = std::move(arguments);
  mod->binding = std::move(binding);
  mod->span = span;
  return mod;
}

// ---- equations, statements, elements ---------------------------------------------------------

ast::Equation equation(ast::EquationKind kind, const Span& span, Comment comment) {
  ast::Equation eq;
  eq.kind = kind;
  eq.span = span;
  eq.description = std::move(comment.description);
  eq.annotation = std::move(comment.annotation);
  return eq;
}

ast::Statement statement(ast::StatementKind kind, ParserState& state, const Span& span, Comment comment) {
  ast::Statement st;
  st.kind = kind;
  st.span = span;
  st.description = std::move(comment.description);
  if (comment.annotation) state.sink.unsupported(comment.annotation->span, "annotations on statements");
  return st;
}

std::vector<ast::ComponentDecl> componentClause(ast::TypePrefix prefix, ast::Name typeName,
                                                std::vector<ast::ExprPtr> typeDimensions,
                                                std::vector<ast::ComponentDecl> declarations) {
  for (ast::ComponentDecl& decl : declarations) {
    decl.prefix = prefix;
    decl.typeName = typeName;
    decl.typeDimensions = typeDimensions;
  }
  return declarations;
}

ClassBody newClassBody() { return {std::make_shared<ast::ClassDef>(), ast::Visibility::Public}; }

void addComponents(ClassBody& body, const ElementPrefix& prefix, std::vector<ast::ComponentDecl> components) {
  for (ast::ComponentDecl& decl : components) {
    decl.visibility = body.visibility;
    decl.final = prefix.final;
    decl.inner = prefix.inner;
    decl.outer = prefix.outer;
    body.cls->components.push_back(std::move(decl));
  }
}

void addClass(ParserState& state, ClassBody& body, const ElementPrefix& prefix, ast::ClassDefPtr cls,
              const Span& span) {
  if (prefix.inner || prefix.outer) state.sink.unsupported(span, "inner/outer classes");
  cls->final = prefix.final;
  cls->visibility = body.visibility;
  cls->parent = body.cls.get();
  body.cls->classes.push_back(std::move(cls));
}

void addExtends(ClassBody& body, ast::ExtendsClause clause) {
  clause.visibility = body.visibility;
  body.cls->extends.push_back(std::move(clause));
}

void addImport(ClassBody& body, ast::ImportClause clause) {
  clause.visibility = body.visibility;
  body.cls->imports.push_back(std::move(clause));
}

void mergeAnnotation(ast::ClassDef& cls, const ast::ModificationPtr& annotation) {
  if (!cls.annotation) {
    cls.annotation = annotation;
    return;
  }
  auto merged = std::make_shared<ast::Modification>(*cls.annotation);
  merged->arguments.insert(merged->arguments.end(), annotation->arguments.begin(), annotation->arguments.end());
  merged->span = joinSpans(merged->span, annotation->span);
  cls.annotation = std::move(merged);
}

template <class Item>
static void appendAll(std::vector<Item>& to, std::vector<Item> items) {
  if (to.empty()) {
    to = std::move(items);
    return;
  }
  to.insert(to.end(), std::make_move_iterator(items.begin()), std::make_move_iterator(items.end()));
}

void addEquations(ClassBody& body, bool initial, std::vector<ast::Equation> equations) {
  appendAll(initial ? body.cls->initialEquations : body.cls->equations, std::move(equations));
}

void addAlgorithm(ClassBody& body, bool initial, std::vector<ast::Statement> statements, const Span& keyword) {
  (initial ? body.cls->initialAlgorithms : body.cls->algorithms).push_back(std::move(statements));
  (initial ? body.cls->initialAlgorithmKeywords : body.cls->algorithmKeywords).push_back(keyword);
}

ast::ClassDefPtr newClass(std::string name, const Span& span, ast::ClassForm form) {
  auto cls = std::make_shared<ast::ClassDef>();
  cls->name = std::move(name);
  cls->span = span;
  cls->form = form;
  return cls;
}

ast::ClassDefPtr longClass(ParserState& state, std::string name, const Span& nameSpan, std::string description,
                           ClassBody body, const std::string& endName, const Span& endSpan) {
  if (endName != name) {
    state.sink.error("P002", endSpan, "class '" + name + "' ends with 'end " + endName + "'",
                     "write 'end " + name + ";'");
  }
  body.cls->name = std::move(name);
  body.cls->span = nameSpan;
  body.cls->description = std::move(description);
  return std::move(body.cls);
}

void applyPrefixes(ast::ClassDef& cls, const ClassPrefixes& prefixes, bool encapsulated) {
  cls.restriction = prefixes.restriction;
  cls.partial = prefixes.partial;
  cls.pure = prefixes.pure;
  cls.encapsulated = encapsulated;
}

// ---- tokens and syntax errors ----------------------------------------------------------------

using Replay = std::vector<Parser::symbol_type>;

// Re-inserted tokens first; after too many errors the parse is cut short.
static Parser::symbol_type nextToken(ParserState& state) {
  Replay& replay = *static_cast<Replay*>(state.replay.get());
  if (!replay.empty()) {
    Parser::symbol_type token(std::move(replay.back()));
    replay.pop_back();
    return token;
  }
  if (state.stopped) return Parser::make_END_OF_FILE(Span{state.file, state.position, state.position});
  return vmtScan(state.scanner);
}

// The first token selects the start rule.
Parser::symbol_type yylex(ParserState& state) {
  if (!state.startSent) {
    state.startSent = true;
    Span start{state.file, {1, 1}, {1, 1}};
    return state.expressionMode ? Parser::make_START_EXPRESSION(start) : Parser::make_START_FILE(start);
  }
  Parser::symbol_type next = nextToken(state);
  state.previousToken = state.lookahead;
  state.lookahead = next.location;
  return next;
}

static bool sameSpan(const Span& a, const Span& b) {
  return a.file == b.file && a.begin.line == b.begin.line && a.begin.column == b.begin.column;
}

// "syntax error: unexpected ';', expected identifier or '('", plus help for well-known mistakes.
void Parser::report_syntax_error(const context& ctx) const {
  if (state.stopped) return;
  ++state.syntaxErrors;

  symbol_kind_type unexpected = ctx.token();
  std::vector<symbol_kind_type> expected(symbol_kind::YYNTOKENS);
  int count = ctx.expected_tokens(expected.data(), static_cast<int>(expected.size()));
  expected.resize(static_cast<std::size_t>(count));

  std::string message = "syntax error";
  if (unexpected != symbol_kind::S_YYEMPTY) {
    message += ": unexpected ";
    message += symbol_name(unexpected);
    if (unexpected == symbol_kind::S_IDENT) message += " '" + ctx.lookahead().value.as<std::string>() + "'";
  }
  for (int i = 0; i < count && i < kMaxExpectedShown; ++i) {
    message += i == 0 ? ", expected " : (i + 1 == count ? " or " : ", ");
    message += symbol_name(expected[static_cast<std::size_t>(i)]);
  }
  if (count > kMaxExpectedShown) message += ", ...";

  auto expects = [&](symbol_kind_type kind) {
    for (symbol_kind_type k : expected) {
      if (k == kind) return true;
    }
    return false;
  };
  std::string help;
  const Span& at = ctx.location();
  bool missingSemicolon = false;
  if (unexpected == symbol_kind::S_ASSIGN && expects(symbol_kind::S_EQUALS)) {
    help = "use '=' in equation sections";
  } else if (unexpected == symbol_kind::S_EQUALS && expects(symbol_kind::S_ASSIGN)) {
    help = "use ':=' in algorithm sections";
  } else if (expects(symbol_kind::S_SEMICOLON) && state.previousToken.valid() &&
             state.previousToken.end.line < at.begin.line) {
    help = "add ';' at the end of line " + std::to_string(state.previousToken.end.line);
    missingSemicolon = true;
  } else if (expects(symbol_kind::S_SEMICOLON) && isKeyword(unexpected)) {
    help = std::string("add ';' before ") + symbol_name(unexpected);
    missingSemicolon = true;
  }
  state.sink.error("P001", at, std::move(message), std::move(help));

  // Recovery (`error ';'`) would skip to the next ';' and swallow the following element or the
  // class's `end Name;`. Handing the parser the missing ';' and then this token again ends the
  // broken element right here, so one missing ';' gives one error.
  if (missingSemicolon && unexpected != symbol_kind::S_YYEOF && !sameSpan(at, state.lastReplayed)) {
    Replay& replay = *static_cast<Replay*>(state.replay.get());
    replay.push_back(ctx.lookahead());
    replay.push_back(Parser::make_SEMICOLON(Span{state.file, state.previousToken.end, state.previousToken.end}));
    state.lastReplayed = at;
  }

  if (state.syntaxErrors == kMaxSyntaxErrors) {
    state.sink.error("P001", at, "too many syntax errors, giving up on this file");
    state.stopped = true;
  }
}

void Parser::error(const location_type& location, const std::string& message) {
  state.sink.error("P001", location, message);
}

// ---- entry points ----------------------------------------------------------------------------

namespace {

// Runs the grammar over the file; returns bison's result (0 = accepted, possibly after recovery).
int run(ParserState& state) {
  state.replay = std::make_shared<Replay>();
  openScanner(state);
  Parser parser(state);
  int result = parser.parse();
  closeScanner(state);
  return result;
}

}  // namespace

std::optional<ast::StoredDefinition> parseFile(const SourceManager& sources, std::int32_t fileId,
                                               DiagnosticSink& sink) {
  ParserState state(sources, fileId, sink, false);
  state.definition.file = fileId;
  int result = run(state);
  if (result != 0 && state.definition.classes.empty()) return std::nullopt;
  return std::move(state.definition);
}

ast::ExprPtr parseExpression(const SourceManager& sources, std::int32_t fileId, DiagnosticSink& sink) {
  ParserState state(sources, fileId, sink, true);
  std::size_t errorsBefore = sink.errorCount();
  run(state);
  if (sink.errorCount() != errorsBefore) return nullptr;
  return std::move(state.expression);
}

}  // namespace vmt::parser
