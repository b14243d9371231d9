#include "flat/Printer.h"

#include <algorithm>
#include <charconv>
#include <ostream>
#include <sstream>

namespace vmt::flat {

using ast::formatReal;
using ast::quoteString;
using ast::toString;

namespace {

const char* variabilityPrefix(ast::Variability variability) {
  switch (variability) {
    case ast::Variability::Constant: return "constant ";
    case ast::Variability::Parameter: return "parameter ";
    case ast::Variability::Discrete: return "discrete ";
    case ast::Variability::Continuous: return "";
  }
  return "";
}

const char* causalityPrefix(ast::Causality causality) {
  switch (causality) {
    case ast::Causality::Input: return "input ";
    case ast::Causality::Output: return "output ";
    case ast::Causality::None: return "";
  }
  return "";
}

class ModelWriter {
 public:
  explicit ModelWriter(std::ostream& out) : out_(out) {}

  void variable(const Variable& v, const std::string& indent) {
    std::string line = indent;
    if (v.final) line += "final ";
    // flow is a connector prefix; the flat class is no connector (OpenModelica prints it the same way).
    line += variabilityPrefix(v.variability);
    line += causalityPrefix(v.causality);
    line += v.typeName;
    line += ' ';
    line += v.name;
    if (!v.dimensions.empty() || !v.dimensionExpressions.empty()) {
      line += '[';
      for (std::size_t i = 0; i < v.dimensions.size(); ++i) {
        if (i) line += ", ";
        line += std::to_string(v.dimensions[i]);
      }
      for (std::size_t i = 0; i < v.dimensionExpressions.size(); ++i) {
        if (i) line += ", ";
        line += toString(v.dimensionExpressions[i]);
      }
      line += ']';
    }
    if (!v.attributes.empty()) {
      line += '(';
      for (std::size_t i = 0; i < v.attributes.size(); ++i) {
        const Attribute& a = v.attributes[i];
        if (i) line += ", ";
        if (a.each) line += "each ";
        if (a.final) line += "final ";
        line += a.name + " = " + toString(a.value);
      }
      line += ')';
    }
    if (v.binding) line += " = " + toString(v.binding);
    if (!v.description.empty()) line += ' ' + quoteString(v.description);
    out_ << line << ";\n";
  }

  void equations(const std::vector<ast::Equation>& list, const std::string& indent) {
    for (const ast::Equation& eq : list) equation(eq, indent);
  }

  void equation(const ast::Equation& eq, const std::string& indent) {
    switch (eq.kind) {
      case ast::EquationKind::Simple:
        out_ << indent << toString(eq.lhs) << " = " << toString(eq.rhs) << ";\n";
        break;
      case ast::EquationKind::Connect:
        out_ << indent << "connect(" << toString(eq.lhs) << ", " << toString(eq.rhs) << ");\n";
        break;
      case ast::EquationKind::Call:
        out_ << indent << toString(eq.call) << ";\n";
        break;
      case ast::EquationKind::For:
        out_ << indent << "for " << iterators(eq.iterators) << " loop\n";
        equations(eq.body, indent + "  ");
        out_ << indent << "end for;\n";
        break;
      case ast::EquationKind::If:
      case ast::EquationKind::When:
        branches(eq.kind == ast::EquationKind::If ? "if" : "when", eq.branches, indent,
                 [&](const auto& body, const std::string& inner) { equations(body, inner); });
        break;
    }
  }

  void statements(const std::vector<ast::Statement>& list, const std::string& indent) {
    for (const ast::Statement& st : list) statement(st, indent);
  }

  void statement(const ast::Statement& st, const std::string& indent) {
    switch (st.kind) {
      case ast::StatementKind::Assign:
        out_ << indent << toString(st.lhs) << " := " << toString(st.rhs) << ";\n";
        break;
      case ast::StatementKind::Call:
        out_ << indent << toString(st.call) << ";\n";
        break;
      case ast::StatementKind::Return: out_ << indent << "return;\n"; break;
      case ast::StatementKind::Break: out_ << indent << "break;\n"; break;
      case ast::StatementKind::For:
        out_ << indent << "for " << iterators(st.iterators) << " loop\n";
        statements(st.body, indent + "  ");
        out_ << indent << "end for;\n";
        break;
      case ast::StatementKind::While:
        out_ << indent << "while " << toString(st.branches.at(0).condition) << " loop\n";
        statements(st.branches[0].body, indent + "  ");
        out_ << indent << "end while;\n";
        break;
      case ast::StatementKind::If:
      case ast::StatementKind::When:
        branches(st.kind == ast::StatementKind::If ? "if" : "when", st.branches, indent,
                 [&](const auto& body, const std::string& inner) { statements(body, inner); });
        break;
    }
  }

  // if/elseif/else and when/elsewhen, for equations and statements alike.
  template <typename Branches, typename PrintBody>
  void branches(const char* keyword, const Branches& list, const std::string& indent, PrintBody printBody) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto& branch = list[i];
      if (i == 0) out_ << indent << keyword << ' ' << toString(branch.condition) << " then\n";
      else if (branch.condition) out_ << indent << "else" << keyword << ' ' << toString(branch.condition) << " then\n";
      else out_ << indent << "else\n";
      printBody(branch.body, indent + "  ");
    }
    out_ << indent << "end " << keyword << ";\n";
  }

  void function(const Function& f, const std::string& indent) {
    out_ << indent << (f.pure ? "" : "impure ") << "function " << f.name;
    if (!f.description.empty()) out_ << ' ' << quoteString(f.description);
    out_ << '\n';
    std::string inner = indent + "  ";
    for (const Variable& v : f.inputs) variable(v, inner);
    for (const Variable& v : f.outputs) variable(v, inner);
    if (!f.locals.empty()) {
      out_ << indent << "protected\n";
      for (const Variable& v : f.locals) variable(v, inner);
    }
    for (const auto& algorithm : f.algorithms) {
      out_ << indent << "algorithm\n";
      statements(algorithm, inner);
    }
    if (f.external) {
      const ast::ExternalDecl& ext = *f.external;
      out_ << indent << "external " << quoteString(ext.language);
      if (ext.hasCall) {
        out_ << ' ';
        if (ext.output) out_ << toString(ext.output) << " = ";
        out_ << ext.functionName << '(';
        for (std::size_t i = 0; i < ext.arguments.size(); ++i) out_ << (i ? ", " : "") << toString(ext.arguments[i]);
        out_ << ')';
      }
      if (ext.annotation) out_ << ' ' << annotation(*ext.annotation);
      out_ << ";\n";
    }
    if (f.annotation) out_ << indent << "  " << annotation(*f.annotation) << ";\n";
    out_ << indent << "end " << f.name << ";\n\n";
  }

  static std::string iterators(const std::vector<ast::ForIterator>& list) {
    std::string text;
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (i) text += ", ";
      text += list[i].name + " in " + toString(list[i].range);
    }
    return text;
  }

  static std::string modification(const ast::Modification& mod) {
    std::string text;
    if (!mod.arguments.empty()) {
      text += '(';
      for (std::size_t i = 0; i < mod.arguments.size(); ++i) {
        const ast::ElementModification& arg = mod.arguments[i];
        if (i) text += ", ";
        if (arg.each) text += "each ";
        if (arg.final) text += "final ";
        text += arg.path.str();
        if (arg.modification) text += modification(*arg.modification);
      }
      text += ')';
    }
    if (mod.binding) text += " = " + toString(mod.binding);
    return text;
  }

  static std::string annotation(const ast::Modification& mod) { return "annotation" + modification(mod); }

 private:
  std::ostream& out_;
};

}  // namespace

void printModel(std::ostream& out, const FlatModel& model) {
  ModelWriter writer(out);
  for (const EnumerationType& e : model.enumerations) {
    out << "type " << e.name << " = enumeration(";
    for (std::size_t i = 0; i < e.literals.size(); ++i) {
      out << (i ? ", " : "") << e.literals[i].name;
      if (!e.literals[i].description.empty()) out << ' ' << quoteString(e.literals[i].description);
    }
    out << ");\n\n";
  }
  for (const ExternalObjectType& object : model.externalObjects) {
    out << "class " << object.name << "\n  extends ExternalObject;\n\n";
    writer.function(object.constructor, "  ");
    writer.function(object.destructor, "  ");
    out << "end " << object.name << ";\n\n";
  }
  for (const Function& f : model.functions) writer.function(f, "");

  out << "class " << model.name;
  if (!model.description.empty()) out << ' ' << quoteString(model.description);
  out << '\n';
  for (const Variable& v : model.variables) {
    if (!v.isProtected) writer.variable(v, "  ");
  }
  bool anyProtected = std::any_of(model.variables.begin(), model.variables.end(), [](const Variable& v) { return v.isProtected; });
  if (anyProtected) {
    out << "protected\n";
    for (const Variable& v : model.variables) {
      if (v.isProtected) writer.variable(v, "  ");
    }
  }
  if (!model.initialEquations.empty()) {
    out << "initial equation\n";
    writer.equations(model.initialEquations, "  ");
  }
  for (const auto& algorithm : model.initialAlgorithms) {
    out << "initial algorithm\n";
    writer.statements(algorithm.statements, "  ");
  }
  if (!model.equations.empty()) {
    out << "equation\n";
    writer.equations(model.equations, "  ");
  }
  for (const auto& algorithm : model.algorithms) {
    out << "algorithm\n";
    writer.statements(algorithm.statements, "  ");
  }
  if (model.experiment) out << "  annotation(experiment" << ModelWriter::modification(*model.experiment) << ");\n";
  out << "end " << model.name << ";\n";
}

}  // namespace vmt::flat
