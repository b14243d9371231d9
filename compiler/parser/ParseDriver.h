// Parser entry points: text of one source file -> ast::StoredDefinition.
//
// The grammar lives in parser.y (bison, C++ skeleton, LALR(1) with locations and LAC) and the
// tokens in lexer/lexer.l (flex); this driver owns the state they share and builds nothing itself.
// Syntax errors go to the DiagnosticSink with what was expected; the parser recovers at the next
// ';' so that one run reports several errors.
#pragma once

#include <optional>

#include "ast/Ast.h"

namespace vmt::parser {

// Parses the file `fileId` of `sources`. Returns the definition even when it contains errors
// (check sink.hasErrors()); returns nullopt only when nothing could be recovered.
std::optional<ast::StoredDefinition> parseFile(const SourceManager& sources, std::int32_t fileId,
                                               DiagnosticSink& sink);

// Parses one expression (command-line values such as -p k=2*pi, tests). `fileId` names the text.
ast::ExprPtr parseExpression(const SourceManager& sources, std::int32_t fileId, DiagnosticSink& sink);

}  // namespace vmt::parser
