// OutputSelection: alias chains resolve to one stored output and a sign, a filtered-out output is
// still stored for its aliases, broken alias tables are rejected.
#include "solver/OutputSelection.h"

#include <gtest/gtest.h>

#include <regex>
#include <stdexcept>
#include <vector>

namespace vmt::runtime::test {
namespace {

// Only the names matter here: a model with a given output table and one parameter.
class AliasTable final : public Model {
 public:
  explicit AliasTable(std::vector<OutputInfo> outputs) : outputs_(std::move(outputs)) {}
  const char* name() const override { return "AliasTable"; }
  Experiment experiment() const override { return {}; }
  std::size_t parameterCount() const override { return 1; }
  const ParameterInfo* parameterInfo() const override {
    static const ParameterInfo info[] = {{"k", "gain", ""}};
    return info;
  }
  void parameters(ModelData&, const bool*) const override {}
  std::size_t size() const override { return 0; }
  void differentialIds(double*) const override {}
  void startValues(const ModelData&, double*, double*) const override {}
  int residual(ModelData&, double, const double*, const double*, double*) const override { return 0; }
  const char* equationSource(std::size_t) const override { return ""; }
  std::size_t outputCount() const override { return outputs_.size(); }
  const OutputInfo* outputInfo() const override { return outputs_.data(); }
  void outputs(ModelData&, double, const double*, const double*, double*) const override {}

 private:
  std::vector<OutputInfo> outputs_;
};

TEST(OutputSelection, AliasChainsResolveToOneRowAndASign) {
  const AliasTable model({{"a", "", "V", -1, false},
                          {"b", "minus a", "V", 0, true},
                          {"c", "", "", 1, true},  // c = -b = a
                          {"d", "", "", -1, false}});
  const OutputSelection all(model, "");
  EXPECT_EQ(all.storedOutputs(), (std::vector<std::size_t>{0, 3}));
  ASSERT_EQ(all.variables().size(), 4u);
  EXPECT_EQ(all.variables()[1].index, 0u);
  EXPECT_TRUE(all.variables()[1].negated);
  EXPECT_EQ(all.variables()[2].index, 0u);
  EXPECT_FALSE(all.variables()[2].negated);
  EXPECT_EQ(all.variables()[3].index, 1u);
  EXPECT_EQ(all.variables()[0].description, "[V]");
  EXPECT_EQ(all.variables()[1].description, "minus a [V]");
  ASSERT_EQ(all.parameters().size(), 1u);
  EXPECT_EQ(all.parameters()[0].name, "k");
}

TEST(OutputSelection, FilteredOutOutputIsStoredForItsAlias) {
  const AliasTable model({{"body.x", "", "", -1, false}, {"frame.x", "", "", 0, false}, {"k2", "", "", -1, false}});
  const OutputSelection frames(model, "frame\\..*");
  ASSERT_EQ(frames.variables().size(), 1u);
  EXPECT_EQ(frames.variables()[0].name, "frame.x");
  EXPECT_EQ(frames.storedOutputs(), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(frames.parameters().empty());
  // Whole-name match: "x" selects nothing, "k" only the parameter.
  EXPECT_TRUE(OutputSelection(model, "x").variables().empty());
  const OutputSelection k(model, "k");
  EXPECT_TRUE(k.variables().empty());
  EXPECT_EQ(k.parameters().size(), 1u);
}

TEST(OutputSelection, RejectsCyclesAndBadIndices) {
  EXPECT_THROW(OutputSelection(AliasTable({{"a", "", "", 1, false}, {"b", "", "", 0, false}}), ""),
               std::invalid_argument);
  EXPECT_THROW(OutputSelection(AliasTable({{"a", "", "", 7, false}}), ""), std::invalid_argument);
  EXPECT_THROW(OutputSelection(AliasTable({{"a", "", "", -1, false}}), "(a"), std::regex_error);
}

}  // namespace
}  // namespace vmt::runtime::test
