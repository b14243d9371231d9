// Loading Modelica source from files and libraries, the Modelica way (MLS 13.4).
//
// Files named on the command line are parsed first; a top-level name not defined there is searched
// on the library path: each -L directory, then each MODELICAPATH entry, then the project's own
// library/ (so VMT is always found). In a directory DIR a library Name is either DIR/Name.mo or the
// directory package DIR/Name/package.mo, whose other entries (Name/X.mo or Name/X/package.mo) are
// its member classes, ordered by Name/package.order when present and by name otherwise.
// Libraries load on first use, so a model pays only for the libraries it names. A construct outside
// the subset in a library file is reported only when a model uses the class that contains it.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ast/Ast.h"

namespace vmt::load {

class Loader {
 public:
  Loader(SourceManager& sources, DiagnosticSink& sink, std::vector<std::string> searchPath);

  // Parses a file given on the command line; its classes become top-level (or members of the
  // package named by its `within` clause, which is then loaded from the library path).
  bool loadFile(const std::string& path);

  // The top-level class `name`, loading it from the library path on first use; null if absent.
  ast::ClassDef* findTopLevel(const std::string& name);

  // Names of all top-level classes loaded so far (for "did you mean").
  std::vector<std::string> topLevelNames() const;
  const std::vector<std::string>& searchPath() const { return searchPath_; }

  // The default library path: -L directories, MODELICAPATH, the bundled library directory.
  static std::vector<std::string> defaultSearchPath(const std::vector<std::string>& extraDirectories);

 private:
  ast::ClassDefPtr loadFromDirectory(const std::string& directory, const std::string& name);
  // Parses a library file. Constructs outside the subset are kept with the innermost class around
  // them (ClassDef::deferredUnsupported) and reported only when a model uses that class; all other
  // diagnostics are reported at once.
  std::optional<ast::StoredDefinition> parseLibraryFile(std::int32_t fileId);
  ast::ClassDefPtr parseSingleClass(const std::string& path, const std::string& expectedName);
  void loadPackageMembers(ast::ClassDef& package, const std::string& directory);

  SourceManager& sources_;
  DiagnosticSink& sink_;
  std::vector<std::string> searchPath_;
  std::vector<ast::StoredDefinition> definitions_;  // owns everything parsed
  std::map<std::string, ast::ClassDefPtr> topLevel_;
  std::map<std::string, bool> searched_;  // names already looked up on the library path
};

}  // namespace vmt::load
