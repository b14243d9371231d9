#include "codegen/Generator.h"

#include <algorithm>
#include <set>
#include <sstream>

namespace vmt::codegen {

void Generator::optionalJacobian(std::ostream& out, void (Generator::*generateJacobian)(std::ostream&), const char* what) {
  std::ostringstream code;
  try {
    (this->*generateJacobian)(code);
    out << code.str();
  } catch (const symbolic::DifferentiationError& e) {
    expandedLocal_.clear();
    out << "  // No " << what << ": " << e.message << ".\n";
  } catch (const Unsupported& u) {
    expandedLocal_.clear();
    out << "  // No " << what << ": " << u.message << ".\n";
  }
}

Generator::SolverSlots Generator::solverSlots() const {
  SolverSlots slots;
  for (std::size_t u = 0; u < r_.nodes.size(); ++u) {
    const auto& node = r_.nodes[u];
    if (layout_.ySlot[u] >= 0) slots.y[{node.variable, node.order}] = layout_.ySlot[u];
    if (layout_.ypSlot[u] >= 0) slots.yp[{node.variable, node.order}] = layout_.ypSlot[u];
  }
  return slots;
}

NodeId Generator::expand(NodeId id, const Expansion& expanded) {
  return g_.substitute(id, [&](std::uint32_t v, std::uint32_t order) {
    auto it = expanded.find({v, order});
    return it != expanded.end() ? it->second : g_.variable(v, order);
  });
}

Generator::Expansion Generator::expandLocals() {
  Expansion expanded;
  for (std::size_t k = 0; k < layout_.locals.size(); ++k) {
    const auto& node = r_.nodes[static_cast<std::size_t>(layout_.locals[k].node)];
    const NodeId value = expand(layout_.locals[k].solution, expanded);
    expanded[{node.variable, node.order}] = value;
    if (!isLeaf(value)) expandedLocal_.emplace(value, static_cast<int>(k));
  }
  // Held relations keep their index when their operands are expanded.
  for (std::size_t k = 0; k < crossings_.size(); ++k) crossingOf_.emplace(expand(crossings_[k], expanded), static_cast<int>(k));
  return expanded;
}

Generator::Partials Generator::partials(NodeId residual, const SolverSlots& slots, const Expansion& expanded) {
  Partials result;
  for (const auto& [variable, derivative] : g_.gradient(expand(residual, expanded))) {
    if (derivative == dae::kNoNode || g_.isConstant(derivative, 0)) continue;
    if (auto it = slots.y.find(variable); it != slots.y.end()) result.y[it->second] = derivative;
    if (auto it = slots.yp.find(variable); it != slots.yp.end()) result.yp[it->second] = derivative;
  }
  return result;
}

void Generator::jacobianRows(std::ostream& out, const Columns& columns, std::size_t count) const {
  out << "    static const std::vector<int> kRows = [] {\n"
      << "      std::vector<int> rows(" << std::max<std::size_t>(1, count) << ");\n"
      << "      struct {\n        int operator[](int i) const { return i; }\n      } row;\n"
      << "      (void)row;\n";
  RowWriter writer;
  std::size_t k = 0;
  for (const auto& column : columns) {
    for (const auto& e : column) writer.add({{"rows[" + std::to_string(k++) + "] = row[" + std::to_string(e.row) + "];"}, ""});
  }
  writer.write(out, "      ");
  out << "      return rows;\n    }();\n    return kRows.data();\n  }\n";
}

void Generator::writeJacobian(std::ostream& out, const JacobianMethods& methods, const Columns& columns) {
  std::vector<Assignment> values;
  std::string starts = "0";
  for (std::size_t j = 0; j < columns.size(); ++j) {
    for (const Entry& e : columns[j]) {
      values.push_back({"values[" + std::to_string(values.size()) + "]", e.value,
                        "d " + methods.rowName + std::to_string(e.row) + " / d " + methods.columnName + std::to_string(j),
                        dae::kNoNode, {}, e.timesCj});
    }
    starts += ", " + std::to_string(values.size());
  }
  out << "  bool " << methods.has << "() const override { return true; }\n"
      << "  std::size_t " << methods.nonZeros << "() const override { return " << values.size() << "; }\n"
      << "  const int* " << methods.columnStarts << "() const override {\n    static constexpr int kStarts[] = {" << starts
      << "};\n    return kStarts;\n  }\n"
      << "  const int* " << methods.rows << "() const override {\n";
  jacobianRows(out, columns, values.size());
  out << "  int " << methods.evaluate << "(ModelData& data, double t, const double* y, const double* yp, " << methods.parameters
      << "double* values) const override {\n"
      << "    (void)data; (void)t; (void)y; (void)yp; " << methods.unusedParameters << "(void)values;\n";
  if (!values.empty()) {
    out << readData(true);
    statements(out, values);
  }
  out << "    return 0;\n  }\n";
}

void Generator::jacobian(std::ostream& out) {
  const SolverSlots slots = solverSlots();
  const auto expanded = expandLocals();
  Columns columns(static_cast<std::size_t>(layout_.slots));
  for (std::size_t i = 0; i < layout_.rows.size(); ++i) {
    const Partials d = partials(r_.equations[static_cast<std::size_t>(layout_.rows[i])].residual, slots, expanded);
    std::set<int> touched;
    for (const auto& entry : d.y) touched.insert(entry.first);
    for (const auto& entry : d.yp) touched.insert(entry.first);
    for (int slot : touched) {
      auto dy = d.y.find(slot);
      auto dyp = d.yp.find(slot);
      columns[static_cast<std::size_t>(slot)].push_back(
          {static_cast<int>(i), dy != d.y.end() ? dy->second : g_.constant(0), dyp != d.yp.end() ? dyp->second : dae::kNoNode});
    }
  }
  writeJacobian(out, {"hasJacobian", "jacobianNonZeros", "jacobianColumnStarts", "jacobianRows", "jacobian", "double cj, ", "(void)cj; ", "r", "y"},
                columns);
  expandedLocal_.clear();
}

void Generator::initialJacobian(std::ostream& out) {
  const SolverSlots slots = solverSlots();
  const auto expanded = expandLocals();
  Columns columns(static_cast<std::size_t>(layout_.slots + layout_.states));
  auto add = [&](int row, NodeId residual) {
    const Partials d = partials(residual, slots, expanded);
    for (const auto& [slot, value] : d.y) columns[static_cast<std::size_t>(slot)].push_back({row, value, dae::kNoNode});
    for (const auto& [slot, value] : d.yp) columns[static_cast<std::size_t>(layout_.slots + slot)].push_back({row, value, dae::kNoNode});
  };
  for (std::size_t i = 0; i < layout_.rows.size(); ++i) add(static_cast<int>(i), r_.equations[static_cast<std::size_t>(layout_.rows[i])].residual);
  const auto& conditions = a_.initialization.conditions;
  for (std::size_t i = 0; i < conditions.size(); ++i) add(layout_.slots + static_cast<int>(i), conditions[i].residual);
  writeJacobian(out,
                {"hasInitialJacobian", "initialJacobianNonZeros", "initialJacobianColumnStarts", "initialJacobianRows", "initialJacobian",
                 "", "", "g", "z"},
                columns);
  expandedLocal_.clear();
}

}  // namespace vmt::codegen
