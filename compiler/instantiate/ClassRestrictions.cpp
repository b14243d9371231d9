// The rules of the specialized classes that instantiation checks (MLS 4.7, 7.1.3, 9.3, 12.2): what
// a class definition may contain, which kinds of class it may extend, and what its components may
// be. Each rule is reported once per declaration, however often the class is instantiated.
#include "instantiate/Instantiate.h"

#include "ast/ArrayIndices.h"

#include <set>

namespace vmt::instantiate {

using ast::ClassDef;
using ast::Restriction;

// MLS 7.1.3: package, function, type and record extend only their own kind; a connector also a
// type or record, a block a record, a model a record or block. Every kind may extend a 'class'.
bool mayInherit(Restriction derived, Restriction base) {
  if (base == Restriction::Class) return true;
  switch (derived) {
    case Restriction::Connector: return base == Restriction::Connector || base == Restriction::Record || base == Restriction::Type;
    case Restriction::Block: return base == Restriction::Block || base == Restriction::Record;
    case Restriction::Model: return base == Restriction::Model || base == Restriction::Block || base == Restriction::Record;
    default: return base == derived;
  }
}

bool lexicallyInside(const ClassDef* scope, const ClassDef* cls) {
  for (const ClassDef* s = scope; s; s = s->parent) {
    if (s == cls) return true;
  }
  return false;
}

void Instantiator::checkInheritance(const ClassDef* derived, const ClassDef* base, const Span& at) {
  if (mayInherit(derived->restriction, base->restriction)) return;  // each class is checked once (checkedClasses_)
  const std::string derivedKind = ast::restrictionName(derived->restriction);
  sink_.error("I005", at, derivedKind + " '" + classPath(derived) + "' cannot inherit from " +
              ast::restrictionName(base->restriction) + " '" + classPath(base) + "'",
              "a " + derivedKind + " may extend only the kinds of class listed in MLS 7.1.3");
}

void Instantiator::checkClassDefinition(const ClassDef* cls) {
  if (!checkedClasses_.insert(cls).second) return;
  for (const Diagnostic& unsupported : cls->deferredUnsupported) sink_.report(unsupported);
  if (cls->form == ast::ClassForm::Enumeration) {
    std::set<std::string> seen;
    for (const ast::EnumerationLiteral& literal : cls->literals) {
      if (!seen.insert(literal.name).second)
        sink_.error("N002", literal.span, "enumeration literal '" + literal.name + "' is declared twice in '" + classPath(cls) + "'",
                    "the literals of an enumeration must have different names (MLS 4.9.5)");
    }
    return;
  }
  if (cls->form == ast::ClassForm::Short) {
    if (const ClassDef* base = lookupClass(cls->shortBase, cls->parent)) checkInheritance(cls, base, cls->shortBase.span);
    return;
  }
  const Restriction kind = cls->restriction;
  const std::string what = std::string(ast::restrictionName(kind)) + " '" + classPath(cls) + "'";
  const bool record = kind == Restriction::Record, connector = kind == Restriction::Connector;
  if (record || connector || kind == Restriction::Type) {
    const bool hasSections = !cls->equations.empty() || !cls->initialEquations.empty() || !cls->algorithms.empty() ||
                             !cls->initialAlgorithms.empty();
    if (hasSections) {
      Span at = !cls->equations.empty() ? cls->equations[0].span
              : !cls->initialEquations.empty() ? cls->initialEquations[0].span : cls->span;
      sink_.error("I006", at, what + " cannot have equations or algorithms",
                  std::string("a ") + ast::restrictionName(kind) + " only declares components (MLS 4.7)");
    }
  }
  if (record || connector) {
    auto protectedElement = [&](const Span& at, const std::string& name) {
      sink_.error("I007", at, "'" + name + "' is protected, but " + what + " can have public elements only",
                  "move it to the public section (MLS 4.7)");
    };
    for (const ast::ComponentDecl& decl : cls->components) {
      if (decl.visibility == ast::Visibility::Protected) protectedElement(decl.span, decl.name);
    }
    for (const ast::ClassDefPtr& member : cls->classes) {
      if (member->visibility == ast::Visibility::Protected) protectedElement(member->span, member->name);
    }
    for (const ast::ExtendsClause& ext : cls->extends) {
      if (ext.visibility == ast::Visibility::Protected) protectedElement(ext.span, "extends " + ext.baseName.str());
    }
  }
  for (const ast::ComponentDecl& decl : cls->components) {
    std::string prefix;
    if (decl.inner || decl.outer) prefix = decl.inner ? "inner" : "outer";
    if (record && decl.prefix.flow) prefix = "flow";
    if (record && decl.prefix.causality != ast::Causality::None) prefix = decl.prefix.causality == ast::Causality::Input ? "input" : "output";
    if (!prefix.empty() && (record || connector || kind == Restriction::Function)) {
      sink_.error("I008", decl.span, "component '" + decl.name + "' of " + what + " cannot be declared '" + prefix + "'",
                  record ? "record components have no input, output, flow, inner or outer prefix (MLS 4.7)"
                         : connector ? "connector components cannot be inner or outer (MLS 4.7)"
                                     : "function components cannot be inner or outer (MLS 12.2)");
    }
    if (kind == Restriction::Package && decl.prefix.variability != ast::Variability::Constant) {
      sink_.error("I009", decl.span, "'" + decl.name + "' in " + what + " is not a constant",
                  "a package contains only classes and constants (MLS 4.7); declare it 'constant' or move it into a model");
    }
  }
  if (kind == Restriction::Function) {
    const bool twoBodies = cls->algorithms.size() + (cls->external ? 1 : 0) > 1;
    if (twoBodies || !cls->initialAlgorithms.empty()) {
      Span at = cls->external && !cls->algorithms.empty() ? cls->external->span
              : cls->algorithms.size() > 1 && !cls->algorithms[1].empty() ? cls->algorithms[1][0].span : cls->span;
      sink_.error("I012", at, what + (twoBodies ? " has more than one body" : " has an initial algorithm section"),
                  "a function has at most one algorithm section or one external clause, not both (MLS 12.2)");
    }
  }
  for (const ast::ExtendsClause& ext : cls->extends) {
    try {
      if (const ClassDef* base = findBaseClass(ext, cls)) checkInheritance(cls, base, ext.baseName.span);
    } catch (const UserError&) {
      // A base that cannot be found is reported where the class is instantiated.
    }
  }
}

// MLS 4.7: the components declared in a record are of record or type classes; those of a
// connector of connector, record or type classes. MLS 9.3: a connector component is not a
// parameter or constant.
void Instantiator::checkComponentClass(const Element& element, const Instance& owner, const ClassDef* declared) {
  const ast::ComponentDecl& decl = *element.decl;
  if (!owner.cls || !checkedComponents_.insert(&decl).second) return;
  const Restriction container = owner.cls->restriction;
  const Restriction kind = declared->restriction;
  const bool allowed = container == Restriction::Record      ? kind == Restriction::Record || kind == Restriction::Type
                     : container == Restriction::Connector ? kind == Restriction::Connector || kind == Restriction::Record || kind == Restriction::Type
                                                            : true;
  if (!allowed && !isExternalObject(declared)) {
    sink_.error("I011", decl.typeName.span, "component '" + decl.name + "' of " + ast::restrictionName(container) + " '" +
                classPath(owner.cls) + "' has the " + ast::restrictionName(kind) + " class '" + classPath(declared) + "'",
                container == Restriction::Record ? "a record contains only components of record and type classes (MLS 4.7)"
                                                 : "a connector contains only components of connector, record and type classes (MLS 4.7)");
  }
  if (element.connector && (decl.prefix.variability == ast::Variability::Parameter || decl.prefix.variability == ast::Variability::Constant)) {
    sink_.error("C008", decl.span, "connector '" + decl.name + "' cannot be declared '" +
                (decl.prefix.variability == ast::Variability::Parameter ? "parameter" : "constant") + "'",
                "connectors carry variables that change during simulation (MLS 9.3)");
  }
}

namespace {

// The first variable of a connector (path relative to it) that is neither input nor output.
std::string firstAcausalVariable(const Element& e, bool causal, const std::string& path) {
  causal = causal || e.prefix.causality != ast::Causality::None;
  if (e.leaf != LeafKind::None) return causal || e.isParameterOrConstant() || !e.enabled ? "" : path;
  for (const auto& child : e.children) {
    for (const auto& element : child->elements) {
      std::string found = firstAcausalVariable(*element, causal, path + "." + element->name);
      if (!found.empty()) return found;
    }
  }
  return "";
}

struct VariableCounts {
  long long flows = 0;
  long long potentials = 0;  // neither parameter, constant, input, output nor flow
};

void countVariable(const Element& e, bool causal, long long size, VariableCounts& counts) {
  if (e.prefix.flow) counts.flows += size;
  else if (!causal && !e.isParameterOrConstant()) counts.potentials += size;
}

// The scalar variables inside a connector (one array element), by kind (MLS 9.3.1).
void countConnectorVariables(const Element& e, bool causal, VariableCounts& counts) {
  causal = causal || e.prefix.causality != ast::Causality::None;
  if (!e.enabled || e.decl->outer) return;
  if (e.leaf != LeafKind::None) {
    countVariable(e, causal, ast::product(e.dims), counts);
    return;
  }
  for (const auto& child : e.children) {
    for (const auto& element : child->elements) countConnectorVariables(*element, causal, counts);
  }
}

}  // namespace

// MLS 9.3.1: a non-partial connector has as many flow variables as potential variables.
void Instantiator::checkConnectorBalance(const Element& element) {
  if (!element.connector || !element.enabled || element.decl->outer || (element.typeClass && element.typeClass->partial)) return;
  VariableCounts counts;
  if (element.leaf != LeafKind::None) {
    countVariable(element, element.prefix.causality != ast::Causality::None, 1, counts);  // one element of a connector array
  } else if (!element.children.empty()) {
    for (const auto& e : element.children[0]->elements) countConnectorVariables(*e, element.prefix.causality != ast::Causality::None, counts);
  }
  if (counts.flows == counts.potentials || !reportedConnectorBalance_.insert(element.decl).second) return;
  sink_.error("I014", element.decl->typeName.span, "connector '" + element.decl->typeName.str() + "' has " +
              std::to_string(counts.potentials) + " potential variable" + (counts.potentials == 1 ? "" : "s") + " but " +
              std::to_string(counts.flows) + " flow variable" + (counts.flows == 1 ? "" : "s"),
              "a connector needs one flow variable per variable that is neither input, output, parameter, constant nor flow; "
              "declare signals input or output (MLS 9.3.1)");
}

// MLS 4.7: every variable of a public connector of a block is input or output.
void Instantiator::checkBlockConnector(const Element& element, const Instance& owner) {
  if (!owner.cls || owner.cls->restriction != Restriction::Block || !element.connector || !element.enabled || element.decl->outer ||
      element.decl->visibility == ast::Visibility::Protected)
    return;
  const std::string acausal = firstAcausalVariable(element, false, element.name);
  if (acausal.empty() || !reportedBlockConnectors_.insert(element.decl).second) return;
  sink_.error("I010", element.decl->span, "'" + acausal + "' of the public connector '" + element.name + "' of block '" +
              classPath(owner.cls) + "' is neither input nor output",
              "the connectors of a block carry signals only: declare its variables input or output, or make the block a model (MLS 4.7)");
}

}  // namespace vmt::instantiate
