#include "codegen/Generator.h"

namespace vmt::codegen {

void Generator::stateSets(std::ostream& out) const {
  const auto& sets = r_.stateSets;
  if (sets.empty()) return;
  std::string tables;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const auto& set = sets[k];
    tables += "    static constexpr std::size_t kSlots" + std::to_string(k) + "[] = {";
    for (std::size_t i = 0; i < set.states.size(); ++i)
      tables += (i ? ", " : "") + std::to_string(layout_.ySlot[static_cast<std::size_t>(r_.node(set.states[i], 0))]);
    std::string names, weights;
    for (std::size_t j = 0; j < set.candidates.size(); ++j) {
      const auto& x = r_.nodes[static_cast<std::size_t>(r_.nodes[static_cast<std::size_t>(set.candidates[j])].integral)];
      names += (j ? ", " : "") + quoted(d_.variableName(x.variable, x.order));
      // The static choice's preferences (index_reduce): derivatives and stateSelect = avoid
      // rather dummies, each by a factor of 10 in the pivoting.
      const bool avoid = d_.variables[x.variable].stateSelect == dae::StateSelect::Avoid;
      weights += (j ? ", " : "") + literal((x.order > 0 ? kDummyPreference : 1.0) * (avoid ? kDummyPreference : 1.0));
    }
    tables += "};\n    static const char* const kNames" + std::to_string(k) + "[] = {" + names + "};\n    static constexpr double kWeights" +
              std::to_string(k) + "[] = {" + weights + "};\n";
  }
  out << "  std::size_t stateSetCount() const override { return " << sets.size() << "; }\n"
      << "  const vmt::runtime::StateSetInfo* stateSets() const override {\n" << tables
      << "    static const vmt::runtime::StateSetInfo kSets[] = {\n";
  for (std::size_t k = 0; k < sets.size(); ++k) {
    out << "      {" << sets[k].candidates.size() << ", " << sets[k].constraints.size() << ", " << parameterSlot_[sets[k].firstSelection] << ", kSlots" << k
        << ", kNames" << k << ", kWeights" << k << "},\n";
  }
  out << "    };\n    return kSets;\n  }\n";
  // Evaluated after every solver step: each case computes only the explicit unknowns its
  // expressions need, not all of locals().
  auto method = [&](const std::string& signature, auto&& assignmentsOf) {
    out << "  void " << signature << " const override {\n"
        << "    (void)t; (void)y; (void)yp;\n" << readData(false) << "    double* w = data.work;\n    (void)w;\n    switch (set) {\n";
    for (std::size_t k = 0; k < sets.size(); ++k) {
      out << "      case " << k << ": {\n";
      std::vector<Assignment> assignments = assignmentsOf(sets[k]);
      std::vector<NodeId> roots;
      for (const Assignment& a : assignments) roots.push_back(a.value);
      std::vector<Assignment> all = localAssignments(&roots);
      all.insert(all.end(), assignments.begin(), assignments.end());
      statements(out, all, "        ");
      out << "        return;\n      }\n";
    }
    out << "    }\n  }\n";
  };
  method("stateSetJacobian(ModelData& data, std::size_t set, double t, const double* y, const double* yp, double* jacobian)",
         [&](const index_reduce::StateSet& set) {
           std::vector<Assignment> assignments;
           for (std::size_t i = 0; i < set.constraints.size(); ++i) {
             const auto& eq = r_.equations[static_cast<std::size_t>(set.constraints[i])];
             for (std::size_t j = 0; j < set.candidates.size(); ++j) {
               const auto& c = r_.nodes[static_cast<std::size_t>(set.candidates[j])];
               assignments.push_back({"jacobian[" + std::to_string(i * set.candidates.size() + j) + "]",
                                      g_.partial(eq.residual, c.variable, c.order), "d/d " + d_.variableName(c.variable, c.order)});
             }
           }
           return assignments;
         });
  method("stateSetCandidates(ModelData& data, std::size_t set, double t, const double* y, const double* yp, double* x, double* dx)",
         [&](const index_reduce::StateSet& set) {
           std::vector<Assignment> assignments;
           for (std::size_t j = 0; j < set.candidates.size(); ++j) {
             const auto& c = r_.nodes[static_cast<std::size_t>(set.candidates[j])];
             assignments.push_back({"x[" + std::to_string(j) + "]", g_.variable(c.variable, c.order - 1), d_.variableName(c.variable, c.order - 1)});
             assignments.push_back({"dx[" + std::to_string(j) + "]", g_.variable(c.variable, c.order), ""});
           }
           return assignments;
         });
}

}  // namespace vmt::codegen
