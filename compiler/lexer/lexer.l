/* The tokens of Modelica 3.6 (MLS 2.3 and appendix A.1), for the grammar in parser/parser.y.
 *
 * What: a reentrant flex scanner that reads the whole source text from memory and returns bison
 * symbol_type tokens, each carrying its Span (1-based line and byte column, end inclusive).
 *
 * Why this shape:
 * - Every match, white space and comments included, goes through YY_USER_ACTION, which advances
 *   the position over the lexeme; multi-line strings and comments need no special casing and
 *   columns never drift.
 * - Strings, comments and quoted identifiers are matched by one pattern each, with a twin pattern
 *   for the unterminated case so that flex's longest match reports "unterminated ..." (P003) at
 *   the opening quote instead of backing up byte by byte. Escapes are decoded by the driver.
 * - All keywords are reserved. Two context decisions the LALR(1) grammar cannot make are made
 *   here: `end` inside '[' ... ']' is END_SUBSCRIPT (the End expression), and `initial` directly
 *   followed by '(' is INITIAL_CALL (the initial() call) rather than an `initial equation`.
 * - Brackets nested over 1000 deep stop the scan (P003) so that no later recursive walk overflows.
 * - An unsigned integer too large for long long becomes a Real, as MLS 2.4.1 allows.
 * - Bad bytes are reported (P003) and skipped so that parsing continues.
 */
%{
#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>

#include "parser/ParserState.h"
#include "parser.tab.hpp"

using vmt::parser::Parser;

#define YY_DECL Parser::symbol_type vmtScan(yyscan_t yyscanner)
#define YY_USER_ACTION yyextra->advance(yytext, static_cast<std::size_t>(yyleng));
%}

%option reentrant noyywrap nounput noinput batch never-interactive nodefault warn 8bit
%option extra-type="vmt::parser::ParserState*"

DIGIT     [0-9]
UINT      {DIGIT}+
EXPONENT  [eE][+-]?{UINT}
IDENT     [A-Za-z_][A-Za-z0-9_]*
QCHAR     [^'\\\n]|\\.
SCHAR     [^"\\]|\\(.|\n)

%%
  vmt::parser::ParserState& state = *yyextra;
  const vmt::Span& at = state.token;

[ \t\r\n\f\v]+                  { }
"//"[^\n]*                      { }
"/*"([^*]|"*"+[^*/])*"*"+"/"    { }
"/*"([^*]|"*"+[^*/])*"*"*       {
                                  state.lexError(at, "unterminated comment", "close the comment with '*/'");
                                  state.stopped = true;
                                  return Parser::make_END_OF_FILE(at);
                                }

\"({SCHAR})*\"                  {
                                  return Parser::make_STRING(
                                      state.unescape({yytext + 1, static_cast<std::size_t>(yyleng) - 2}, at), at);
                                }
\"({SCHAR})*\\?                 {
                                  state.lexError(at, "unterminated string", "close the string with '\"'");
                                  state.stopped = true;
                                  return Parser::make_END_OF_FILE(at);
                                }
'({QCHAR})+'                    { return Parser::make_IDENT(std::string(yytext, yyleng), at); }
'({QCHAR})*\\?                  {
                                  state.lexError(at, "unterminated quoted identifier",
                                                 "close the identifier with \"'\" on the same line");
                                  return Parser::make_IDENT(std::string(yytext, yyleng) + '\'', at);
                                }

{UINT}                          {
                                  long long value = 0;
                                  if (std::from_chars(yytext, yytext + yyleng, value).ec != std::errc()) return Parser::make_REAL(std::string(yytext, yyleng), at);
                                  return Parser::make_INTEGER(value, at);
                                }
{UINT}"."{DIGIT}*{EXPONENT}?    |
{UINT}{EXPONENT}                |
"."{UINT}{EXPONENT}?            { return Parser::make_REAL(std::string(yytext, yyleng), at); }

"algorithm"     { return Parser::make_ALGORITHM(at); }
"and"           { return Parser::make_AND(at); }
"annotation"    { return Parser::make_ANNOTATION(at); }
"block"         { return Parser::make_BLOCK(at); }
"break"         { return Parser::make_BREAK(at); }
"class"         { return Parser::make_CLASS(at); }
"connect"       { return Parser::make_CONNECT(at); }
"connector"     { return Parser::make_CONNECTOR(at); }
"constant"      { return Parser::make_CONSTANT(at); }
"constrainedby" { return Parser::make_CONSTRAINEDBY(at); }
"der"           { return Parser::make_DER(at); }
"discrete"      { return Parser::make_DISCRETE(at); }
"each"          { return Parser::make_EACH(at); }
"else"          { return Parser::make_ELSE(at); }
"elseif"        { return Parser::make_ELSEIF(at); }
"elsewhen"      { return Parser::make_ELSEWHEN(at); }
"encapsulated"  { return Parser::make_ENCAPSULATED(at); }
"end"           { return state.endIsSubscript() ? Parser::make_END_SUBSCRIPT(at) : Parser::make_END(at); }
"enumeration"   { return Parser::make_ENUMERATION(at); }
"equation"      { return Parser::make_EQUATION(at); }
"expandable"    { return Parser::make_EXPANDABLE(at); }
"extends"       { return Parser::make_EXTENDS(at); }
"external"      { return Parser::make_EXTERNAL(at); }
"false"         { return Parser::make_FALSE(at); }
"final"         { return Parser::make_FINAL(at); }
"flow"          { return Parser::make_FLOW(at); }
"for"           { return Parser::make_FOR(at); }
"function"      { return Parser::make_FUNCTION(at); }
"if"            { return Parser::make_IF(at); }
"import"        { return Parser::make_IMPORT(at); }
"impure"        { return Parser::make_IMPURE(at); }
"in"            { return Parser::make_IN(at); }
"initial"       {
                  return state.nextSignificantChar() == '(' ? Parser::make_INITIAL_CALL(at)
                                                            : Parser::make_INITIAL(at);
                }
"inner"         { return Parser::make_INNER(at); }
"input"         { return Parser::make_INPUT(at); }
"loop"          { return Parser::make_LOOP(at); }
"model"         { return Parser::make_MODEL(at); }
"not"           { return Parser::make_NOT(at); }
"operator"      { return Parser::make_OPERATOR(at); }
"or"            { return Parser::make_OR(at); }
"outer"         { return Parser::make_OUTER(at); }
"output"        { return Parser::make_OUTPUT(at); }
"package"       { return Parser::make_PACKAGE(at); }
"parameter"     { return Parser::make_PARAMETER(at); }
"partial"       { return Parser::make_PARTIAL(at); }
"protected"     { return Parser::make_PROTECTED(at); }
"public"        { return Parser::make_PUBLIC(at); }
"pure"          { return Parser::make_PURE(at); }
"record"        { return Parser::make_RECORD(at); }
"redeclare"     { return Parser::make_REDECLARE(at); }
"replaceable"   { return Parser::make_REPLACEABLE(at); }
"return"        { return Parser::make_RETURN(at); }
"stream"        { return Parser::make_STREAM(at); }
"then"          { return Parser::make_THEN(at); }
"true"          { return Parser::make_TRUE(at); }
"type"          { return Parser::make_TYPE(at); }
"when"          { return Parser::make_WHEN(at); }
"while"         { return Parser::make_WHILE(at); }
"within"        { return Parser::make_WITHIN(at); }

{IDENT}         { return Parser::make_IDENT(std::string(yytext, yyleng), at); }

"("             { return state.openBracket(false) ? Parser::make_LPAREN(at) : Parser::make_END_OF_FILE(at); }
"["             { return state.openBracket(true) ? Parser::make_LBRACKET(at) : Parser::make_END_OF_FILE(at); }
"{"             { return state.openBracket(false) ? Parser::make_LBRACE(at) : Parser::make_END_OF_FILE(at); }
")"             { state.closeBracket(false); return Parser::make_RPAREN(at); }
"]"             { state.closeBracket(true); return Parser::make_RBRACKET(at); }
"}"             { state.closeBracket(false); return Parser::make_RBRACE(at); }
";"             { return Parser::make_SEMICOLON(at); }
","             { return Parser::make_COMMA(at); }
"."             { return Parser::make_DOT(at); }
":"             { return Parser::make_COLON(at); }
"="             { return Parser::make_EQUALS(at); }
":="            { return Parser::make_ASSIGN(at); }
"+"             { return Parser::make_PLUS(at); }
"-"             { return Parser::make_MINUS(at); }
"*"             { return Parser::make_STAR(at); }
"/"             { return Parser::make_SLASH(at); }
"^"             { return Parser::make_CARET(at); }
".+"            { return Parser::make_DOTPLUS(at); }
".-"            { return Parser::make_DOTMINUS(at); }
".*"            { return Parser::make_DOTSTAR(at); }
"./"            { return Parser::make_DOTSLASH(at); }
".^"            { return Parser::make_DOTCARET(at); }
"<"             { return Parser::make_LESS(at); }
"<="            { return Parser::make_LESSEQ(at); }
">"             { return Parser::make_GREATER(at); }
">="            { return Parser::make_GREATEREQ(at); }
"=="            { return Parser::make_EQEQ(at); }
"<>"            { return Parser::make_NOTEQ(at); }

.               {
                  unsigned char byte = static_cast<unsigned char>(yytext[0]);
                  char shown[16];
                  if (byte >= 0x20 && byte < 0x7f) std::snprintf(shown, sizeof shown, "'%c'", byte);
                  else std::snprintf(shown, sizeof shown, "byte 0x%02X", byte);
                  state.lexError(at, std::string("unexpected character ") + shown);
                }

<<EOF>>         {
                  vmt::Span eof{state.file, state.position, state.position};
                  return Parser::make_END_OF_FILE(eof);
                }

%%

namespace vmt::parser {

void openScanner(ParserState& state) {
  yylex_init_extra(&state, &state.scanner);
  // A UTF-8 byte-order mark is not part of the Modelica text (editors on Windows write one); it is
  // skipped, and columns still count bytes of the line as stored.
  constexpr std::string_view byteOrderMark = "\xEF\xBB\xBF";
  std::string_view text = state.text;
  if (text.starts_with(byteOrderMark)) {
    state.advance(byteOrderMark.data(), byteOrderMark.size());
    text.remove_prefix(byteOrderMark.size());
  }
  yy_scan_bytes(text.data(), static_cast<int>(text.size()), state.scanner);
}

void closeScanner(ParserState& state) {
  yylex_destroy(state.scanner);
  state.scanner = nullptr;
}

}  // namespace vmt::parser
