#include "instantiate/Evaluate.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "ast/Printer.h"

namespace vmt::instantiate {

using ast::Expr;
using ast::ExprKind;
using ast::Op;

Value Value::ofReal(double v) {
  Value value;
  value.kind = Kind::Real;
  value.real = v;
  return value;
}
Value Value::ofInteger(long long v) {
  Value value;
  value.kind = Kind::Integer;
  value.integer = v;
  return value;
}
Value Value::ofBoolean(bool v) {
  Value value;
  value.kind = Kind::Boolean;
  value.boolean = v;
  return value;
}
Value Value::ofString(std::string v) {
  Value value;
  value.kind = Kind::String;
  value.text = std::move(v);
  return value;
}
Value Value::ofArray(std::vector<Value> elements) {
  Value value;
  value.kind = Kind::Array;
  value.elements = std::move(elements);
  return value;
}

std::vector<long long> Value::dimensions() const {
  std::vector<long long> dims;
  const Value* v = this;
  while (v->kind == Kind::Array) {
    dims.push_back(static_cast<long long>(v->elements.size()));
    if (v->elements.empty()) break;
    v = &v->elements[0];
  }
  return dims;
}

std::string describe(const Value& value) { return ast::toString(toExpr(value, {})); }

ast::ExprPtr toExpr(const Value& value, const Span& span) {
  auto e = std::make_shared<Expr>();
  e->span = span;
  switch (value.kind) {
    case Value::Kind::Real:
      if (value.real < 0) {
        // A negative literal prints as a unary minus around a positive one.
        e->kind = ExprKind::Unary;
        e->op = Op::Neg;
        e->children.push_back(toExpr(Value::ofReal(-value.real), span));
      } else {
        e->kind = ExprKind::Real;
        e->realValue = value.real;
      }
      break;
    case Value::Kind::Integer:
      if (value.integer < 0) {
        e->kind = ExprKind::Unary;
        e->op = Op::Neg;
        e->children.push_back(toExpr(Value::ofInteger(-value.integer), span));
      } else {
        e->kind = ExprKind::Integer;
        e->intValue = value.integer;
      }
      break;
    case Value::Kind::Boolean:
      e->kind = ExprKind::Boolean;
      e->boolValue = value.boolean;
      break;
    case Value::Kind::String:
      e->kind = ExprKind::String;
      e->text = value.text;
      break;
    case Value::Kind::Enumeration: {
      e->kind = ExprKind::Ref;
      std::size_t start = 0;
      while (true) {
        std::size_t dot = value.text.find('.', start);
        e->path.push_back({value.text.substr(start, dot - start), {}});
        if (dot == std::string::npos) break;
        start = dot + 1;
      }
      break;
    }
    case Value::Kind::Array:
      e->kind = ExprKind::Array;
      for (const Value& element : value.elements) e->children.push_back(toExpr(element, span));
      break;
  }
  return e;
}

ast::ExprPtr substituteEnd(const ast::ExprPtr& expr, long long size) {
  if (!expr) return expr;
  if (expr->kind == ExprKind::End) {
    auto literal = std::make_shared<Expr>();
    literal->kind = ExprKind::Integer;
    literal->intValue = size;
    literal->span = expr->span;
    return literal;
  }
  if (expr->kind == ExprKind::Ref) return expr;
  auto copy = std::make_shared<Expr>(*expr);
  for (auto& child : copy->children) child = substituteEnd(child, size);
  for (auto& row : copy->rows) {
    for (auto& item : row) item = substituteEnd(item, size);
  }
  for (auto& arg : copy->namedArgs) arg.value = substituteEnd(arg.value, size);
  return copy;
}

namespace {

[[noreturn]] void fail(const Expr& at, std::string message) { throw EvaluationError{at.span, std::move(message)}; }

double requireReal(const Expr& at, const Value& v) {
  if (!v.isNumeric()) fail(at, "expected a number, got " + describe(v));
  return v.asReal();
}

long long requireInteger(const Expr& at, const Value& v) {
  if (v.kind == Value::Kind::Integer || v.kind == Value::Kind::Enumeration) return v.integer;
  if (v.kind == Value::Kind::Real && v.real == std::floor(v.real) && std::abs(v.real) < 9e15)
    return static_cast<long long>(v.real);
  fail(at, "expected an Integer, got " + describe(v));
}

bool requireBoolean(const Expr& at, const Value& v) {
  if (v.kind != Value::Kind::Boolean) fail(at, "expected a Boolean, got " + describe(v));
  return v.boolean;
}

void flattenInto(const Value& v, std::vector<Value>& out) {
  if (v.kind == Value::Kind::Array) {
    for (const Value& e : v.elements) flattenInto(e, out);
  } else {
    out.push_back(v);
  }
}

Value arithmetic(const Expr& at, Op op, const Value& a, const Value& b) {
  if (a.kind == Value::Kind::String && b.kind == Value::Kind::String && (op == Op::Add || op == Op::ElemAdd))
    return Value::ofString(a.text + b.text);
  bool integers = a.kind == Value::Kind::Integer && b.kind == Value::Kind::Integer;
  switch (op) {
    case Op::Add: case Op::ElemAdd:
      return integers ? Value::ofInteger(a.integer + b.integer) : Value::ofReal(requireReal(at, a) + requireReal(at, b));
    case Op::Sub: case Op::ElemSub:
      return integers ? Value::ofInteger(a.integer - b.integer) : Value::ofReal(requireReal(at, a) - requireReal(at, b));
    case Op::Mul: case Op::ElemMul:
      return integers ? Value::ofInteger(a.integer * b.integer) : Value::ofReal(requireReal(at, a) * requireReal(at, b));
    case Op::Div: case Op::ElemDiv: {
      double divisor = requireReal(at, b);
      if (divisor == 0) fail(at, "division by zero");
      return Value::ofReal(requireReal(at, a) / divisor);
    }
    case Op::Pow: case Op::ElemPow:
      return Value::ofReal(std::pow(requireReal(at, a), requireReal(at, b)));
    default: break;
  }
  fail(at, "operator cannot be evaluated");
}

int compare(const Expr& at, const Value& a, const Value& b) {
  if (a.kind == Value::Kind::String && b.kind == Value::Kind::String) return a.text.compare(b.text);
  if (a.kind == Value::Kind::Boolean && b.kind == Value::Kind::Boolean) return int(a.boolean) - int(b.boolean);
  if (a.kind == Value::Kind::Enumeration && b.kind == Value::Kind::Enumeration)
    return a.integer < b.integer ? -1 : a.integer > b.integer ? 1 : 0;
  double x = requireReal(at, a), y = requireReal(at, b);
  return x < y ? -1 : x > y ? 1 : 0;
}

// Applies a scalar function element-wise over arrays.
Value mapElements(const Value& v, const std::function<Value(const Value&)>& f) {
  if (v.kind != Value::Kind::Array) return f(v);
  std::vector<Value> out;
  out.reserve(v.elements.size());
  for (const Value& e : v.elements) out.push_back(mapElements(e, f));
  return Value::ofArray(std::move(out));
}

Value filled(const std::vector<long long>& dims, std::size_t from, const Value& element) {
  if (from == dims.size()) return element;
  std::vector<Value> out(static_cast<std::size_t>(std::max(0LL, dims[from])), filled(dims, from + 1, element));
  return Value::ofArray(std::move(out));
}

Value range(const Expr& at, const Value& start, const Value* step, const Value& stop) {
  std::vector<Value> out;
  bool integers = start.kind == Value::Kind::Integer && stop.kind == Value::Kind::Integer &&
                  (!step || step->kind == Value::Kind::Integer);
  if (integers) {
    long long inc = step ? step->integer : 1;
    if (inc == 0) fail(at, "range step must not be zero");
    long long count = inc > 0 ? (stop.integer - start.integer) / inc + 1 : (start.integer - stop.integer) / -inc + 1;
    if (count > 100000000) fail(at, "range has more than 10^8 elements");
    for (long long i = 0; i < count; ++i) out.push_back(Value::ofInteger(start.integer + i * inc));
  } else if (start.kind == Value::Kind::Enumeration && stop.kind == Value::Kind::Enumeration && !step) {
    // E.a:E.c is the literals from a to c in declaration order (MLS 3.4.4.1).
    if (start.enumeration != stop.enumeration) fail(at, "the ends of an enumeration range are of different types");
    const std::string type = start.text.substr(0, start.text.rfind('.') + 1);
    for (long long k = start.integer; k <= stop.integer; ++k) {
      Value literal = start;
      literal.integer = k;
      literal.text = type + start.enumeration->literals[static_cast<std::size_t>(k - 1)].name;
      out.push_back(std::move(literal));
    }
  } else {
    double a = requireReal(at, start), b = requireReal(at, stop), inc = step ? requireReal(at, *step) : 1.0;
    if (inc == 0) fail(at, "range step must not be zero");
    long long count = static_cast<long long>(std::floor((b - a) / inc + 1e-10)) + 1;
    if (count > 100000000) fail(at, "range has more than 10^8 elements");
    for (long long i = 0; i < count; ++i) out.push_back(Value::ofReal(a + static_cast<double>(i) * inc));
  }
  return Value::ofArray(std::move(out));
}

const std::map<std::string, double (*)(double)>& realFunctions() {
  static const std::map<std::string, double (*)(double)> table = {
      {"sqrt", [](double x) { return std::sqrt(x); }},   {"sin", [](double x) { return std::sin(x); }},
      {"cos", [](double x) { return std::cos(x); }},     {"tan", [](double x) { return std::tan(x); }},
      {"asin", [](double x) { return std::asin(x); }},   {"acos", [](double x) { return std::acos(x); }},
      {"atan", [](double x) { return std::atan(x); }},   {"sinh", [](double x) { return std::sinh(x); }},
      {"cosh", [](double x) { return std::cosh(x); }},   {"tanh", [](double x) { return std::tanh(x); }},
      {"exp", [](double x) { return std::exp(x); }},     {"log", [](double x) { return std::log(x); }},
      {"log10", [](double x) { return std::log10(x); }},
  };
  return table;
}

}  // namespace

Value Evaluator::evaluate(const Expr& e) {
  switch (e.kind) {
    case ExprKind::Real: return Value::ofReal(e.realValue);
    case ExprKind::Integer: return Value::ofInteger(e.intValue);
    case ExprKind::Boolean: return Value::ofBoolean(e.boolValue);
    case ExprKind::String: return Value::ofString(e.text);
    case ExprKind::Ref: return evaluateRef(e);
    case ExprKind::Unary: {
      Value v = evaluate(*e.children[0]);
      switch (e.op) {
        case Op::Not:
          return mapElements(v, [&](const Value& x) { return Value::ofBoolean(!requireBoolean(e, x)); });
        case Op::Neg:
          return mapElements(v, [&](const Value& x) {
            return x.kind == Value::Kind::Integer ? Value::ofInteger(-x.integer) : Value::ofReal(-requireReal(e, x));
          });
        default: return v;
      }
    }
    case ExprKind::Binary: {
      if (e.op == Op::And || e.op == Op::Or) {
        bool a = requireBoolean(e, evaluate(*e.children[0]));
        if (e.op == Op::And && !a) return Value::ofBoolean(false);
        if (e.op == Op::Or && a) return Value::ofBoolean(true);
        return Value::ofBoolean(requireBoolean(e, evaluate(*e.children[1])));
      }
      return binary(e, evaluate(*e.children[0]), evaluate(*e.children[1]));
    }
    case ExprKind::If:
      for (std::size_t i = 0; i + 1 < e.children.size(); i += 2) {
        if (requireBoolean(*e.children[i], evaluate(*e.children[i]))) return evaluate(*e.children[i + 1]);
      }
      return evaluate(*e.children.back());
    case ExprKind::Array: {
      if (!e.iterators.empty()) return iterate(e, 0, [&] { return evaluate(*e.children[0]); });
      std::vector<Value> out;
      for (const auto& child : e.children) out.push_back(evaluate(*child));
      return Value::ofArray(std::move(out));
    }
    case ExprKind::Matrix: {
      std::vector<Value> rows;
      for (const auto& row : e.rows) {
        // [a, b] concatenates along the second dimension; scalars are 1x1.
        std::vector<Value> parts;
        for (const auto& item : row) parts.push_back(evaluate(*item));
        std::size_t height = 1;
        for (const Value& p : parts) {
          if (p.kind == Value::Kind::Array && p.elements.size() > 0 && p.elements[0].kind == Value::Kind::Array)
            height = p.elements.size();
        }
        std::vector<std::vector<Value>> block(height);
        for (const Value& p : parts) {
          if (p.kind != Value::Kind::Array) {
            if (height != 1) fail(e, "matrix row has parts of different heights");
            block[0].push_back(p);
          } else if (p.elements.empty() || p.elements[0].kind != Value::Kind::Array) {
            if (height != 1) fail(e, "matrix row has parts of different heights");
            for (const Value& x : p.elements) block[0].push_back(x);
          } else {
            if (p.elements.size() != height) fail(e, "matrix row has parts of different heights");
            for (std::size_t r = 0; r < height; ++r) {
              for (const Value& x : p.elements[r].elements) block[r].push_back(x);
            }
          }
        }
        for (auto& r : block) rows.push_back(Value::ofArray(std::move(r)));
      }
      std::size_t width = rows.empty() ? 0 : rows[0].elements.size();
      for (const Value& r : rows) {
        if (r.elements.size() != width) fail(e, "matrix rows have different lengths");
      }
      return Value::ofArray(std::move(rows));
    }
    case ExprKind::Range: {
      Value start = evaluate(*e.children[0]);
      if (e.children.size() == 3) {
        Value step = evaluate(*e.children[1]);
        return range(e, start, &step, evaluate(*e.children[2]));
      }
      return range(e, start, nullptr, evaluate(*e.children[1]));
    }
    case ExprKind::End:
      if (endStack_.empty() || endStack_.back().empty()) fail(e, "'end' outside of a subscript");
      return Value::ofInteger(endStack_.back()[0]);
    case ExprKind::Call: return evaluateCall(e);
    case ExprKind::Colon:
    case ExprKind::Tuple: break;
  }
  fail(e, "expression cannot be evaluated");
}

Value Evaluator::evaluateRef(const Expr& ref) {
  for (auto it = iterators_.rbegin(); it != iterators_.rend(); ++it) {
    if (ref.path.size() == 1 && ref.path[0].name == it->first && ref.path[0].subscripts.empty()) return it->second;
  }
  const ast::RefPart& last = ref.path.back();
  if (last.subscripts.empty()) return evaluateRef_(ref);
  Expr base = ref;
  base.path.back().subscripts.clear();
  Value value = evaluateRef_(base);
  std::vector<long long> dims = value.dimensions();
  if (last.subscripts.size() > dims.size()) fail(ref, "too many subscripts for " + ast::toString(base.path));

  // Select along each subscripted dimension in turn.
  std::function<Value(const Value&, std::size_t)> select = [&](const Value& v, std::size_t level) -> Value {
    if (level == last.subscripts.size()) return v;
    const Expr& sub = *last.subscripts[level];
    if (sub.kind == ExprKind::Colon) {
      std::vector<Value> out;
      for (const Value& element : v.elements) out.push_back(select(element, level + 1));
      return Value::ofArray(std::move(out));
    }
    endStack_.push_back({static_cast<long long>(v.elements.size())});
    Value index = evaluate(sub);
    endStack_.pop_back();
    auto pick = [&](const Value& i) -> Value {
      long long k = requireInteger(sub, i);
      if (k < 1 || k > static_cast<long long>(v.elements.size()))
        fail(sub, "subscript " + std::to_string(k) + " is out of bounds 1.." + std::to_string(v.elements.size()));
      return select(v.elements[static_cast<std::size_t>(k - 1)], level + 1);
    };
    if (index.kind == Value::Kind::Array) {
      std::vector<Value> out;
      for (const Value& i : index.elements) out.push_back(pick(i));
      return Value::ofArray(std::move(out));
    }
    return pick(index);
  };
  return select(value, 0);
}

Value Evaluator::binary(const Expr& e, const Value& a, const Value& b) {
  switch (e.op) {
    case Op::Less: case Op::LessEq: case Op::Greater: case Op::GreaterEq: case Op::Equal: case Op::NotEqual: {
      int c = compare(e, a, b);
      bool r = e.op == Op::Less ? c < 0 : e.op == Op::LessEq ? c <= 0 : e.op == Op::Greater ? c > 0
             : e.op == Op::GreaterEq ? c >= 0 : e.op == Op::Equal ? c == 0 : c != 0;
      return Value::ofBoolean(r);
    }
    default: break;
  }
  bool arrayA = a.kind == Value::Kind::Array, arrayB = b.kind == Value::Kind::Array;
  if (!arrayA && !arrayB) return arithmetic(e, e.op, a, b);
  bool elementWise = e.op == Op::ElemAdd || e.op == Op::ElemSub || e.op == Op::ElemMul || e.op == Op::ElemDiv ||
                     e.op == Op::ElemPow || e.op == Op::Add || e.op == Op::Sub;
  if (e.op == Op::Mul && arrayA && arrayB) {
    // Matrix/vector products per MLS 10.6.4.
    auto dimsA = a.dimensions(), dimsB = b.dimensions();
    auto at = [](const Value& m, std::size_t i, std::size_t j) -> const Value& { return m.elements[i].elements[j]; };
    if (dimsA.size() == 1 && dimsB.size() == 1) {
      if (dimsA[0] != dimsB[0]) fail(e, "vector lengths differ in scalar product");
      Value sum = Value::ofInteger(0);
      for (std::size_t i = 0; i < a.elements.size(); ++i) sum = arithmetic(e, Op::Add, sum, arithmetic(e, Op::Mul, a.elements[i], b.elements[i]));
      return sum;
    }
    if (dimsA.size() == 2 && dimsB.size() == 1) {
      if (dimsA[1] != dimsB[0]) fail(e, "matrix-vector dimensions differ");
      std::vector<Value> out;
      for (std::size_t i = 0; i < a.elements.size(); ++i) {
        Value sum = Value::ofInteger(0);
        for (std::size_t k = 0; k < b.elements.size(); ++k) sum = arithmetic(e, Op::Add, sum, arithmetic(e, Op::Mul, at(a, i, k), b.elements[k]));
        out.push_back(sum);
      }
      return Value::ofArray(std::move(out));
    }
    if (dimsA.size() == 2 && dimsB.size() == 2) {
      if (dimsA[1] != dimsB[0]) fail(e, "matrix dimensions differ in product");
      std::vector<Value> rows;
      for (std::size_t i = 0; i < a.elements.size(); ++i) {
        std::vector<Value> row;
        for (std::size_t j = 0; j < static_cast<std::size_t>(dimsB[1]); ++j) {
          Value sum = Value::ofInteger(0);
          for (std::size_t k = 0; k < b.elements.size(); ++k) sum = arithmetic(e, Op::Add, sum, arithmetic(e, Op::Mul, at(a, i, k), at(b, k, j)));
          row.push_back(sum);
        }
        rows.push_back(Value::ofArray(std::move(row)));
      }
      return Value::ofArray(std::move(rows));
    }
    fail(e, "unsupported array product");
  }
  if (!elementWise && !(e.op == Op::Mul || e.op == Op::Div || (e.op == Op::Pow && !arrayB)))
    fail(e, "operator cannot be applied to arrays");
  if (arrayA && arrayB) {
    if (a.elements.size() != b.elements.size()) fail(e, "array sizes differ");
    std::vector<Value> out;
    for (std::size_t i = 0; i < a.elements.size(); ++i) out.push_back(binary(e, a.elements[i], b.elements[i]));
    return Value::ofArray(std::move(out));
  }
  if ((e.op == Op::Add || e.op == Op::Sub)) fail(e, "cannot add an array and a scalar; use .+ or .-");
  const Value& array = arrayA ? a : b;
  std::vector<Value> out;
  for (const Value& x : array.elements) out.push_back(arrayA ? binary(e, x, b) : binary(e, a, x));
  return Value::ofArray(std::move(out));
}

Value Evaluator::iterate(const Expr& e, std::size_t iterator, const std::function<Value()>& body) {
  if (iterator == e.iterators.size()) return body();
  Value rangeValue = evaluate(*e.iterators[iterator].range);
  if (rangeValue.kind != Value::Kind::Array) fail(e, "iteration range is not an array");
  std::vector<Value> out;
  for (const Value& v : rangeValue.elements) {
    iterators_.emplace_back(e.iterators[iterator].name, v);
    out.push_back(iterate(e, iterator + 1, body));
    iterators_.pop_back();
  }
  return Value::ofArray(std::move(out));
}

Value Evaluator::evaluateCall(const Expr& call) {
  if (call.path.size() != 1) fail(call, "function '" + ast::toString(call.path) + "' cannot be evaluated at compile time");
  const std::string& name = call.path[0].name;
  auto arg = [&](std::size_t i) -> const Expr& {
    if (i >= call.children.size()) fail(call, "'" + name + "' needs more arguments");
    return *call.children[i];
  };
  auto value = [&](std::size_t i) { return evaluate(arg(i)); };

  if (!call.iterators.empty()) {
    // Reductions: sum(e for i in r), product, min, max.
    Value all = iterate(call, 0, [&] { return evaluate(arg(0)); });
    std::vector<Value> items;
    flattenInto(all, items);
    Value array = Value::ofArray(std::move(items));
    if (name == "sum" || name == "product") {
      Value acc = Value::ofInteger(name == "sum" ? 0 : 1);
      for (const Value& x : array.elements) acc = arithmetic(call, name == "sum" ? Op::Add : Op::Mul, acc, x);
      return acc;
    }
    if (name == "min" || name == "max") {
      if (array.elements.empty()) fail(call, "reduction over an empty range");
      Value best = array.elements[0];
      for (const Value& x : array.elements) {
        int c = compare(call, x, best);
        if ((name == "min" && c < 0) || (name == "max" && c > 0)) best = x;
      }
      return best;
    }
    fail(call, "reduction '" + name + "' cannot be evaluated");
  }

  if (auto f = realFunctions().find(name); f != realFunctions().end()) {
    return mapElements(value(0), [&](const Value& x) { return Value::ofReal(f->second(requireReal(call, x))); });
  }
  if (name == "abs") {
    return mapElements(value(0), [&](const Value& x) {
      return x.kind == Value::Kind::Integer ? Value::ofInteger(std::llabs(x.integer)) : Value::ofReal(std::abs(requireReal(call, x)));
    });
  }
  if (name == "sign") return Value::ofInteger([](double x) { return (x > 0) - (x < 0); }(requireReal(call, value(0))));
  if (name == "atan2") return Value::ofReal(std::atan2(requireReal(call, value(0)), requireReal(call, value(1))));
  if (name == "integer" || name == "floor" || name == "ceil") {
    double x = requireReal(call, value(0));
    double r = name == "ceil" ? std::ceil(x) : std::floor(x);
    return name == "integer" ? Value::ofInteger(static_cast<long long>(r)) : Value::ofReal(r);
  }
  if (name == "div" || name == "mod" || name == "rem") {
    Value a = value(0), b = value(1);
    if (a.kind == Value::Kind::Integer && b.kind == Value::Kind::Integer) {
      if (b.integer == 0) fail(call, "division by zero in " + name);
      if (name == "div") return Value::ofInteger(a.integer / b.integer);
      if (name == "rem") return Value::ofInteger(a.integer % b.integer);
      long long m = a.integer % b.integer;
      if (m != 0 && ((m < 0) != (b.integer < 0))) m += b.integer;
      return Value::ofInteger(m);
    }
    double x = requireReal(call, a), y = requireReal(call, b);
    if (y == 0) fail(call, "division by zero in " + name);
    if (name == "div") return Value::ofReal(std::trunc(x / y));
    if (name == "rem") return Value::ofReal(x - std::trunc(x / y) * y);
    return Value::ofReal(x - std::floor(x / y) * y);
  }
  if (name == "min" || name == "max" || name == "sum" || name == "product") {
    std::vector<Value> items;
    if (call.children.size() == 2 && (name == "min" || name == "max")) {
      items = {value(0), value(1)};
    } else {
      flattenInto(value(0), items);
    }
    if (name == "sum" || name == "product") {
      Value acc = Value::ofInteger(name == "sum" ? 0 : 1);
      for (const Value& x : items) acc = arithmetic(call, name == "sum" ? Op::Add : Op::Mul, acc, x);
      return acc;
    }
    if (items.empty()) fail(call, name + " of an empty array");
    Value best = items[0];
    for (const Value& x : items) {
      int c = compare(call, x, best);
      if ((name == "min" && c < 0) || (name == "max" && c > 0)) best = x;
    }
    return best;
  }
  if (name == "size" || name == "ndims") {
    const Expr& a = arg(0);
    std::vector<long long> dims;
    if (a.kind == ExprKind::Ref) {
      auto known = dimensionsOf_(a);
      if (!known) dims = evaluate(a).dimensions();
      else dims = *known;
    } else {
      dims = evaluate(a).dimensions();
    }
    if (name == "ndims") return Value::ofInteger(static_cast<long long>(dims.size()));
    if (call.children.size() == 1) {
      std::vector<Value> out;
      for (long long d : dims) out.push_back(Value::ofInteger(d));
      return Value::ofArray(std::move(out));
    }
    long long k = requireInteger(arg(1), value(1));
    if (k < 1 || k > static_cast<long long>(dims.size())) fail(call, "size dimension out of range");
    return Value::ofInteger(dims[static_cast<std::size_t>(k - 1)]);
  }
  if (name == "zeros" || name == "ones" || name == "fill") {
    std::size_t first = name == "fill" ? 1 : 0;
    std::vector<long long> dims;
    for (std::size_t i = first; i < call.children.size(); ++i) dims.push_back(requireInteger(arg(i), value(i)));
    Value element = name == "fill" ? value(0) : Value::ofInteger(name == "ones" ? 1 : 0);
    return filled(dims, 0, element);
  }
  if (name == "identity") {
    long long n = requireInteger(arg(0), value(0));
    std::vector<Value> rows;
    for (long long i = 0; i < n; ++i) {
      std::vector<Value> row;
      for (long long j = 0; j < n; ++j) row.push_back(Value::ofInteger(i == j ? 1 : 0));
      rows.push_back(Value::ofArray(std::move(row)));
    }
    return Value::ofArray(std::move(rows));
  }
  if (name == "scalar") {
    std::vector<Value> items;
    flattenInto(value(0), items);
    if (items.size() != 1) fail(call, "scalar() needs an array with exactly one element");
    return items[0];
  }
  if (name == "vector") {
    std::vector<Value> items;
    flattenInto(value(0), items);
    return Value::ofArray(std::move(items));
  }
  if (name == "String") {
    Value v = value(0);
    if (v.kind == Value::Kind::Integer) return Value::ofString(std::to_string(v.integer));
    if (v.kind == Value::Kind::Boolean) return Value::ofString(v.boolean ? "true" : "false");
    if (v.kind == Value::Kind::Real) return Value::ofString(ast::formatReal(v.real));
    // An enumeration value converts to its literal's name, without the type (MLS 4.9.5.2).
    if (v.kind == Value::Kind::Enumeration) return Value::ofString(v.text.substr(v.text.rfind('.') + 1));
    return Value::ofString(v.text);
  }
  if (name == "Integer") {
    // Integer(E.c) is the literal's position in its enumeration (MLS 4.9.5.2).
    Value v = value(0);
    if (v.kind != Value::Kind::Enumeration) fail(arg(0), "Integer() needs an enumeration value, got " + describe(v));
    return Value::ofInteger(v.integer);
  }
  if (name == "noEvent" || name == "smooth") return value(name == "smooth" ? 1 : 0);
  fail(call, "function '" + name + "' cannot be evaluated at compile time");
}

}  // namespace vmt::instantiate
