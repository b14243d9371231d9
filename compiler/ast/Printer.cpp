#include "ast/Printer.h"

#include <charconv>

namespace vmt::ast {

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

  void writePath(const std::vector<RefPart>& path) {
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (i) out_ += '.';
      out_ += path[i].name;
      writeSubscripts(path[i].subscripts);
    }
  }

 private:
  void writeSubscripts(const std::vector<ExprPtr>& subscripts) {
    if (subscripts.empty()) return;
    out_ += '[';
    writeList(subscripts);
    out_ += ']';
  }

  void writeList(const std::vector<ExprPtr>& items) {
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i) out_ += ", ";
      if (items[i]) write(*items[i]);
    }
  }

  void writeIterators(const std::vector<ForIterator>& iterators) {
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

}  // namespace

std::string toString(const Expr& expr) {
  std::string out;
  ExprWriter(out).write(expr);
  return out;
}

std::string toString(const ExprPtr& expr) { return expr ? toString(*expr) : std::string(); }

std::string toString(const std::vector<RefPart>& path) {
  std::string out;
  ExprWriter(out).writePath(path);
  return out;
}

}  // namespace vmt::ast
