#include "flat/Printer.h"

#include <algorithm>
#include <charconv>
#include <ostream>
#include <sstream>

namespace vmt::flat {

using ast::Expr;
using ast::ExprKind;
using ast::Op;

std::string formatReal(double value) {
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  if (text.find_first_of(".en") == std::string::npos) text += ".0";
  return text;
}

std::string quoteString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default: out += c;
    }
  }
  return out + '"';
}

namespace {

// MLS precedence, lowest first; a child is parenthesised when its level is below the required one.
enum Level { IfLevel, RangeLevel, OrLevel, AndLevel, NotLevel, RelationLevel, AddLevel, MulLevel, PowLevel, Primary };

Level levelOf(const Expr& e) {
  switch (e.kind) {
    case ExprKind::If: return IfLevel;
    case ExprKind::Range: return RangeLevel;
    case ExprKind::Unary:
      return e.op == Op::Not ? NotLevel : AddLevel;
    case ExprKind::Binary:
      switch (e.op) {
        case Op::Or: return OrLevel;
        case Op::And: return AndLevel;
        case Op::Less: case Op::LessEq: case Op::Greater: case Op::GreaterEq: case Op::Equal: case Op::NotEqual:
          return RelationLevel;
        case Op::Add: case Op::Sub: case Op::ElemAdd: case Op::ElemSub: return AddLevel;
        case Op::Mul: case Op::Div: case Op::ElemMul: case Op::ElemDiv: return MulLevel;
        case Op::Pow: case Op::ElemPow: return PowLevel;
        default: return Primary;
      }
    case ExprKind::Real:
      return e.realValue < 0 ? AddLevel : Primary;
    case ExprKind::Integer:
      return e.intValue < 0 ? AddLevel : Primary;
    default: return Primary;
  }
}

const char* opText(Op op) {
  switch (op) {
    case Op::Add: return " + ";
    case Op::Sub: return " - ";
    case Op::Mul: return " * ";
    case Op::Div: return " / ";
    case Op::Pow: return " ^ ";
    case Op::ElemAdd: return " .+ ";
    case Op::ElemSub: return " .- ";
    case Op::ElemMul: return " .* ";
    case Op::ElemDiv: return " ./ ";
    case Op::ElemPow: return " .^ ";
    case Op::Neg: return "-";
    case Op::Plus: return "+";
    case Op::Not: return "not ";
    case Op::And: return " and ";
    case Op::Or: return " or ";
    case Op::Less: return " < ";
    case Op::LessEq: return " <= ";
    case Op::Greater: return " > ";
    case Op::GreaterEq: return " >= ";
    case Op::Equal: return " == ";
    case Op::NotEqual: return " <> ";
    case Op::None: return "";
  }
  return "";
}

class ExprWriter {
 public:
  explicit ExprWriter(std::string& out) : out_(out) {}

  void write(const Expr& e, Level required = IfLevel) {
    bool parens = levelOf(e) < required;
    if (parens) out_ += '(';
    writeBare(e);
    if (parens) out_ += ')';
  }

  void writePath(const std::vector<ast::RefPart>& path) {
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (i) out_ += '.';
      out_ += path[i].name;
      writeSubscripts(path[i].subscripts);
    }
  }

 private:
  void writeSubscripts(const std::vector<ast::ExprPtr>& subscripts) {
    if (subscripts.empty()) return;
    out_ += '[';
    writeList(subscripts);
    out_ += ']';
  }

  void writeList(const std::vector<ast::ExprPtr>& items) {
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i) out_ += ", ";
      if (items[i]) write(*items[i]);
    }
  }

  void writeIterators(const std::vector<ast::ForIterator>& iterators) {
    out_ += " for ";
    for (std::size_t i = 0; i < iterators.size(); ++i) {
      if (i) out_ += ", ";
      out_ += iterators[i].name;
      out_ += " in ";
      write(*iterators[i].range);
    }
  }

  void writeBare(const Expr& e) {
    switch (e.kind) {
      case ExprKind::Real: out_ += formatReal(e.realValue); break;
      case ExprKind::Integer: out_ += std::to_string(e.intValue); break;
      case ExprKind::Boolean: out_ += e.boolValue ? "true" : "false"; break;
      case ExprKind::String: out_ += quoteString(e.text); break;
      case ExprKind::Ref:
        if (e.global) out_ += '.';
        writePath(e.path);
        break;
      case ExprKind::Unary:
        out_ += opText(e.op);
        write(*e.children[0], e.op == Op::Not ? RelationLevel : MulLevel);
        break;
      case ExprKind::Binary: {
        Level level = levelOf(e);
        bool nonAssociative = level == RelationLevel || level == PowLevel;
        write(*e.children[0], nonAssociative ? static_cast<Level>(level + 1) : level);
        out_ += opText(e.op);
        write(*e.children[1], static_cast<Level>(level + 1));
        break;
      }
      case ExprKind::Call:
        writePath(e.path);
        out_ += '(';
        writeList(e.children);
        for (std::size_t i = 0; i < e.namedArgs.size(); ++i) {
          if (i || !e.children.empty()) out_ += ", ";
          out_ += e.namedArgs[i].name;
          out_ += " = ";
          write(*e.namedArgs[i].value);
        }
        if (!e.iterators.empty()) writeIterators(e.iterators);
        out_ += ')';
        break;
      case ExprKind::If:
        for (std::size_t i = 0; i + 1 < e.children.size(); i += 2) {
          out_ += i == 0 ? "if " : " elseif ";
          write(*e.children[i]);
          out_ += " then ";
          write(*e.children[i + 1], RangeLevel);
        }
        out_ += " else ";
        write(*e.children.back(), RangeLevel);
        break;
      case ExprKind::Array:
        out_ += '{';
        writeList(e.children);
        if (!e.iterators.empty()) writeIterators(e.iterators);
        out_ += '}';
        break;
      case ExprKind::Matrix:
        out_ += '[';
        for (std::size_t r = 0; r < e.rows.size(); ++r) {
          if (r) out_ += "; ";
          writeList(e.rows[r]);
        }
        out_ += ']';
        break;
      case ExprKind::Range:
        for (std::size_t i = 0; i < e.children.size(); ++i) {
          if (i) out_ += ':';
          write(*e.children[i], OrLevel);
        }
        break;
      case ExprKind::Colon: out_ += ':'; break;
      case ExprKind::End: out_ += "end"; break;
      case ExprKind::Tuple:
        out_ += '(';
        writeList(e.children);
        out_ += ')';
        break;
    }
  }

  std::string& out_;
};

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

std::string toString(const ast::Expr& expr) {
  std::string out;
  ExprWriter(out).write(expr);
  return out;
}

std::string toString(const ast::ExprPtr& expr) { return expr ? toString(*expr) : std::string(); }

std::string toString(const std::vector<ast::RefPart>& path) {
  std::string out;
  ExprWriter(out).writePath(path);
  return out;
}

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
    writer.statements(algorithm, "  ");
  }
  if (!model.equations.empty()) {
    out << "equation\n";
    writer.equations(model.equations, "  ");
  }
  for (const auto& algorithm : model.algorithms) {
    out << "algorithm\n";
    writer.statements(algorithm, "  ");
  }
  if (model.experiment) out << "  annotation(experiment" << ModelWriter::modification(*model.experiment) << ");\n";
  out << "end " << model.name << ";\n";
}

long long Variable::scalarCount() const {
  long long count = 1;
  for (long long d : dimensions) count *= d;
  return count;
}

const Attribute* Variable::attribute(std::string_view attributeName) const {
  for (const Attribute& a : attributes) {
    if (a.name == attributeName) return &a;
  }
  return nullptr;
}

}  // namespace vmt::flat
