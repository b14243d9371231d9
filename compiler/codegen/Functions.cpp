#include "codegen/Functions.h"

#include <algorithm>
#include <filesystem>

#include "codegen/Builtins.h"
#include "ast/Printer.h"
#include "symbolic/ExpressionGraph.h"

namespace vmt::codegen {

namespace {

using ast::Expr;
using ast::ExprKind;

std::string number(double v) {
  std::string text = ast::formatReal(v);
  return v < 0 ? "(" + text + ")" : text;
}

bool scalar(const flat::Variable& v) { return v.dimensions.empty() && v.dimensionExpressions.empty(); }

bool integral(const flat::Variable& v) { return v.typeName == "Integer" || v.typeName == "Boolean"; }

// Whether `e` refers to the name `name` (a variable of the function).
bool mentions(const Expr& e, const std::string& name) {
  if (e.kind == ExprKind::Ref && e.path.size() == 1 && e.path[0].name == name) return true;
  return std::any_of(e.children.begin(), e.children.end(), [&](const ast::ExprPtr& c) { return c && mentions(*c, name); });
}

}  // namespace

FunctionWriter::FunctionWriter(const flat::FlatModel& model) : packageDirectories_(model.packageDirectories) {
  for (const auto& f : model.functions) functions_.emplace(f.name, &f);
  for (const auto& object : model.externalObjects) {
    objectTypes_.insert(object.name);
    for (const flat::Function* f : {&object.constructor, &object.destructor}) {
      objectFunctions_.push_back(*f);
      objectFunctions_.back().name = object.name + "." + f->name;
      functions_.emplace(objectFunctions_.back().name, &objectFunctions_.back());
    }
    destructors_.insert(object.name + "." + object.destructor.name);
  }
}

// The C++ type of a function's variable in the generated functions.
std::string FunctionWriter::cppType(const flat::Variable& v) const {
  if (isExternalObject(v)) return "void*";
  if (v.typeName == "String") return "const char*";
  return "double";
}

const flat::Function& FunctionWriter::function(const std::string& name) const {
  auto it = functions_.find(name);
  if (it == functions_.end()) throw UnsupportedFunction{"the function '" + name + "' (not found in the flat model)"};
  return *it->second;
}

// fn_ + the name with '.' as _d, '_' as _u and anything else as _x: every '_' of the result is
// followed by a marker, so that no two names collide and the wrapper suffix _w cannot occur.
std::string FunctionWriter::identifier(const std::string& name) const {
  std::string id = "fn_";
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c))) id += c;
    else id += c == '.' ? "_d" : c == '_' ? "_u" : "_x";
  }
  return id;
}

std::string FunctionWriter::call(const std::string& name, const std::vector<std::string>& arguments) {
  const flat::Function& f = function(name);
  if (!defined_.count(name)) {
    defined_.insert(name);  // first, so that recursive calls find it
    try {
      if (f.external) defineExternal(f);
      else define(f);
    } catch (const UnsupportedFunction&) {
      defined_.erase(name);
      throw;
    }
  }
  if (arguments.size() > f.inputs.size())
    throw UnsupportedFunction{"the call of '" + name + "' with " + std::to_string(arguments.size()) + " arguments for " +
                              std::to_string(f.inputs.size()) + " inputs"};
  std::string callee = identifier(name);
  if (arguments.size() < f.inputs.size()) {
    wrapper(f, arguments.size());
    callee += "_w" + std::to_string(arguments.size());
  }
  std::string text = callee + "(";
  for (std::size_t i = 0; i < arguments.size(); ++i) text += (i ? ", " : "") + arguments[i];
  return text + ")";
}

// fn_f_k(first k inputs): the remaining inputs from their default bindings, in order.
void FunctionWriter::wrapper(const flat::Function& f, std::size_t arity) {
  if (!wrappers_.insert({f.name, arity}).second) return;
  Scope scope{&f, {}};
  std::string parameters, body, arguments;
  for (std::size_t i = 0; i < f.inputs.size(); ++i) {
    const auto& input = f.inputs[i];
    const std::string name = "v_" + input.name;
    if (i < arity) {
      parameters += std::string(parameters.empty() ? "" : ", ") + cppType(input) + " " + name;
    } else {
      if (!input.binding) throw UnsupportedFunction{"a call of '" + f.name + "' without a value for its input '" + input.name + "'"};
      body += "  const " + cppType(input) + " " + name + " = " + expression(*input.binding, scope) + ";\n";
    }
    scope.names[input.name] = name;
    arguments += std::string(arguments.empty() ? "" : ", ") + name;
  }
  const std::string callee = identifier(f.name) + "_w" + std::to_string(arity);
  const std::string result = f.outputs.empty() ? "void" : cppType(f.outputs[0]);
  declarations_.push_back(result + " " + callee + "(" + parameters + ");");
  definitions_.push_back(result + " " + callee + "(" + parameters + ") {\n" + body + "  return " + identifier(f.name) + "(" + arguments +
                         ");\n}\n");
}

// The C++ parameter list of f's inputs (all scalar), each entered in `scope`.
std::string FunctionWriter::inputParameters(const flat::Function& f, Scope& scope) const {
  std::string parameters;
  for (const auto& input : f.inputs) {
    if (!scalar(input)) throw UnsupportedFunction{"the array input '" + input.name + "' of function '" + f.name + "'"};
    parameters += std::string(parameters.empty() ? "" : ", ") + cppType(input) + " v_" + input.name;
    scope.names[input.name] = "v_" + input.name;
  }
  return parameters;
}

void FunctionWriter::define(const flat::Function& f) {
  if (f.outputs.size() != 1 || !scalar(f.outputs[0]) || cppType(f.outputs[0]) != "double")
    throw UnsupportedFunction{"the function '" + f.name + "' (only functions with one scalar output are generated)"};
  Scope scope{&f, {}};
  const std::string parameters = inputParameters(f, scope);
  if (std::any_of(f.locals.begin(), f.locals.end(), [](const flat::Variable& v) { return !scalar(v); })) {
    // Scalar in and out, arrays inside: the array core, called with the scalar inputs.
    const std::string coreName = core(f, std::vector<Shape>(f.inputs.size()));
    std::string arguments;
    for (const auto& input : f.inputs) arguments += "v_" + input.name + ", ";
    const std::string signature = "double " + identifier(f.name) + "(" + parameters + ")";
    declarations_.push_back(signature + ";  // " + f.name);
    definitions_.push_back(signature + " {\n  double result = 0.0;\n  " + coreName + "(" + arguments + "&result);\n  return result;\n}\n");
    return;
  }
  scope.returnStatement = "return v_" + f.outputs[0].name + ";";
  std::string body;
  for (const auto* list : {&f.outputs, &f.locals}) {
    for (const auto& v : *list) {
      if (!scalar(v)) throw UnsupportedFunction{"the array variable '" + v.name + "' of function '" + f.name + "'"};
      scope.names[v.name] = "v_" + v.name;
    }
  }
  // Outputs and protected variables, then their bindings in dependency order (a binding may use
  // a variable declared after it).
  std::vector<const flat::Variable*> pending;
  for (const auto* list : {&f.outputs, &f.locals}) {
    for (const auto& v : *list) {
      body += "  double v_" + v.name + " = 0.0;\n";
      if (v.binding) pending.push_back(&v);
    }
  }
  while (!pending.empty()) {
    auto ready = std::find_if(pending.begin(), pending.end(), [&](const flat::Variable* v) {
      return std::none_of(pending.begin(), pending.end(), [&](const flat::Variable* other) { return mentions(*v->binding, other->name); });
    });
    if (ready == pending.end()) throw UnsupportedFunction{"the bindings of function '" + f.name + "' depend on each other in a cycle"};
    body += "  v_" + (*ready)->name + " = " + expression(*(*ready)->binding, scope) + ";\n";
    pending.erase(ready);
  }
  for (const auto& algorithm : f.algorithms) statements(algorithm, scope, "  ", body);
  const std::string signature = "double " + identifier(f.name) + "(" + parameters + ")";
  declarations_.push_back(signature + ";  // " + f.name);
  definitions_.push_back(signature + " {\n" + body + "  return v_" + f.outputs[0].name + ";\n}\n");
}

void FunctionWriter::defineExternal(const flat::Function& f) {
  const ast::ExternalDecl& e = *f.external;
  if (e.language != "C") throw UnsupportedFunction{"the external \"" + e.language + "\" function '" + f.name + "' (only \"C\")"};
  if (f.outputs.size() > 1) throw UnsupportedFunction{"the external function '" + f.name + "' with several outputs"};
  Scope scope{&f, {}};
  const std::string parameters = inputParameters(f, scope);
  for (const auto* list : {&f.inputs, &f.outputs}) {
    for (const auto& v : *list) {
      if (v.typeName != "Real" && !integral(v) && v.typeName != "String" && !isExternalObject(v))
        throw UnsupportedFunction{"the " + v.typeName + " argument '" + v.name + "' of external function '" + f.name +
                                  "' (only Real, Integer, Boolean, String and external objects)"};
    }
  }
  // The C types: Integer and Boolean as int, the others as in the generated functions.
  auto cType = [&](const flat::Variable& v) { return integral(v) ? std::string("int") : cppType(v); };
  auto cArgument = [&](const flat::Variable& v) { return integral(v) ? "static_cast<int>(v_" + v.name + ")" : "v_" + v.name; };
  // The C call: the declared one, or the default (the function's last name, inputs in order).
  std::string cName = e.functionName;
  std::vector<std::string> cArguments, cTypes;
  if (e.hasCall) {
    for (const auto& argument : e.arguments) {
      if (argument->kind != ExprKind::Ref || argument->path.size() != 1 || !scope.names.count(argument->path[0].name))
        throw UnsupportedFunction{"the external call of '" + f.name + "' (arguments must be inputs)"};
      auto input = std::find_if(f.inputs.begin(), f.inputs.end(), [&](const flat::Variable& v) { return v.name == argument->path[0].name; });
      cArguments.push_back(cArgument(*input));
      cTypes.push_back(cType(*input));
    }
  } else {
    cName = f.name.substr(f.name.rfind('.') + 1);
    for (const auto& input : f.inputs) {
      cArguments.push_back(cArgument(input));
      cTypes.push_back(cType(input));
    }
  }
  // Only a destructor returns nothing (MLS 12.9.7); other functions are called for their value.
  if (f.outputs.empty() && !destructors_.count(f.name)) throw UnsupportedFunction{"the external function '" + f.name + "' without an output"};
  const std::string resultType = f.outputs.empty() ? "void" : cType(f.outputs[0]);
  std::string types;
  for (const auto& t : cTypes) types += (types.empty() ? "" : ", ") + t;
  declarations_.push_back("extern \"C\" " + resultType + " " + cName + "(" + types + ");");
  std::string arguments;
  for (const auto& a : cArguments) arguments += (arguments.empty() ? "" : ", ") + a;
  const std::string result = f.outputs.empty() ? "void" : cppType(f.outputs[0]);
  const std::string signature = result + " " + identifier(f.name) + "(" + parameters + ")";
  declarations_.push_back(signature + ";  // " + f.name + " (external \"C\" " + cName + ")");
  const std::string cCall = cName + "(" + arguments + ")";
  definitions_.push_back(signature + " {\n  " +
                         (f.outputs.empty() ? cCall : "return " + (result == "double" ? "static_cast<double>(" + cCall + ")" : cCall)) + ";\n}\n");
  libraries(f, {e.annotation, f.annotation});
}

// The directory a file:// or modelica:// URI names (MLS 13.5): modelica://A.B.C/d/e is
// directory d/e of package A.B.C: A's root directory, then B and C as long as they are directory
// packages (a class stored in its parent's file has its parent's directory), then d/e.
std::string FunctionWriter::directoryOfUri(const std::string& uri) const {
  if (uri.rfind("file://", 0) == 0) return uri.substr(7);
  const std::string scheme = "modelica://";
  if (uri.rfind(scheme, 0) != 0) throw UnsupportedFunction{"LibraryDirectory \"" + uri + "\" (file:// and modelica:// URIs only)"};
  const std::string rest = uri.substr(scheme.size());
  const std::string authority = rest.substr(0, rest.find('/'));
  const std::string path = rest.size() > authority.size() ? rest.substr(authority.size()) : "";
  const std::string top = authority.substr(0, authority.find('.'));
  auto root = packageDirectories_.find(top);
  if (root == packageDirectories_.end())
    throw UnsupportedFunction{"LibraryDirectory \"" + uri + "\": the package '" + top + "' is not loaded"};
  std::string directory = root->second;
  for (std::size_t dot = authority.find('.'); dot != std::string::npos;) {
    const std::size_t next = authority.find('.', dot + 1);
    const std::string nested = directory + "/" + authority.substr(dot + 1, next == std::string::npos ? std::string::npos : next - dot - 1);
    std::error_code error;
    if (!std::filesystem::is_directory(nested, error)) break;
    directory = nested;
    dot = next;
  }
  return directory + path;
}

// annotation(Library = "m" | {"a", "b"}, LibraryDirectory = "file:///dir" | "modelica://P/dir").
// Without a LibraryDirectory, MLS 12.9.4's default modelica://TOP/Resources/Library (TOP: the
// function's top-level package), with the platform subdirectory linux64 first when it exists.
void FunctionWriter::libraries(const flat::Function& f, std::initializer_list<ast::ModificationPtr> annotations) {
  bool hasLibrary = false, hasDirectory = false;
  for (const auto& annotation : annotations) {
    if (!annotation) continue;
    for (const auto& argument : annotation->arguments) {
      if (!argument.modification || !argument.modification->binding) continue;
      const Expr& value = *argument.modification->binding;
      const std::string name = argument.path.str();
      std::vector<std::string> texts;
      if (value.kind == ExprKind::String) texts.push_back(value.text);
      for (const auto& c : value.children)
        if (value.kind == ExprKind::Array && c->kind == ExprKind::String) texts.push_back(c->text);
      for (const auto& text : texts) {
        if (name == "Library") {
          hasLibrary = true;
          addLinkFlag("-l" + text);
        }
        if (name == "LibraryDirectory") {
          hasDirectory = true;
          addLinkFlag("-L" + directoryOfUri(text));
        }
      }
    }
  }
  if (!hasLibrary || hasDirectory) return;
  const std::string top = f.name.substr(0, f.name.find('.'));
  if (!packageDirectories_.count(top)) return;
  const std::string directory = directoryOfUri("modelica://" + top + "/Resources/Library");
  for (const std::string& candidate : {directory + "/linux64", directory}) {
    std::error_code error;
    if (std::filesystem::is_directory(candidate, error)) addLinkFlag("-L" + candidate);
  }
}

void FunctionWriter::addLinkFlag(const std::string& flag) {
  if (std::find(linkFlags_.begin(), linkFlags_.end(), flag) == linkFlags_.end()) linkFlags_.push_back(flag);
}

std::string FunctionWriter::expression(const Expr& e, const Scope& scope) {
  auto truth = [](const std::string& x) { return "(" + x + " != 0.0)"; };
  auto boolean = [](const std::string& x) { return "(" + x + " ? 1.0 : 0.0)"; };
  switch (e.kind) {
    case ExprKind::Real: return number(e.realValue);
    case ExprKind::Integer: return number(static_cast<double>(e.intValue));
    case ExprKind::Boolean: return e.boolValue ? "1.0" : "0.0";
    case ExprKind::Ref: {
      if (e.path.size() != 1 || !scope.names.count(e.path[0].name)) break;
      if (scope.shapes.count(e.path[0].name)) return element(e, scope);
      if (e.path[0].subscripts.empty()) return scope.names.at(e.path[0].name);
      break;
    }
    case ExprKind::Unary: {
      const std::string x = expression(*e.children[0], scope);
      if (e.op == ast::Op::Neg) return "(-" + x + ")";
      if (e.op == ast::Op::Not) return boolean("!" + truth(x));
      return x;
    }
    case ExprKind::Binary: {
      if (e.op == ast::Op::Mul && shapeOf(*e.children[0], scope).value_or(Shape{}).size() == 1 &&
          shapeOf(*e.children[1], scope).value_or(Shape{}).size() == 1)
        return element(e, scope);  // the scalar product of two vectors
      const std::string a = expression(*e.children[0], scope), b = expression(*e.children[1], scope);
      switch (e.op) {
        case ast::Op::Add: case ast::Op::ElemAdd: return "(" + a + " + " + b + ")";
        case ast::Op::Sub: case ast::Op::ElemSub: return "(" + a + " - " + b + ")";
        case ast::Op::Mul: case ast::Op::ElemMul: return "(" + a + " * " + b + ")";
        case ast::Op::Div: case ast::Op::ElemDiv: return "(" + a + " / " + b + ")";
        case ast::Op::Pow: case ast::Op::ElemPow: return "std::pow(" + a + ", " + b + ")";
        case ast::Op::Less: return boolean(a + " < " + b);
        case ast::Op::LessEq: return boolean(a + " <= " + b);
        case ast::Op::Greater: return boolean(a + " > " + b);
        case ast::Op::GreaterEq: return boolean(a + " >= " + b);
        case ast::Op::Equal: return boolean(a + " == " + b);
        case ast::Op::NotEqual: return boolean(a + " != " + b);
        case ast::Op::And: return boolean(truth(a) + " && " + truth(b));
        case ast::Op::Or: return boolean(truth(a) + " || " + truth(b));
        default: break;
      }
      break;
    }
    case ExprKind::If: {
      std::string text = expression(*e.children.back(), scope);
      for (std::size_t i = e.children.size() - 1; i >= 2; i -= 2)
        text = "(" + truth(expression(*e.children[i - 2], scope)) + " ? " + expression(*e.children[i - 1], scope) + " : " + text + ")";
      return text;
    }
    case ExprKind::Call: {
      if (!e.namedArgs.empty()) break;
      if (!e.iterators.empty() || std::any_of(e.children.begin(), e.children.end(), [&](const ast::ExprPtr& c) {
            return !shapeOf(*c, scope).value_or(Shape{}).empty();
          }))
        return element(e, scope);  // reductions, size(), calls with array arguments
      std::vector<std::string> arguments;
      for (const auto& c : e.children) arguments.push_back(expression(*c, scope));
      const std::string& name = e.path[0].name;
      if (functions_.count(name)) return call(name, arguments);
      if (auto text = builtinCall(symbolic::builtinByName(name), arguments)) return "(" + *text + ")";
      break;
    }
    default: break;
  }
  throw UnsupportedFunction{"the expression " + ast::toString(e) + " in function '" + scope.function->name + "'"};
}

// (a, , b) := g(x): every output first into a temporary (flatten/FunctionOutputs made one
// function per output), then the assignments, so that x may use a and b.
void FunctionWriter::tupleAssignment(const ast::Statement& s, const Scope& scope, const std::string& indent, std::string& out) {
  const Expr& rhs = *s.rhs;
  if (rhs.kind != ExprKind::Call || rhs.path.size() != 1 || !functions_.count(rhs.path[0].name))
    throw UnsupportedFunction{"the assignment to " + ast::toString(*s.lhs) + " in function '" + scope.function->name + "'"};
  std::string assignments;
  out += indent + "{\n";
  for (std::size_t k = 0; k < s.lhs->children.size(); ++k) {
    const ast::ExprPtr& target = s.lhs->children[k];
    if (!target) continue;
    if (target->kind != ExprKind::Ref || target->path.size() != 1 || !target->path[0].subscripts.empty() || !scope.names.count(target->path[0].name))
      throw UnsupportedFunction{"the assignment to " + ast::toString(*s.lhs) + " in function '" + scope.function->name + "'"};
    auto output = std::make_shared<Expr>(rhs);
    output->path[0].name = flat::outputFunctionName(rhs.path[0].name, k + 1);
    out += indent + "  const double output" + std::to_string(k + 1) + " = " + expression(*output, scope) + ";\n";
    assignments += indent + "  " + scope.names.at(target->path[0].name) + " = output" + std::to_string(k + 1) + ";\n";
  }
  out += assignments + indent + "}\n";
}

void FunctionWriter::statements(const std::vector<ast::Statement>& list, const Scope& scope, const std::string& indent, std::string& out) {
  for (const ast::Statement& s : list) {
    switch (s.kind) {
      case ast::StatementKind::Assign: {
        if (s.lhs->kind == ExprKind::Tuple) {
          tupleAssignment(s, scope, indent, out);
          break;
        }
        if (s.lhs->kind == ExprKind::Ref && s.lhs->path.size() == 1 && scope.shapes.count(s.lhs->path[0].name)) {
          arrayAssignment(s, scope, indent, out);
          break;
        }
        if (s.lhs->kind != ExprKind::Ref || s.lhs->path.size() != 1 || !s.lhs->path[0].subscripts.empty() ||
            !scope.names.count(s.lhs->path[0].name))
          throw UnsupportedFunction{"the assignment to " + ast::toString(*s.lhs) + " in function '" + scope.function->name + "'"};
        std::string prelude;
        Scope statement = scope;
        statement.prelude = &prelude;
        const std::string value = expression(*s.rhs, statement);
        out += prelude + indent + scope.names.at(s.lhs->path[0].name) + " = " + value + ";\n";
        break;
      }
      case ast::StatementKind::If: {
        for (std::size_t b = 0; b < s.branches.size(); ++b) {
          const auto& branch = s.branches[b];
          if (branch.condition) out += indent + (b ? "} else if (" : "if (") + expression(*branch.condition, scope) + " != 0.0) {\n";
          else out += indent + "} else {\n";
          statements(branch.body, scope, indent + "  ", out);
        }
        out += indent + "}\n";
        break;
      }
      case ast::StatementKind::For: {
        if (s.iterators.size() != 1 || !s.iterators[0].range || s.iterators[0].range->kind != ExprKind::Range)
          throw UnsupportedFunction{"a for-loop without a range start:stop in function '" + scope.function->name + "'"};
        const Expr& range = *s.iterators[0].range;
        Scope inner = scope;
        const std::string name = "v_" + s.iterators[0].name;
        inner.names[s.iterators[0].name] = name;
        const std::string start = expression(*range.children.front(), scope), stop = expression(*range.children.back(), scope);
        const std::string step = range.children.size() == 3 ? expression(*range.children[1], scope) : "1.0";
        // a:step:b has floor((b - a)/step) + 1 elements a + k*step (MLS 10.4.2.1), counted once,
        // so that rounding in a Real range cannot drop or add the last one.
        out += indent + "{\n" + indent + "  const double start = " + start + ", step = " + step + ", stop = " + stop + ";\n" + indent +
               "  const long count = step == 0.0 ? 0 : static_cast<long>(std::floor((stop - start) / step + 1e-10)) + 1;\n" + indent +
               "  for (long k = 0; k < count; ++k) {\n" + indent + "    const double " + name + " = start + static_cast<double>(k) * step;\n";
        statements(s.body, inner, indent + "    ", out);
        out += indent + "  }\n" + indent + "}\n";
        break;
      }
      case ast::StatementKind::While:
        out += indent + "while (" + expression(*s.branches[0].condition, scope) + " != 0.0) {\n";
        statements(s.branches[0].body, scope, indent + "  ", out);
        out += indent + "}\n";
        break;
      case ast::StatementKind::Return: out += indent + scope.returnStatement + "\n"; break;
      case ast::StatementKind::Break: out += indent + "break;\n"; break;
      default:
        throw UnsupportedFunction{"this statement in function '" + scope.function->name + "' (" +
                                  (s.kind == ast::StatementKind::Call ? "a call" : "a when-statement") + ")"};
    }
  }
}

std::string FunctionWriter::code() const {
  std::string text = "// Functions of the model.\n";
  for (const auto& d : declarations_) text += d + "\n";
  text += "\n";
  for (const auto& d : definitions_) text += d + "\n";
  return text;
}

}  // namespace vmt::codegen
