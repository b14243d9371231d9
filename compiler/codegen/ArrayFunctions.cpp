// Functions with array inputs, outputs or variables (MLS 12.4): one C++ core per function and
// shapes of its inputs, `void core(inputs..., double* result)`, arrays as row-major C++ arrays of
// doubles whose sizes are fixed for the shapes (flat::FunctionShapes). Array expressions in
// bodies are written element by element (their shapes are known), so that a := A * b is as many
// sums of products as a has elements; a call returning an array writes a temporary array first.
#include "codegen/Functions.h"

#include <algorithm>

#include "ast/ArrayIndices.h"
#include "ast/Printer.h"
#include "codegen/Builtins.h"
#include "flat/Shapes.h"
#include "symbolic/ExpressionGraph.h"

namespace vmt::codegen {
namespace {

using ast::Expr;
using ast::ExprKind;

bool isScalar(const std::vector<long long>& shape) { return shape.empty(); }

std::string shapeSuffix(const std::vector<std::vector<long long>>& shapes) {
  std::string text;
  for (const auto& shape : shapes) {
    text += "_s";
    for (long long d : shape) text += std::to_string(d) + "x";
  }
  return text;
}

// The values of a range a:b or a:s:b with constant bounds.
std::optional<std::vector<long long>> rangeValues(const Expr& range, const std::map<std::string, std::vector<long long>>& shapes) {
  if (range.kind != ExprKind::Range) return std::nullopt;
  auto start = flat::integerValue(*range.children.front(), shapes), stop = flat::integerValue(*range.children.back(), shapes);
  auto step = range.children.size() == 3 ? flat::integerValue(*range.children[1], shapes) : std::optional<long long>(1);
  if (!start || !stop || !step || *step == 0) return std::nullopt;
  std::vector<long long> values;
  for (long long v = *start; *step > 0 ? v <= *stop : v >= *stop; v += *step) values.push_back(v);
  return values;
}

}  // namespace

std::string FunctionWriter::temporary() { return "t_" + std::to_string(temporaries_++); }

std::string FunctionWriter::core(const flat::Function& f, const std::vector<Shape>& inputShapes) {
  const std::string name = identifier(f.name) + "_core" + shapeSuffix(inputShapes);
  if (cores_.count(name)) return name;
  cores_[name] = name;  // first, so that recursive calls find it
  if (f.external) throw UnsupportedFunction{"the external function '" + f.name + "' with array arguments"};
  if (f.outputs.size() != 1) throw UnsupportedFunction{"the function '" + f.name + "' (only functions with one output are generated)"};
  const flat::FunctionShapes shapes(f, inputShapes);
  if (!shapes.valid()) throw UnsupportedFunction{"a call of '" + f.name + "' whose arguments do not fit its inputs' dimensions"};
  Scope scope{&f, {}};
  std::string parameters, body;
  for (const auto& input : f.inputs) {
    const Shape shape = *shapes.of(input);
    parameters += std::string(isScalar(shape) ? "double" : "const double*") + " v_" + input.name + ", ";
    scope.names[input.name] = "v_" + input.name;
    if (!isScalar(shape)) scope.shapes[input.name] = shape;
  }
  std::vector<const flat::Variable*> variables;
  for (const auto* list : {&f.outputs, &f.locals}) {
    for (const auto& v : *list) {
      const auto shape = shapes.of(v);
      if (!shape) throw UnsupportedFunction{"the variable '" + v.name + "' of function '" + f.name + "', whose size is not known from its inputs"};
      scope.names[v.name] = "v_" + v.name;
      if (isScalar(*shape)) {
        body += "  double v_" + v.name + " = 0.0;\n";
      } else {
        scope.shapes[v.name] = *shape;
        body += "  double v_" + v.name + "[" + std::to_string(std::max(1LL, ast::product(*shape))) + "] = {};\n";
      }
      variables.push_back(&v);
    }
  }
  const flat::Variable& output = f.outputs[0];
  const long long outputSize = scope.shapes.count(output.name) ? ast::product(scope.shapes.at(output.name)) : 1;
  const std::string copy = scope.shapes.count(output.name)
                               ? "for (long k = 0; k < " + std::to_string(outputSize) + "; ++k) result[k] = v_" + output.name + "[k];"
                               : "result[0] = v_" + output.name + ";";
  scope.returnStatement = "{ " + copy + " return; }";
  // Bindings in declaration order (a binding of a function variable uses the inputs and the
  // variables before it).
  for (const flat::Variable* v : variables) {
    if (!v->binding) continue;
    auto target = std::make_shared<Expr>();
    target->kind = ExprKind::Ref;
    target->path = {{v->name, {}}};
    ast::Statement assignment;
    assignment.lhs = target;
    assignment.rhs = v->binding;
    statements({assignment}, scope, "  ", body);
  }
  for (const auto& algorithm : f.algorithms) statements(algorithm, scope, "  ", body);
  const std::string signature = "void " + name + "(" + parameters + "double* result)";
  declarations_.push_back(signature + ";  // " + f.name);
  definitions_.push_back(signature + " {\n" + body + "  " + copy + "\n}\n");
  return name;
}

std::string FunctionWriter::callSpecialization(const std::string& name, const dae::FunctionSpecialization& specialization,
                                               const std::vector<std::string>& arguments) {
  const flat::Function& f = function(specialization.function);
  const std::string wrapper = identifier(name);
  if (!defined_.count(name)) {
    defined_.insert(name);
    const std::string coreName = core(f, specialization.inputShapes);
    std::string parameters, body, coreArguments;
    std::size_t next = 0;
    for (std::size_t i = 0; i < specialization.inputShapes.size(); ++i) {
      const long long count = ast::product(specialization.inputShapes[i]);
      if (isScalar(specialization.inputShapes[i])) {
        parameters += std::string(next ? ", " : "") + "double a" + std::to_string(next);
        coreArguments += "a" + std::to_string(next++) + ", ";
        continue;
      }
      std::string list;
      for (long long k = 0; k < count; ++k, ++next) {
        parameters += std::string(next ? ", " : "") + "double a" + std::to_string(next);
        list += std::string(k ? ", " : "") + "a" + std::to_string(next);
      }
      body += "  const double in" + std::to_string(i) + "[] = {" + list + "};\n";
      coreArguments += "in" + std::to_string(i) + ", ";
    }
    for (std::size_t i = specialization.inputShapes.size(); i < f.inputs.size(); ++i) {
      if (!f.inputs[i].binding) throw UnsupportedFunction{"a call of '" + f.name + "' without a value for its input '" + f.inputs[i].name + "'"};
      throw UnsupportedFunction{"a call of '" + f.name + "' with array arguments that leaves out the input '" + f.inputs[i].name + "'"};
    }
    const flat::FunctionShapes shapes(f, specialization.inputShapes);
    const long long size = std::max(1LL, ast::product(shapes.of(f.outputs[0]).value_or(Shape{})));
    body += "  double result[" + std::to_string(size) + "];\n  " + coreName + "(" + coreArguments + "result);\n  return result[" +
            std::to_string(std::max(0LL, specialization.element)) + "];\n";
    const std::string signature = "double " + wrapper + "(" + parameters + ")";
    declarations_.push_back(signature + ";  // " + name);
    definitions_.push_back(signature + " {\n" + body + "}\n");
  }
  std::string text = wrapper + "(";
  for (std::size_t i = 0; i < arguments.size(); ++i) text += (i ? ", " : "") + arguments[i];
  return text + ")";
}

std::optional<FunctionWriter::Shape> FunctionWriter::shapeOf(const Expr& e, const Scope& scope) {
  switch (e.kind) {
    case ExprKind::Real: case ExprKind::Integer: case ExprKind::Boolean: case ExprKind::String: return Shape{};
    case ExprKind::Ref: {
      if (e.path.size() != 1) return std::nullopt;
      auto array = scope.shapes.find(e.path[0].name);
      if (array == scope.shapes.end()) return scope.names.count(e.path[0].name) ? std::optional<Shape>(Shape{}) : std::nullopt;
      const auto& subscripts = e.path[0].subscripts;
      if (subscripts.size() > array->second.size()) return std::nullopt;
      Shape shape;
      for (std::size_t k = 0; k < array->second.size(); ++k) {
        if (k >= subscripts.size() || subscripts[k]->kind == ExprKind::Colon) {
          shape.push_back(array->second[k]);
          continue;
        }
        auto sub = shapeOf(*subscripts[k], scope);
        if (!sub || sub->size() > 1) return std::nullopt;
        if (sub->size() == 1) shape.push_back((*sub)[0]);
      }
      return shape;
    }
    case ExprKind::Unary: return shapeOf(*e.children[0], scope);
    case ExprKind::Binary: {
      switch (e.op) {
        case ast::Op::Less: case ast::Op::LessEq: case ast::Op::Greater: case ast::Op::GreaterEq: case ast::Op::Equal:
        case ast::Op::NotEqual: case ast::Op::And: case ast::Op::Or: return Shape{};
        default: break;
      }
      auto a = shapeOf(*e.children[0], scope), b = shapeOf(*e.children[1], scope);
      if (!a || !b) return std::nullopt;
      if (e.op == ast::Op::Mul && !a->empty() && !b->empty()) {
        // MLS 10.6.4: vector * vector, matrix * vector, vector * matrix, matrix * matrix.
        if (a->back() != b->front()) return std::nullopt;
        Shape shape(a->begin(), a->end() - 1);
        shape.insert(shape.end(), b->begin() + 1, b->end());
        return shape;
      }
      if (!a->empty() && !b->empty() && *a != *b) return std::nullopt;
      return a->empty() ? b : a;
    }
    case ExprKind::If: return shapeOf(*e.children[1], scope);
    case ExprKind::Array: {
      if (e.children.empty()) return std::nullopt;
      if (e.iterators.size() == 1) {
        auto values = rangeValues(*e.iterators[0].range, scope.shapes);
        Scope inner = scope;
        inner.names[e.iterators[0].name] = "0.0";
        auto element = shapeOf(*e.children[0], inner);
        if (!values || !element) return std::nullopt;
        Shape shape{static_cast<long long>(values->size())};
        shape.insert(shape.end(), element->begin(), element->end());
        return shape;
      }
      if (!e.iterators.empty()) return std::nullopt;
      auto element = shapeOf(*e.children[0], scope);
      if (!element) return std::nullopt;
      Shape shape{static_cast<long long>(e.children.size())};
      shape.insert(shape.end(), element->begin(), element->end());
      return shape;
    }
    case ExprKind::Matrix:
      if (e.rows.empty()) return std::nullopt;
      return Shape{static_cast<long long>(e.rows.size()), static_cast<long long>(e.rows[0].size())};
    case ExprKind::Range: {
      auto values = rangeValues(e, scope.shapes);
      if (!values) return std::nullopt;
      return Shape{static_cast<long long>(values->size())};
    }
    case ExprKind::Call: {
      const std::string& name = e.path[0].name;
      if (!e.iterators.empty()) return Shape{};  // reductions
      static const std::set<std::string> reductions = {"sum", "product", "ndims", "scalar", "div", "mod", "rem", "atan2"};
      if (reductions.count(name) || ((name == "min" || name == "max") && e.children.size() == 1) || (name == "size" && e.children.size() == 2))
        return Shape{};
      if (name == "size") {
        auto shape = shapeOf(*e.children[0], scope);
        return shape ? std::optional<Shape>(Shape{static_cast<long long>(shape->size())}) : std::nullopt;
      }
      if (name == "transpose") {
        auto shape = shapeOf(*e.children[0], scope);
        if (!shape || shape->size() != 2) return std::nullopt;
        return Shape{(*shape)[1], (*shape)[0]};
      }
      if (name == "cross") return Shape{3};
      if (name == "zeros" || name == "ones" || name == "fill" || name == "identity") {
        Shape shape;
        for (std::size_t i = name == "fill" ? 1 : 0; i < e.children.size(); ++i) {
          auto n = flat::integerValue(*e.children[i], scope.shapes);
          if (!n) return std::nullopt;
          shape.push_back(*n);
        }
        if (name == "identity" && shape.size() == 1) shape.push_back(shape[0]);
        return shape;
      }
      if (functions_.count(name)) {
        const flat::Function& f = function(name);
        std::vector<Shape> arguments;
        for (const auto& c : e.children) {
          auto shape = shapeOf(*c, scope);
          if (!shape) return std::nullopt;
          arguments.push_back(*shape);
        }
        if (f.outputs.empty()) return Shape{};
        const flat::FunctionShapes shapes(f, arguments);
        return shapes.valid() ? shapes.of(f.outputs[0]) : std::nullopt;
      }
      // Element-wise built-ins (sin, abs, ...): the shape of their first argument.
      return e.children.empty() ? Shape{} : shapeOf(*e.children[0], scope);
    }
    default: return std::nullopt;
  }
}

std::vector<std::string> FunctionWriter::elements(const Expr& e, const Scope& scope) {
  auto unsupported = [&]() -> UnsupportedFunction {
    return {"the array expression " + ast::toString(e) + " in function '" + scope.function->name + "'"};
  };
  const auto shape = shapeOf(e, scope);
  if (!shape) throw unsupported();
  // A scalar that needs no arrays (a scalar product, an element of an array do).
  const bool arrayOperands = e.kind == ExprKind::Binary && (!shapeOf(*e.children[0], scope).value_or(Shape{}).empty() ||
                                                            !shapeOf(*e.children[1], scope).value_or(Shape{}).empty());
  const bool arrayElement = e.kind == ExprKind::Ref && scope.shapes.count(e.path[0].name);
  if (shape->empty() && !arrayOperands && !arrayElement) return {expression(e, scope)};
  switch (e.kind) {
    case ExprKind::Ref: {
      // Per dimension the 1-based indices taken: all of it for ':' (or a missing trailing
      // subscript), the values of a vector subscript, or one scalar subscript (computed at run time).
      const std::string& name = e.path[0].name;
      const Shape& dims = scope.shapes.at(name);
      const auto& subscripts = e.path[0].subscripts;
      std::vector<std::vector<std::string>> indices(dims.size());
      for (std::size_t k = 0; k < dims.size(); ++k) {
        if (k >= subscripts.size() || subscripts[k]->kind == ExprKind::Colon) {
          for (long long i = 1; i <= dims[k]; ++i) indices[k].push_back(std::to_string(i));
        } else if (subscripts[k]->kind == ExprKind::Integer) {
          indices[k].push_back(std::to_string(subscripts[k]->intValue));
        } else {
          for (const std::string& index : elements(*subscripts[k], scope))
            indices[k].push_back("static_cast<long>(" + index + ")");
        }
      }
      // Literal indices give a literal offset; the others are computed at run time.
      auto literal = [](const std::string& text) { return !text.empty() && std::all_of(text.begin(), text.end(), ::isdigit); };
      std::vector<std::string> result;
      std::vector<std::size_t> at(dims.size(), 0);
      for (bool more = true; more;) {
        std::string offset;
        long long fixed = 0, stride = 1;
        for (std::size_t k = dims.size(); k-- > 0;) {
          const std::string& index = indices[k][at[k]];
          if (literal(index)) fixed += (std::stoll(index) - 1) * stride;
          else offset += "(" + index + " - 1) * " + std::to_string(stride) + " + ";
          stride *= dims[k];
        }
        result.push_back(scope.names.at(name) + "[" + offset + std::to_string(fixed) + "]");
        more = false;
        for (std::size_t k = dims.size(); k-- > 0;) {
          if (++at[k] < indices[k].size()) {
            more = true;
            break;
          }
          at[k] = 0;
        }
      }
      return result;
    }
    case ExprKind::Unary: {
      std::vector<std::string> x = elements(*e.children[0], scope);
      for (auto& v : x) v = e.op == ast::Op::Neg ? "(-" + v + ")" : e.op == ast::Op::Not ? "(" + v + " != 0.0 ? 0.0 : 1.0)" : v;
      return x;
    }
    case ExprKind::Binary: {
      const Shape a = *shapeOf(*e.children[0], scope), b = *shapeOf(*e.children[1], scope);
      const std::vector<std::string> x = elements(*e.children[0], scope), y = elements(*e.children[1], scope);
      std::vector<std::string> result;
      if (e.op == ast::Op::Mul && !a.empty() && !b.empty()) {
        const long long inner = a.back(), rows = ast::product(a) / inner, columns = ast::product(b) / inner;
        for (long long i = 0; i < rows; ++i) {
          for (long long j = 0; j < columns; ++j) {
            std::string sum;
            for (long long k = 0; k < inner; ++k)
              sum += (k ? " + " : "") + x[static_cast<std::size_t>(i * inner + k)] + " * " + y[static_cast<std::size_t>(k * columns + j)];
            result.push_back("(" + sum + ")");
          }
        }
        return result;
      }
      const char* op = nullptr;
      switch (e.op) {
        case ast::Op::Add: case ast::Op::ElemAdd: op = " + "; break;
        case ast::Op::Sub: case ast::Op::ElemSub: op = " - "; break;
        case ast::Op::Mul: case ast::Op::ElemMul: op = " * "; break;
        case ast::Op::Div: case ast::Op::ElemDiv: op = " / "; break;
        default: break;
      }
      const std::size_t n = std::max(x.size(), y.size());
      for (std::size_t k = 0; k < n; ++k) {
        const std::string& u = x[x.size() == 1 ? 0 : k];
        const std::string& v = y[y.size() == 1 ? 0 : k];
        if (op) result.push_back("(" + u + op + v + ")");
        else if (e.op == ast::Op::Pow || e.op == ast::Op::ElemPow) result.push_back("std::pow(" + u + ", " + v + ")");
        else throw unsupported();
      }
      return result;
    }
    case ExprKind::If: {
      const std::string condition = expression(*e.children[0], scope);
      if (e.children.size() != 3) throw unsupported();
      const std::vector<std::string> a = elements(*e.children[1], scope), b = elements(*e.children[2], scope);
      std::vector<std::string> result;
      for (std::size_t k = 0; k < a.size(); ++k) result.push_back("(" + condition + " != 0.0 ? " + a[k] + " : " + b[std::min(k, b.size() - 1)] + ")");
      return result;
    }
    case ExprKind::Array: {
      std::vector<std::string> result;
      if (e.iterators.size() == 1) {
        for (long long value : *rangeValues(*e.iterators[0].range, scope.shapes)) {
          Scope inner = scope;
          inner.names[e.iterators[0].name] = std::to_string(value) + ".0";
          for (auto& v : elements(*e.children[0], inner)) result.push_back(std::move(v));
        }
        return result;
      }
      for (const auto& c : e.children)
        for (auto& v : elements(*c, scope)) result.push_back(std::move(v));
      return result;
    }
    case ExprKind::Matrix: {
      std::vector<std::string> result;
      for (const auto& row : e.rows)
        for (const auto& item : row) result.push_back(expression(*item, scope));
      return result;
    }
    case ExprKind::Range: {
      std::vector<std::string> result;
      for (long long v : *rangeValues(e, scope.shapes)) result.push_back(std::to_string(v) + ".0");
      return result;
    }
    case ExprKind::Call: {
      const std::string& name = e.path[0].name;
      std::vector<std::string> result;
      const long long count = ast::product(*shape);
      if (functions_.count(name)) {
        const std::string array = arrayCall(e, scope);
        for (long long k = 0; k < count; ++k) result.push_back(array + "[" + std::to_string(k) + "]");
        return result;
      }
      if (name == "zeros" || name == "ones" || name == "fill") {
        const std::string value = name == "fill" ? expression(*e.children[0], scope) : name == "ones" ? "1.0" : "0.0";
        return std::vector<std::string>(static_cast<std::size_t>(count), value);
      }
      if (name == "identity") {
        const long long n = (*shape)[0];
        for (long long k = 0; k < count; ++k) result.push_back(k / n == k % n ? "1.0" : "0.0");
        return result;
      }
      if (name == "transpose") {
        const std::vector<std::string> x = elements(*e.children[0], scope);
        const long long rows = (*shape)[0], columns = (*shape)[1];
        for (long long i = 0; i < rows; ++i)
          for (long long j = 0; j < columns; ++j) result.push_back(x[static_cast<std::size_t>(j * rows + i)]);
        return result;
      }
      if (name == "cross") {
        const std::vector<std::string> a = elements(*e.children[0], scope), b = elements(*e.children[1], scope);
        for (std::size_t i = 0; i < 3; ++i) {
          const std::size_t j = (i + 1) % 3, k = (i + 2) % 3;
          result.push_back("(" + a[j] + " * " + b[k] + " - " + a[k] + " * " + b[j] + ")");
        }
        return result;
      }
      // An element-wise built-in of one array argument.
      const std::uint32_t builtin = symbolic::builtinByName(name);
      if (builtin == symbolic::BuiltinCount || e.children.size() != 1) throw unsupported();
      for (const std::string& x : elements(*e.children[0], scope)) {
        auto text = builtinCall(builtin, {x});
        if (!text) throw unsupported();
        result.push_back("(" + *text + ")");
      }
      return result;
    }
    default: throw unsupported();
  }
}

// A scalar value that needs arrays: an element of an array, a scalar product, a reduction, size()
// and ndims(), a call with array arguments.
std::string FunctionWriter::element(const Expr& e, const Scope& scope) {
  auto unsupported = [&]() -> UnsupportedFunction {
    return {"the expression " + ast::toString(e) + " in function '" + scope.function->name + "'"};
  };
  if (e.kind == ExprKind::Ref || e.kind == ExprKind::Binary) {
    const std::vector<std::string> values = elements(e, scope);
    if (values.size() != 1 || !shapeOf(e, scope).value_or(Shape{1}).empty()) throw unsupported();
    return values[0];
  }
  if (e.kind != ExprKind::Call) throw unsupported();
  const std::string& name = e.path[0].name;
  if (functions_.count(name)) return arrayCall(e, scope) + "[0]";
  std::vector<std::string> values;
  if (e.iterators.size() == 1) {
    // sum(expr for i in range): one term per value of the range.
    auto range = rangeValues(*e.iterators[0].range, scope.shapes);
    if (!range) throw unsupported();
    for (long long value : *range) {
      Scope inner = scope;
      inner.names[e.iterators[0].name] = std::to_string(value) + ".0";
      values.push_back(expression(*e.children[0], inner));
    }
  } else if (!e.iterators.empty() || e.children.empty()) {
    throw unsupported();
  } else if (name == "size" || name == "ndims") {
    if (auto n = name == "size" ? flat::integerValue(e, scope.shapes) : std::optional<long long>(shapeOf(*e.children[0], scope).value_or(Shape{}).size()))
      return std::to_string(*n) + ".0";
    throw unsupported();
  } else {
    values = elements(*e.children[0], scope);
  }
  if (values.empty()) return name == "product" ? "1.0" : "0.0";
  if (name == "sum" || name == "product") {
    std::string text;
    for (const auto& v : values) text += (text.empty() ? "" : name == "sum" ? " + " : " * ") + v;
    return "(" + text + ")";
  }
  if (name == "min" || name == "max") {
    std::string text = values[0];
    for (std::size_t k = 1; k < values.size(); ++k) text = "std::f" + name + "(" + text + ", " + values[k] + ")";
    return text;
  }
  if (name == "scalar" && values.size() == 1) return values[0];
  throw unsupported();
}

// Calls the core of a user function, writing the arguments that are not whole arrays into
// temporaries first; returns the name of the array that holds the result.
std::string FunctionWriter::arrayCall(const Expr& e, const Scope& scope) {
  if (scope.prelude == nullptr)
    throw UnsupportedFunction{"the call " + ast::toString(e) + " with array values in a condition of function '" + scope.function->name + "'"};
  const flat::Function& f = function(e.path[0].name);
  std::vector<Shape> shapes;
  std::string arguments;
  for (const auto& c : e.children) {
    shapes.push_back(*shapeOf(*c, scope));
    const bool wholeArray = c->kind == ExprKind::Ref && c->path.size() == 1 && c->path[0].subscripts.empty() && scope.shapes.count(c->path[0].name);
    if (shapes.back().empty()) {
      arguments += expression(*c, scope) + ", ";
    } else if (wholeArray) {
      arguments += scope.names.at(c->path[0].name) + ", ";
    } else {
      const std::string argument = temporary();
      std::string list;
      for (const auto& v : elements(*c, scope)) list += (list.empty() ? "" : ", ") + v;
      *scope.prelude += "  const double " + argument + "[] = {" + list + "};\n";
      arguments += argument + ", ";
    }
  }
  if (shapes.size() < f.inputs.size())
    throw UnsupportedFunction{"a call of '" + f.name + "' with array arguments that leaves out the input '" + f.inputs[shapes.size()].name + "'"};
  const std::string coreName = core(f, shapes);
  const flat::FunctionShapes sizes(f, shapes);
  const std::string result = temporary();
  *scope.prelude += "  double " + result + "[" + std::to_string(std::max(1LL, ast::product(sizes.of(f.outputs[0]).value_or(Shape{})))) + "];\n  " +
                    coreName + "(" + arguments + result + ");\n";
  return result;
}

// x := expression, x[i] := expression or x[i, :] := expression of an array variable x: the values
// into a temporary first (the right side may read x), then element by element.
void FunctionWriter::arrayAssignment(const ast::Statement& s, const Scope& scope, const std::string& indent, std::string& out) {
  std::string prelude;
  Scope statement = scope;
  statement.prelude = &prelude;
  const std::vector<std::string> targets = elements(*s.lhs, statement);
  const std::vector<std::string> values = elements(*s.rhs, statement);
  if (values.size() != targets.size() && values.size() != 1)
    throw UnsupportedFunction{"the assignment " + ast::toString(*s.lhs) + " := " + ast::toString(*s.rhs) + " of " + std::to_string(values.size()) +
                              " values to " + std::to_string(targets.size()) + " elements in function '" + scope.function->name + "'"};
  if (!prelude.empty()) out += indent + "{\n" + prelude;
  const std::string inner = prelude.empty() ? indent : indent + "  ";
  if (targets.size() == 1) {
    out += inner + targets[0] + " = " + values[0] + ";\n";
  } else {
    const std::string buffer = temporary();
    std::string list;
    for (std::size_t k = 0; k < targets.size(); ++k) list += (k ? ", " : "") + values[values.size() == 1 ? 0 : k];
    out += inner + "{\n" + inner + "  const double " + buffer + "[] = {" + list + "};\n";
    for (std::size_t k = 0; k < targets.size(); ++k) out += inner + "  " + targets[k] + " = " + buffer + "[" + std::to_string(k) + "];\n";
    out += inner + "}\n";
  }
  if (!prelude.empty()) out += indent + "}\n";
}

}  // namespace vmt::codegen
