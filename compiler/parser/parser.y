// The grammar of the VMT Modelica subset: MLS 3.6 appendix A, section by section.
//
// What: an LALR(1) bison grammar (C++ skeleton, variant values, LAC, custom-worded errors) that turns
// the token stream of lexer.l into the ast:: tree. The start symbol is chosen by a pseudo token
// the scanner sends first, so one automaton parses whole files and single expressions.
//
// Why this shape:
// - The grammar holds grammar. Actions only build nodes, through the builders declared in
//   ParserState.h; checks that need more than a rule (end names, merged annotations, visibility)
//   live in ParseDriver.cpp. Values move from rule to rule (std::move), never copied, so parsing
//   stays linear.
// - Precedence is spelled out as the MLS spells it (expression > simple-expression > logical-... >
//   primary) instead of %left/%right, so `-a^2` is -(a^2), `a - -b` and `a < b < c` are syntax
//   errors, and `^` does not associate. There are no precedence declarations and no conflicts
//   (%expect 0).
// - Two MLS ambiguities are settled in the scanner instead: `end` inside `[...]` is its own token
//   (END_SUBSCRIPT), and `initial` followed by '(' is the call token INITIAL_CALL, so neither
//   collides with `end A;` or `initial equation`.
// - Tuples exist only where MLS gives them meaning: `(a, , b) = f(x)` in equations (at least one
//   ',' so that `(e)` stays a parenthesized primary) and `(a) := f(x)` in algorithms. A tuple
//   anywhere else is a syntax error.
// - A class body is a flat sequence of element, equation and algorithm sections carried in one
//   ClassBody value; elements are appended to the class as they are reduced.
// - Constructs outside the subset are parsed to their end, reported with sink.unsupported at their
//   location, and parsing goes on. Error recovery (`error ';'`) sits at the class, element,
//   equation and statement levels; the driver caps the count of syntax errors.
// - parse.error is `custom`, not `detailed`: the same context (unexpected token, LAC-exact
//   expected tokens), but ParseDriver.cpp words the message and adds help lines.
// - The location type is vmt::Span itself (1-based, end inclusive); YYLLOC_DEFAULT joins the spans
//   of a rule's symbols, skipping empty ones, so every node's span covers exactly its text.
%require "3.8"
%language "c++"
%define api.namespace {vmt::parser}
%define api.parser.class {Parser}
%define api.value.type variant
%define api.token.constructor
%define api.token.prefix {TOK_}
%define api.location.type {vmt::Span}
%define parse.error custom
%define parse.lac full
%locations
%param {ParserState& state}
%expect 0

%code requires {
#include "parser/ParserState.h"

#define YYLLOC_DEFAULT(Current, Rhs, N)                                                \
  do {                                                                                 \
    (Current) = vmt::Span{};                                                           \
    for (int rhs_ = 1; rhs_ <= (N); ++rhs_)                                            \
      (Current) = vmt::parser::joinSpans((Current), YYRHSLOC(Rhs, rhs_));              \
  } while (false)
}

%code {
namespace vmt::parser {
Parser::symbol_type yylex(ParserState& state);
}
using namespace vmt::ast;
}

// Expected-token lists follow this order: the usual punctuation first.
%token END_OF_FILE 0 "end of file"
%token SEMICOLON "';'" EQUALS "'='" ASSIGN "':='" COMMA "','" RPAREN "')'" RBRACKET "']'" RBRACE "'}'"
       LPAREN "'('" LBRACKET "'['" LBRACE "'{'" DOT "'.'" COLON "':'"
%token <std::string> IDENT "identifier"
%token <long long> INTEGER "integer"
%token <std::string> REAL "real number"
%token <std::string> STRING "string"
%token ALGORITHM "'algorithm'" AND "'and'" ANNOTATION "'annotation'" BLOCK "'block'" BREAK "'break'"
       CLASS "'class'" CONNECT "'connect'" CONNECTOR "'connector'" CONSTANT "'constant'"
       CONSTRAINEDBY "'constrainedby'" DER "'der'" DISCRETE "'discrete'" EACH "'each'" ELSE "'else'"
       ELSEIF "'elseif'" ELSEWHEN "'elsewhen'" ENCAPSULATED "'encapsulated'" END "'end'"
       END_SUBSCRIPT "subscript 'end'" ENUMERATION "'enumeration'" EQUATION "'equation'"
       EXPANDABLE "'expandable'" EXTENDS "'extends'" EXTERNAL "'external'" FALSE "'false'"
       FINAL "'final'" FLOW "'flow'" FOR "'for'" FUNCTION "'function'" IF "'if'" IMPORT "'import'"
       IMPURE "'impure'" IN "'in'" INITIAL "'initial'" INITIAL_CALL "'initial('" INNER "'inner'"
       INPUT "'input'" LOOP "'loop'" MODEL "'model'" NOT "'not'" OPERATOR "'operator'" OR "'or'"
       OUTER "'outer'" OUTPUT "'output'" PACKAGE "'package'" PARAMETER "'parameter'"
       PARTIAL "'partial'" PROTECTED "'protected'" PUBLIC "'public'" PURE "'pure'" RECORD "'record'"
       REDECLARE "'redeclare'" REPLACEABLE "'replaceable'" RETURN "'return'" STREAM "'stream'"
       THEN "'then'" TRUE "'true'" TYPE "'type'" WHEN "'when'" WHILE "'while'" WITHIN "'within'"
%token PLUS "'+'" MINUS "'-'" STAR "'*'" SLASH "'/'" CARET "'^'"
       DOTPLUS "'.+'" DOTMINUS "'.-'" DOTSTAR "'.*'" DOTSLASH "'./'" DOTCARET "'.^'"
       LESS "'<'" LESSEQ "'<='" GREATER "'>'" GREATEREQ "'>='" EQEQ "'=='" NOTEQ "'<>'"
%token START_FILE "start of file" START_EXPRESSION "start of expression"

%nterm <ast::ClassDefPtr> class_definition class_specifier short_class_specifier
%nterm <ClassBody> composition body element_section equation_section algorithm_section
%nterm <ClassPrefixes> class_prefixes restriction
%nterm <ElementPrefix> element_prefixes
%nterm <bool> opt_final opt_each opt_encapsulated opt_partial
%nterm <ast::TypePrefix> type_prefix
%nterm <ast::Variability> opt_variability
%nterm <ast::Causality> opt_causality
%nterm <std::vector<ast::ComponentDecl>> component_clause component_list
%nterm <ast::ComponentDecl> component_declaration
%nterm <ast::ExtendsClause> extends_clause
%nterm <ast::ImportClause> import_clause
%nterm <std::vector<std::string>> ident_list
%nterm <ast::ExternalDecl> external_clause external_call
%nterm <std::string> opt_language string_comment strings
%nterm <std::vector<ast::EnumerationLiteral>> enum_list
%nterm <ast::EnumerationLiteral> enumeration_literal
%nterm <ast::Name> name type_specifier
%nterm <ast::ModificationPtr> opt_modification modification annotation_clause opt_annotation
%nterm <std::vector<ast::ElementModification>> class_modification opt_class_modification argument_list
%nterm <std::optional<ast::ElementModification>> argument
%nterm <Comment> comment
%nterm <std::vector<ast::Equation>> equation_list
%nterm <ast::Equation> equation
%nterm <std::vector<ast::Equation::Branch>> equation_if_branches equation_when_branches
%nterm <std::vector<ast::Statement>> statement_list
%nterm <ast::Statement> statement
%nterm <std::vector<ast::Statement::Branch>> statement_if_branches statement_when_branches
%nterm <std::vector<ast::ForIterator>> for_indices
%nterm <ast::ForIterator> for_index
%nterm <ast::ExprPtr> expression simple_expression logical_expression logical_term logical_factor
       relation arithmetic_expression term factor primary subscript opt_expression opt_condition
       modification_expression function_argument tuple
%nterm <std::vector<ast::ExprPtr>> if_expression_branches expression_list opt_expression_list
       array_subscripts opt_array_subscripts subscript_list output_list
%nterm <std::vector<std::vector<ast::ExprPtr>>> matrix_rows
%nterm <ast::Op> add_operator mul_operator relational_operator
%nterm <RefPath> component_reference ref_part
%nterm <CallArgs> function_call_args function_arguments positional_arguments named_arguments
%nterm <ast::NamedArg> named_argument

%start start

%%

start
  : START_FILE stored_definition
  | START_EXPRESSION expression { state.expression = std::move($2); }
  ;

// ---- A.2.1 stored definition ------------------------------------------------------------------

stored_definition
  : within_clause
  | stored_definition opt_final class_definition "';'"
      { $3->final = $2; state.definition.classes.push_back(std::move($3)); }
  | stored_definition error "';'" { yyerrok; }
  ;

within_clause
  : %empty
  | WITHIN "';'"      { state.definition.within = ast::Name{{}, false, @1}; }
  | WITHIN name "';'" { state.definition.within = std::move($2); }
  ;

// ---- A.2.2 class definition -------------------------------------------------------------------

class_definition
  : opt_encapsulated class_prefixes class_specifier
      { $$ = std::move($3); applyPrefixes(*$$, $2, $1); $$->extent = @$; }
  ;

opt_encapsulated
  : %empty       { $$ = false; }
  | ENCAPSULATED { $$ = true; }
  ;

class_prefixes
  : opt_partial restriction { $$ = $2; $$.partial = $1; }
  ;

opt_partial
  : %empty  { $$ = false; }
  | PARTIAL { $$ = true; }
  ;

restriction
  : CLASS                    { $$ = {Restriction::Class}; }
  | MODEL                    { $$ = {Restriction::Model}; }
  | RECORD                   { $$ = {Restriction::Record}; }
  | OPERATOR RECORD          { $$ = {Restriction::Record}; state.sink.unsupported(@$, "operator record"); }
  | BLOCK                    { $$ = {Restriction::Block}; }
  | CONNECTOR                { $$ = {Restriction::Connector}; }
  | EXPANDABLE CONNECTOR     { $$ = {Restriction::Connector}; state.sink.unsupported(@$, "expandable connector"); }
  | TYPE                     { $$ = {Restriction::Type}; }
  | PACKAGE                  { $$ = {Restriction::Package}; }
  | FUNCTION                 { $$ = {Restriction::Function}; }
  | PURE FUNCTION            { $$ = {Restriction::Function}; }
  | IMPURE FUNCTION          { $$ = {Restriction::Function, false, false}; }
  | OPERATOR FUNCTION        { $$ = {Restriction::Function}; state.sink.unsupported(@$, "operator function"); }
  | PURE OPERATOR FUNCTION   { $$ = {Restriction::Function}; state.sink.unsupported(@$, "operator function"); }
  | IMPURE OPERATOR FUNCTION { $$ = {Restriction::Function, false, false}; state.sink.unsupported(@$, "operator function"); }
  | OPERATOR                 { $$ = {Restriction::Package}; state.sink.unsupported(@$, "operator"); }
  ;

class_specifier
  : IDENT string_comment composition END IDENT
      { $$ = longClass(state, std::move($1), @1, std::move($2), std::move($3), $5, @5); }
  | EXTENDS IDENT opt_class_modification string_comment composition END IDENT
      {
        state.sink.unsupported(@1 , "class extends");
        $$ = longClass(state, std::move($2), @2, std::move($4), std::move($5), $7, @7);
      }
  | short_class_specifier { $$ = std::move($1); }
  ;

short_class_specifier
  : IDENT "'='" opt_causality type_specifier opt_array_subscripts opt_class_modification comment
      {
        $$ = newClass(std::move($1), @1, ClassForm::Short);
        $$->shortPrefix.causality = $3;
        $$->shortBase = std::move($4);
        $$->shortDimensions = std::move($5);
        if (!$6.empty()) $$->shortModification = modification(std::move($6), nullptr, @6);
        $$->description = std::move($7.description);
        $$->annotation = std::move($7.annotation);
      }
  | IDENT "'='" ENUMERATION "'('" enum_list "')'" comment
      {
        $$ = newClass(std::move($1), @1, ClassForm::Enumeration);
        $$->literals = std::move($5);
        $$->description = std::move($7.description);
        $$->annotation = std::move($7.annotation);
      }
  | IDENT "'='" ENUMERATION "'('" "')'" comment
      {
        $$ = newClass(std::move($1), @1, ClassForm::Enumeration);
        $$->description = std::move($6.description);
        $$->annotation = std::move($6.annotation);
      }
  | IDENT "'='" ENUMERATION "'('" "':'" "')'" comment
      { $$ = newClass(std::move($1), @1, ClassForm::Enumeration); state.sink.unsupported(@3, "enumeration(:)"); }
  | IDENT "'='" DER "'('" type_specifier "','" ident_list "')'" comment
      { $$ = newClass(std::move($1), @1, ClassForm::Short); state.sink.unsupported(@3, "der(...) short class definition"); }
  ;

enum_list
  : enumeration_literal              { $$.push_back(std::move($1)); }
  | enum_list "','" enumeration_literal { $$ = std::move($1); $$.push_back(std::move($3)); }
  ;

enumeration_literal
  : IDENT comment { $$ = {std::move($1), std::move($2.description), @1}; }
  ;

ident_list
  : IDENT                { $$.push_back(std::move($1)); }
  | ident_list "','" IDENT { $$ = std::move($1); $$.push_back(std::move($3)); }
  ;

composition
  : body { $$ = std::move($1); }
  | body external_clause "';'"
      { $$ = std::move($1); $$.cls->external = std::move($2); }
  | body external_clause "';'" annotation_clause "';'"
      { $$ = std::move($1); $$.cls->external = std::move($2); mergeAnnotation(*$$.cls, $4); }
  ;

body
  : element_section   { $$ = std::move($1); }
  | equation_section  { $$ = std::move($1); }
  | algorithm_section { $$ = std::move($1); }
  ;

element_section
  : %empty                    { $$ = newClassBody(); }
  | body PUBLIC               { $$ = std::move($1); $$.visibility = Visibility::Public; }
  | body PROTECTED            { $$ = std::move($1); $$.visibility = Visibility::Protected; }
  | body annotation_clause "';'" { $$ = std::move($1); mergeAnnotation(*$$.cls, $2); }
  | element_section import_clause "';'"  { $$ = std::move($1); addImport($$, std::move($2)); }
  | element_section extends_clause "';'" { $$ = std::move($1); addExtends($$, std::move($2)); }
  | element_section element_prefixes class_definition constraining_clause "';'"
      { $$ = std::move($1); addClass(state, $$, $2, std::move($3), @3); }
  | element_section element_prefixes component_clause constraining_clause "';'"
      { $$ = std::move($1); addComponents($$, $2, std::move($3)); }
  | element_section error "';'" { $$ = std::move($1); yyerrok; }
  ;

equation_section
  : body EQUATION equation_list
      { $$ = std::move($1); addEquations($$, false, std::move($3)); }
  | body INITIAL EQUATION equation_list
      { $$ = std::move($1); addEquations($$, true, std::move($4)); }
  ;

algorithm_section
  : body ALGORITHM statement_list
      { $$ = std::move($1); addAlgorithm($$, false, std::move($3), @2); }
  | body INITIAL ALGORITHM statement_list
      { $$ = std::move($1); addAlgorithm($$, true, std::move($4), @2); }
  ;

external_clause
  : EXTERNAL opt_language external_call opt_annotation
      { $$ = std::move($3); $$.language = std::move($2); $$.annotation = std::move($4); $$.span = @$; }
  ;

opt_language
  : %empty { $$ = "C"; }
  | STRING { $$ = std::move($1); }
  ;

external_call
  : %empty { $$ = {}; }
  | IDENT "'('" opt_expression_list "')'"
      { $$.functionName = std::move($1); $$.arguments = std::move($3); $$.hasCall = true; }
  | component_reference "'='" IDENT "'('" opt_expression_list "')'"
      {
        $$.output = reference(std::move($1), @1);
        $$.functionName = std::move($3);
        $$.arguments = std::move($5);
        $$.hasCall = true;
      }
  ;

// ---- A.2.3 extends, import, component clauses ------------------------------------------------

import_clause
  : IMPORT IDENT "'='" name comment
      { $$.kind = ImportKind::Renaming; $$.alias = std::move($2); $$.path = std::move($4); $$.span = @$; }
  | IMPORT name comment
      { $$.kind = ImportKind::Qualified; $$.path = std::move($2); $$.span = @$; }
  | IMPORT name "'.*'" comment
      { $$.kind = ImportKind::Unqualified; $$.path = std::move($2); $$.span = @$; }
  | IMPORT name "'.'" "'*'" comment
      { $$.kind = ImportKind::Unqualified; $$.path = std::move($2); $$.span = @$; }
  | IMPORT name "'.'" "'{'" ident_list "'}'" comment
      { $$.kind = ImportKind::Multiple; $$.path = std::move($2); $$.names = std::move($5); $$.span = @$; }
  ;

extends_clause
  : EXTENDS type_specifier opt_class_modification opt_annotation
      {
        $$.baseName = std::move($2);
        $$.span = @$;
        if (!$3.empty()) $$.modification = modification(std::move($3), nullptr, @3);
        $$.annotation = std::move($4);
      }
  ;

constraining_clause
  : %empty
  | CONSTRAINEDBY type_specifier opt_class_modification comment
      { state.sink.unsupported(@1, "constrainedby"); }
  ;

element_prefixes
  : opt_redeclare opt_final opt_inner_outer opt_replaceable { $$ = $3; $$.final = $2; }
  ;

opt_redeclare
  : %empty
  | REDECLARE { state.sink.unsupported(@1, "redeclare"); }
  ;

opt_replaceable
  : %empty
  | REPLACEABLE { state.sink.unsupported(@1, "replaceable"); }
  ;

%nterm <ElementPrefix> opt_inner_outer;
opt_inner_outer
  : %empty      { $$ = {}; }
  | INNER       { $$ = {false, true, false}; }
  | OUTER       { $$ = {false, false, true}; }
  | INNER OUTER { $$ = {false, true, true}; }
  ;

component_clause
  : type_prefix type_specifier opt_array_subscripts component_list
      { $$ = componentClause($1, std::move($2), std::move($3), std::move($4)); }
  ;

type_prefix
  : opt_flow opt_variability opt_causality { $$ = {$1, $2, $3}; }
  ;

%nterm <bool> opt_flow;
opt_flow
  : %empty { $$ = false; }
  | FLOW   { $$ = true; }
  | STREAM { $$ = false; state.sink.unsupported(@1, "stream"); }
  ;

opt_variability
  : %empty    { $$ = Variability::Continuous; }
  | DISCRETE  { $$ = Variability::Discrete; }
  | PARAMETER { $$ = Variability::Parameter; }
  | CONSTANT  { $$ = Variability::Constant; }
  ;

opt_causality
  : %empty { $$ = Causality::None; }
  | INPUT  { $$ = Causality::Input; }
  | OUTPUT { $$ = Causality::Output; }
  ;

component_list
  : component_declaration                    { $$.push_back(std::move($1)); }
  | component_list "','" component_declaration { $$ = std::move($1); $$.push_back(std::move($3)); }
  ;

component_declaration
  : IDENT opt_array_subscripts opt_modification opt_condition comment
      {
        $$.name = std::move($1);
        $$.span = @1;
        $$.dimensions = std::move($2);
        $$.modification = std::move($3);
        $$.condition = std::move($4);
        $$.description = std::move($5.description);
        $$.annotation = std::move($5.annotation);
      }
  ;

opt_condition
  : %empty        { $$ = nullptr; }
  | IF expression { $$ = std::move($2); }
  ;

// ---- A.2.5 modification -----------------------------------------------------------------------

opt_modification
  : %empty       { $$ = nullptr; }
  | modification { $$ = std::move($1); }
  ;

modification
  : class_modification                             { $$ = modification(std::move($1), nullptr, @$); }
  | class_modification "'='" modification_expression { $$ = modification(std::move($1), std::move($3), @$); }
  | "'='" modification_expression                    { $$ = modification({}, std::move($2), @$); }
  | "':='" modification_expression                   { $$ = modification({}, std::move($2), @$); }
  ;

modification_expression
  : expression { $$ = std::move($1); }
  | BREAK      { $$ = nullptr; state.sink.unsupported(@1, "break in modifications"); }
  ;

opt_class_modification
  : %empty             { $$ = {}; }
  | class_modification { $$ = std::move($1); }
  ;

class_modification
  : "'('" "')'"               { $$ = {}; }
  | "'('" argument_list "')'" { $$ = std::move($2); }
  ;

argument_list
  : argument                   { if ($1) $$.push_back(std::move(*$1)); }
  | argument_list "','" argument { $$ = std::move($1); if ($3) $$.push_back(std::move(*$3)); }
  ;

argument
  : opt_each opt_final name opt_modification string_comment
      { $$ = ast::ElementModification{$1, $2, std::move($3), std::move($4), std::move($5), @$}; }
  | opt_each opt_final REPLACEABLE redeclared_element constraining_clause
      { $$ = std::nullopt; state.sink.unsupported(@3, "replaceable"); }
  | REDECLARE opt_each opt_final redeclared_element
      { $$ = std::nullopt; state.sink.unsupported(@1, "redeclare"); }
  | REDECLARE opt_each opt_final REPLACEABLE redeclared_element constraining_clause
      { $$ = std::nullopt; state.sink.unsupported(@1, "redeclare"); }
  | BREAK IDENT
      { $$ = std::nullopt; state.sink.unsupported(@1, "break in extends modifications"); }
  | BREAK CONNECT "'('" component_reference "','" component_reference "')'"
      { $$ = std::nullopt; state.sink.unsupported(@1, "break in extends modifications"); }
  ;

redeclared_element
  : class_prefixes short_class_specifier
  | type_prefix type_specifier opt_array_subscripts component_declaration
  ;

opt_each
  : %empty { $$ = false; }
  | EACH   { $$ = true; }
  ;

opt_final
  : %empty { $$ = false; }
  | FINAL  { $$ = true; }
  ;

// ---- A.2.6 equations and algorithms -----------------------------------------------------------

equation_list
  : %empty                     { $$ = {}; }
  | equation_list equation "';'" { $$ = std::move($1); $$.push_back(std::move($2)); }
  | equation_list error "';'"    { $$ = std::move($1); yyerrok; }
  ;

equation
  : simple_expression "'='" expression comment
      { $$ = equation(EquationKind::Simple, @$, std::move($4)); $$.lhs = std::move($1); $$.rhs = std::move($3); }
  | tuple "'='" expression comment
      { $$ = equation(EquationKind::Simple, @$, std::move($4)); $$.lhs = std::move($1); $$.rhs = std::move($3); }
  | component_reference function_call_args comment
      {
        $$ = equation(EquationKind::Call, @$, std::move($3));
        $$.call = call(std::move($1), std::move($2), joinSpans(@1, @2));
      }
  | CONNECT "'('" component_reference "','" component_reference "')'" comment
      {
        $$ = equation(EquationKind::Connect, @$, std::move($7));
        $$.lhs = reference(std::move($3), @3);
        $$.rhs = reference(std::move($5), @5);
      }
  | equation_if_branches END IF comment
      { $$ = equation(EquationKind::If, @$, std::move($4)); $$.branches = std::move($1); }
  | equation_if_branches ELSE equation_list END IF comment
      {
        $$ = equation(EquationKind::If, @$, std::move($6));
        $$.branches = std::move($1);
        $$.branches.push_back({nullptr, std::move($3), joinSpans(@2, @3)});
      }
  | FOR for_indices LOOP equation_list END FOR comment
      {
        $$ = equation(EquationKind::For, @$, std::move($7));
        $$.iterators = std::move($2);
        $$.body = std::move($4);
      }
  | equation_when_branches END WHEN comment
      { $$ = equation(EquationKind::When, @$, std::move($4)); $$.branches = std::move($1); }
  ;

equation_if_branches
  : IF expression THEN equation_list
      { $$.push_back({std::move($2), std::move($4), @$}); }
  | equation_if_branches ELSEIF expression THEN equation_list
      { $$ = std::move($1); $$.push_back({std::move($3), std::move($5), joinSpans(@2, @5)}); }
  ;

equation_when_branches
  : WHEN expression THEN equation_list
      { $$.push_back({std::move($2), std::move($4), @$}); }
  | equation_when_branches ELSEWHEN expression THEN equation_list
      { $$ = std::move($1); $$.push_back({std::move($3), std::move($5), joinSpans(@2, @5)}); }
  ;

statement_list
  : %empty                       { $$ = {}; }
  | statement_list statement "';'" { $$ = std::move($1); $$.push_back(std::move($2)); }
  | statement_list error "';'"     { $$ = std::move($1); yyerrok; }
  ;

statement
  : component_reference "':='" expression comment
      {
        $$ = statement(StatementKind::Assign, state, @$, std::move($4));
        $$.lhs = reference(std::move($1), @1);
        $$.rhs = std::move($3);
      }
  | tuple "':='" component_reference function_call_args comment
      {
        $$ = statement(StatementKind::Assign, state, @$, std::move($5));
        $$.lhs = std::move($1);
        $$.rhs = call(std::move($3), std::move($4), joinSpans(@3, @4));
      }
  | "'('" opt_expression "')'" "':='" component_reference function_call_args comment
      {
        $$ = statement(StatementKind::Assign, state, @$, std::move($7));
        $$.lhs = withChildren(ExprKind::Tuple, {std::move($2)}, joinSpans(@1, @3));
        $$.rhs = call(std::move($5), std::move($6), joinSpans(@5, @6));
      }
  | component_reference function_call_args comment
      {
        $$ = statement(StatementKind::Call, state, @$, std::move($3));
        $$.call = call(std::move($1), std::move($2), joinSpans(@1, @2));
      }
  | BREAK comment  { $$ = statement(StatementKind::Break, state, @$, std::move($2)); }
  | RETURN comment { $$ = statement(StatementKind::Return, state, @$, std::move($2)); }
  | statement_if_branches END IF comment
      { $$ = statement(StatementKind::If, state, @$, std::move($4)); $$.branches = std::move($1); }
  | statement_if_branches ELSE statement_list END IF comment
      {
        $$ = statement(StatementKind::If, state, @$, std::move($6));
        $$.branches = std::move($1);
        $$.branches.push_back({nullptr, std::move($3), joinSpans(@2, @3)});
      }
  | FOR for_indices LOOP statement_list END FOR comment
      {
        $$ = statement(StatementKind::For, state, @$, std::move($7));
        $$.iterators = std::move($2);
        $$.body = std::move($4);
      }
  | WHILE expression LOOP statement_list END WHILE comment
      {
        $$ = statement(StatementKind::While, state, @$, std::move($7));
        $$.branches.push_back({std::move($2), std::move($4), joinSpans(@1, @4)});
      }
  | statement_when_branches END WHEN comment
      { $$ = statement(StatementKind::When, state, @$, std::move($4)); $$.branches = std::move($1); }
  ;

statement_if_branches
  : IF expression THEN statement_list
      { $$.push_back({std::move($2), std::move($4), @$}); }
  | statement_if_branches ELSEIF expression THEN statement_list
      { $$ = std::move($1); $$.push_back({std::move($3), std::move($5), joinSpans(@2, @5)}); }
  ;

statement_when_branches
  : WHEN expression THEN statement_list
      { $$.push_back({std::move($2), std::move($4), @$}); }
  | statement_when_branches ELSEWHEN expression THEN statement_list
      { $$ = std::move($1); $$.push_back({std::move($3), std::move($5), joinSpans(@2, @5)}); }
  ;

// (a, , b): the left side of a multi-output call; at least one ','.
tuple
  : "'('" output_list "')'" { $$ = withChildren(ExprKind::Tuple, std::move($2), @$); }
  ;

output_list
  : opt_expression "','" opt_expression { $$.push_back(std::move($1)); $$.push_back(std::move($3)); }
  | output_list "','" opt_expression    { $$ = std::move($1); $$.push_back(std::move($3)); }
  ;

opt_expression
  : %empty     { $$ = nullptr; }
  | expression { $$ = std::move($1); }
  ;

for_indices
  : for_index                 { $$.push_back(std::move($1)); }
  | for_indices "','" for_index { $$ = std::move($1); $$.push_back(std::move($3)); }
  ;

for_index
  : IDENT IN expression { $$ = {std::move($1), std::move($3), @$}; }
  | IDENT
      {
        state.sink.unsupported(@1, "implicit iteration range");
        $$ = {std::move($1), leaf(ExprKind::Colon, @1), @1};
      }
  ;

// ---- A.2.7 expressions ------------------------------------------------------------------------

expression
  : simple_expression { $$ = std::move($1); }
  | if_expression_branches ELSE expression
      { $1.push_back(std::move($3)); $$ = withChildren(ExprKind::If, std::move($1), @$); }
  ;

if_expression_branches
  : IF expression THEN expression { $$.push_back(std::move($2)); $$.push_back(std::move($4)); }
  | if_expression_branches ELSEIF expression THEN expression
      { $$ = std::move($1); $$.push_back(std::move($3)); $$.push_back(std::move($5)); }
  ;

simple_expression
  : logical_expression { $$ = std::move($1); }
  | logical_expression "':'" logical_expression
      { $$ = withChildren(ExprKind::Range, {std::move($1), std::move($3)}, @$); }
  | logical_expression "':'" logical_expression "':'" logical_expression
      { $$ = withChildren(ExprKind::Range, {std::move($1), std::move($3), std::move($5)}, @$); }
  ;

logical_expression
  : logical_term { $$ = std::move($1); }
  | logical_expression OR logical_term { $$ = binary(Op::Or, std::move($1), std::move($3), @$); }
  ;

logical_term
  : logical_factor { $$ = std::move($1); }
  | logical_term AND logical_factor { $$ = binary(Op::And, std::move($1), std::move($3), @$); }
  ;

logical_factor
  : relation     { $$ = std::move($1); }
  | NOT relation { $$ = unary(Op::Not, std::move($2), @$); }
  ;

relation
  : arithmetic_expression { $$ = std::move($1); }
  | arithmetic_expression relational_operator arithmetic_expression
      { $$ = binary($2, std::move($1), std::move($3), @$); }
  ;

relational_operator
  : "'<'"  { $$ = Op::Less; }
  | "'<='" { $$ = Op::LessEq; }
  | "'>'"  { $$ = Op::Greater; }
  | "'>='" { $$ = Op::GreaterEq; }
  | "'=='" { $$ = Op::Equal; }
  | "'<>'" { $$ = Op::NotEqual; }
  ;

arithmetic_expression
  : term { $$ = std::move($1); }
  | add_operator term
      { $$ = unary($1 == Op::Add || $1 == Op::ElemAdd ? Op::Plus : Op::Neg, std::move($2), @$); }
  | arithmetic_expression add_operator term { $$ = binary($2, std::move($1), std::move($3), @$); }
  ;

add_operator
  : "'+'"  { $$ = Op::Add; }
  | "'-'"  { $$ = Op::Sub; }
  | "'.+'" { $$ = Op::ElemAdd; }
  | "'.-'" { $$ = Op::ElemSub; }
  ;

term
  : factor { $$ = std::move($1); }
  | term mul_operator factor { $$ = binary($2, std::move($1), std::move($3), @$); }
  ;

mul_operator
  : "'*'"  { $$ = Op::Mul; }
  | "'/'"  { $$ = Op::Div; }
  | "'.*'" { $$ = Op::ElemMul; }
  | "'./'" { $$ = Op::ElemDiv; }
  ;

factor
  : primary { $$ = std::move($1); }
  | primary "'^'" primary  { $$ = binary(Op::Pow, std::move($1), std::move($3), @$); }
  | primary "'.^'" primary { $$ = binary(Op::ElemPow, std::move($1), std::move($3), @$); }
  ;

primary
  : INTEGER { $$ = integerLiteral($1, @$); }
  | REAL    { $$ = realLiteral(std::move($1), @$); }
  | STRING  { $$ = stringLiteral(std::move($1), @$); }
  | FALSE   { $$ = booleanLiteral(false, @$); }
  | TRUE    { $$ = booleanLiteral(true, @$); }
  | component_reference { $$ = reference(std::move($1), @$); }
  | component_reference function_call_args { $$ = call(std::move($1), std::move($2), @$); }
  | DER function_call_args          { $$ = builtinCall("der", std::move($2), @$); }
  | INITIAL_CALL function_call_args { $$ = builtinCall("initial", std::move($2), @$); }
  | PURE function_call_args
      { $$ = builtinCall("pure", std::move($2), @$); state.sink.unsupported(@1, "pure(...)"); }
  | "'('" expression "')'" { $$ = std::move($2); }
  | "'('" expression "')'" array_subscripts
      { $$ = std::move($2); state.sink.unsupported(@4, "subscripts on a parenthesized expression"); }
  | "'['" matrix_rows "']'" { $$ = matrix(std::move($2), @$); }
  | "'{'" expression_list "'}'" { $$ = withChildren(ExprKind::Array, std::move($2), @$); }
  | "'{'" expression FOR for_indices "'}'" { $$ = comprehension(std::move($2), std::move($4), @$); }
  | END_SUBSCRIPT { $$ = leaf(ExprKind::End, @$); }
  ;

matrix_rows
  : expression_list                 { $$.push_back(std::move($1)); }
  | matrix_rows "';'" expression_list { $$ = std::move($1); $$.push_back(std::move($3)); }
  ;

expression_list
  : expression                     { $$.push_back(std::move($1)); }
  | expression_list "','" expression { $$ = std::move($1); $$.push_back(std::move($3)); }
  ;

opt_expression_list
  : %empty          { $$ = {}; }
  | expression_list { $$ = std::move($1); }
  ;

name
  : IDENT          { $$ = singleName(std::move($1), @1); }
  | name "'.'" IDENT { $$ = std::move($1); $$.parts.push_back(std::move($3)); $$.span = @$; }
  ;

type_specifier
  : name     { $$ = std::move($1); }
  | "'.'" name { $$ = std::move($2); $$.global = true; $$.span = @$; }
  ;

component_reference
  : ref_part     { $$ = std::move($1); }
  | "'.'" ref_part { $$ = std::move($2); $$.global = true; }
  | component_reference "'.'" ref_part
      { $$ = std::move($1); $$.parts.push_back(std::move($3.parts.front())); }
  ;

ref_part
  : IDENT opt_array_subscripts { $$ = singlePart(std::move($1), std::move($2)); }
  ;

function_call_args
  : "'('" "')'"                    { $$ = {}; }
  | "'('" function_arguments "')'" { $$ = std::move($2); }
  ;

function_arguments
  : positional_arguments { $$ = std::move($1); }
  | positional_arguments "','" named_arguments
      { $$ = std::move($1); $$.named = std::move($3.named); }
  | named_arguments { $$ = std::move($1); }
  | expression FOR for_indices
      { $$.positional.push_back(std::move($1)); $$.iterators = std::move($3); }
  ;

positional_arguments
  : function_argument { $$.positional.push_back(std::move($1)); }
  | positional_arguments "','" function_argument
      { $$ = std::move($1); $$.positional.push_back(std::move($3)); }
  ;

named_arguments
  : named_argument { $$.named.push_back(std::move($1)); }
  | named_arguments "','" named_argument { $$ = std::move($1); $$.named.push_back(std::move($3)); }
  ;

named_argument
  : IDENT "'='" function_argument { $$ = {std::move($1), std::move($3), @$}; }
  ;

function_argument
  : expression { $$ = std::move($1); }
  | FUNCTION type_specifier "'('" "')'"
      { $$ = call({{{$2.str(), {}}}, $2.global}, {}, @$); state.sink.unsupported(@1, "function partial application"); }
  | FUNCTION type_specifier "'('" named_arguments "')'"
      { $$ = call({{{$2.str(), {}}}, $2.global}, {}, @$); state.sink.unsupported(@1, "function partial application"); }
  ;

array_subscripts
  : "'['" subscript_list "']'" { $$ = std::move($2); }
  ;

opt_array_subscripts
  : %empty           { $$ = {}; }
  | array_subscripts { $$ = std::move($1); }
  ;

subscript_list
  : subscript                    { $$.push_back(std::move($1)); }
  | subscript_list "','" subscript { $$ = std::move($1); $$.push_back(std::move($3)); }
  ;

subscript
  : "':'"        { $$ = leaf(ExprKind::Colon, @$); }
  | expression { $$ = std::move($1); }
  ;

comment
  : string_comment opt_annotation { $$ = {std::move($1), std::move($2)}; }
  ;

string_comment
  : %empty  { $$ = {}; }
  | strings { $$ = std::move($1); }
  ;

strings
  : STRING             { $$ = std::move($1); }
  | strings "'+'" STRING { $$ = std::move($1); $$ += $3; }
  ;

opt_annotation
  : %empty            { $$ = nullptr; }
  | annotation_clause { $$ = std::move($1); }
  ;

annotation_clause
  : ANNOTATION class_modification { $$ = modification(std::move($2), nullptr, @$); }
  ;

%%
