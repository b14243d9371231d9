#include "load/Loader.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "parser/ParseDriver.h"

namespace vmt::load {

namespace fs = std::filesystem;

Loader::Loader(SourceManager& sources, DiagnosticSink& sink, std::vector<std::string> searchPath)
    : sources_(sources), sink_(sink), searchPath_(std::move(searchPath)) {}

std::vector<std::string> Loader::defaultSearchPath(const std::vector<std::string>& extraDirectories) {
  std::vector<std::string> path = extraDirectories;
  if (const char* env = std::getenv("MODELICAPATH")) {
    std::string entries = env;
    std::size_t start = 0;
    while (start <= entries.size()) {
      std::size_t colon = entries.find(':', start);
      std::string entry = entries.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
      if (!entry.empty()) path.push_back(entry);
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  path.push_back(VMT_LIBRARY_DIR);
  return path;
}

static bool readFile(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

static void setParents(ast::ClassDef& cls) {
  for (auto& child : cls.classes) {
    child->parent = &cls;
    setParents(*child);
  }
}

bool Loader::loadFile(const std::string& path) {
  std::string text;
  if (!readFile(path, text)) {
    sink_.error("L001", {}, "cannot read file '" + path + "'", "check the path and its permissions");
    return false;
  }
  std::int32_t id = sources_.addFile(path, std::move(text));
  auto definition = parser::parseFile(sources_, id, sink_);
  if (!definition) return false;
  for (auto& cls : definition->classes) {
    setParents(*cls);
    if (definition->within && !definition->within->parts.empty()) {
      // `within P;` places the class inside package P (loaded from the library path).
      ast::ClassDef* scope = findTopLevel(definition->within->parts[0]);
      for (std::size_t i = 1; scope && i < definition->within->parts.size(); ++i) {
        ast::ClassDef* next = nullptr;
        for (auto& member : scope->classes) {
          if (member->name == definition->within->parts[i]) next = member.get();
        }
        scope = next;
      }
      if (!scope) {
        sink_.error("L004", definition->within->span,
                    "package '" + definition->within->str() + "' named by 'within' is not found",
                    "load the library that defines it with -L DIR or MODELICAPATH");
        continue;
      }
      cls->parent = scope;
      auto existing = std::find_if(scope->classes.begin(), scope->classes.end(),
                                   [&](const ast::ClassDefPtr& c) { return c->name == cls->name; });
      if (existing != scope->classes.end()) *existing = cls;  // the file given replaces the library copy
      else scope->classes.push_back(cls);
    } else if (topLevel_.count(cls->name)) {
      sink_.error("N002", cls->span, "class '" + cls->name + "' is defined twice at the top level",
                  "rename one of them or load only one of the files");
    } else {
      topLevel_[cls->name] = cls;
    }
  }
  definitions_.push_back(std::move(*definition));
  return true;
}

// How a library file is named in diagnostics: relative to the working directory when it is near
// (library/VMT/... from the repository, ../../library/... from tests/golden), so messages and
// golden files do not depend on where the repository is checked out.
static std::string displayPath(const std::string& path) {
  std::error_code error;
  fs::path relative = fs::path(path).lexically_relative(fs::current_path(error));
  if (error || relative.empty()) return path;
  int ups = 0;
  for (const auto& part : relative) ups += part == "..";
  return ups <= 3 ? relative.string() : path;
}

static bool before(const SourceLocation& a, const SourceLocation& b) {
  return a.line < b.line || (a.line == b.line && a.column <= b.column);
}

// The innermost of `classes` (or of their nested classes) whose text holds `span`; null if none.
static ast::ClassDef* innermostClass(const std::vector<ast::ClassDefPtr>& classes, const Span& span) {
  for (const ast::ClassDefPtr& cls : classes) {
    const Span& extent = cls->extent;
    if (extent.file != span.file || !before(extent.begin, span.begin) || !before(span.end, extent.end)) continue;
    ast::ClassDef* nested = innermostClass(cls->classes, span);
    return nested ? nested : cls.get();
  }
  return nullptr;
}

std::optional<ast::StoredDefinition> Loader::parseLibraryFile(std::int32_t id) {
  DiagnosticSink parseSink;
  auto definition = parser::parseFile(sources_, id, parseSink);
  for (const Diagnostic& diagnostic : parseSink.diagnostics()) {
    ast::ClassDef* owner = definition && diagnostic.code == "U001" ? innermostClass(definition->classes, diagnostic.span) : nullptr;
    if (owner) owner->deferredUnsupported.push_back(diagnostic);
    else sink_.report(diagnostic);
  }
  return definition;
}

ast::ClassDefPtr Loader::parseSingleClass(const std::string& path, const std::string& expectedName) {
  std::string text;
  if (!readFile(path, text)) {
    sink_.error("L001", {}, "cannot read file '" + path + "'", "check the library directory");
    return nullptr;
  }
  std::int32_t id = sources_.addFile(displayPath(path), std::move(text));
  auto definition = parseLibraryFile(id);
  if (!definition) return nullptr;
  ast::ClassDefPtr found;
  for (auto& cls : definition->classes) {
    if (cls->name == expectedName && !found) found = cls;
  }
  if (!found || definition->classes.size() != 1) {
    Span at = definition->classes.empty() ? Span{id, {1, 1}, {1, 1}} : definition->classes.front()->span;
    sink_.error("L003", at, "file '" + path + "' must define exactly the class '" + expectedName + "'",
                "a library file holds one class named after the file (MLS 13.4.2)");
    if (!found) return nullptr;
  }
  setParents(*found);
  definitions_.push_back(std::move(*definition));
  return found;
}

void Loader::loadPackageMembers(ast::ClassDef& package, const std::string& directory) {
  std::vector<std::string> order;
  std::set<std::string> listed;
  std::string orderText;
  if (readFile(directory + "/package.order", orderText)) {
    std::istringstream lines(orderText);
    for (std::string line; std::getline(lines, line);) {
      while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
      if (!line.empty() && listed.insert(line).second) order.push_back(line);
    }
  }
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(directory)) {
    std::string file = entry.path().filename().string();
    if (entry.is_directory() && fs::exists(entry.path() / "package.mo")) found.push_back(file);
    else if (entry.is_regular_file() && entry.path().extension() == ".mo" && file != "package.mo")
      found.push_back(entry.path().stem().string());
  }
  std::sort(found.begin(), found.end());
  for (const std::string& name : found) {
    if (!listed.count(name)) order.push_back(name);
  }
  for (const std::string& name : order) {
    // Classes defined inside package.mo itself are listed in package.order too.
    bool defined = std::any_of(package.classes.begin(), package.classes.end(),
                               [&](const ast::ClassDefPtr& c) { return c->name == name; });
    if (defined) continue;
    ast::ClassDefPtr member;
    if (fs::exists(directory + "/" + name + "/package.mo")) member = loadFromDirectory(directory, name);
    else if (fs::exists(directory + "/" + name + ".mo")) member = parseSingleClass(directory + "/" + name + ".mo", name);
    if (!member) continue;
    member->parent = &package;
    package.classes.push_back(member);
  }
}

ast::ClassDefPtr Loader::loadFromDirectory(const std::string& directory, const std::string& name) {
  std::string packageDirectory = directory + "/" + name;
  ast::ClassDefPtr package = parseSingleClass(packageDirectory + "/package.mo", name);
  if (!package) return nullptr;
  if (package->restriction != ast::Restriction::Package) {
    sink_.error("L003", package->span, "'" + packageDirectory + "/package.mo' must define a package",
                "a directory package's package.mo holds 'package " + name + " ... end " + name + ";'");
    return nullptr;
  }
  loadPackageMembers(*package, packageDirectory);
  return package;
}

ast::ClassDef* Loader::findTopLevel(const std::string& name) {
  if (auto it = topLevel_.find(name); it != topLevel_.end()) return it->second.get();
  if (searched_[name]) return nullptr;
  searched_[name] = true;
  for (const std::string& directory : searchPath_) {
    ast::ClassDefPtr cls;
    if (fs::exists(directory + "/" + name + "/package.mo")) cls = loadFromDirectory(directory, name);
    else if (fs::exists(directory + "/" + name + ".mo")) cls = parseSingleClass(directory + "/" + name + ".mo", name);
    else continue;
    if (!cls) return nullptr;
    topLevel_[name] = cls;
    return cls.get();
  }
  return nullptr;
}

std::vector<std::string> Loader::topLevelNames() const {
  std::vector<std::string> names;
  for (const auto& [name, cls] : topLevel_) names.push_back(name);
  return names;
}

}  // namespace vmt::load
