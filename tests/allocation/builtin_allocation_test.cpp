#include "rbso/allocation/builtin_allocation.hpp"

#include "fake_components.hpp"

#include "rbso/core/assigner.hpp"
#include "rbso/core/cost_model.hpp"
#include "rbso/core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace rbso {
namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(AssignerRegistry, HoldsTheBuiltinAssignersAndCostModels) {
  registerBuiltinAllocation();
  registerBuiltinAllocation();  // idempotent
  EXPECT_TRUE(contains(assignerRegistry().names(), "hungarian"));
  EXPECT_TRUE(contains(assignerRegistry().names(), "greedy"));
  EXPECT_TRUE(contains(costModelRegistry().names(), "path_length"));
  EXPECT_TRUE(contains(costModelRegistry().names(), "euclidean"));
  EXPECT_FALSE(assignerRegistry().summary("hungarian").empty());

  const SourceLocation where{"scenario.yaml", 9};
  CostMatrix m(2, 2);
  m.values = {1.0, 2.0, 2.0, 1e9};
  EXPECT_EQ(assignerRegistry().create("hungarian", {}, where, "allocation.solver")->assign(m),
            (std::vector<int>{1, 0}));
  EXPECT_EQ(assignerRegistry().create("greedy", {}, where, "allocation.solver")->assign(m),
            (std::vector<int>{0, 1}));

  testutil::FakeChecker checker;
  testutil::FakePlanner planner;
  const CostModelContext context{&planner, &checker, {}};
  const CostTable table = costModelRegistry()
                              .create("path_length", context, where, "allocation.cost")
                              ->costs({{0.0, 0.0}}, {{3.0, 4.0}}, 5.0);
  EXPECT_DOUBLE_EQ(table.costs(0, 0), 5.0);
  EXPECT_NE(table.plan(0, 0), nullptr);
  EXPECT_EQ(costModelRegistry()
                .create("euclidean", context, where, "allocation.cost")
                ->costs({{0.0, 0.0}}, {{3.0, 4.0}}, 5.0)
                .plan(0, 0),
            nullptr);
}

TEST(AssignerRegistry, RefusesUnknownNamesAndParameters) {
  registerBuiltinAllocation();
  const SourceLocation where{"scenario.yaml", 9};
  EXPECT_THROW(assignerRegistry().create("auction", {}, where, "allocation.solver"), UnknownNameError);
  AssignerContext withParam;
  withParam.params = {{"epsilon", "0.1", where}};
  EXPECT_THROW(assignerRegistry().create("hungarian", withParam, where, "allocation.solver"), ConfigError);
  EXPECT_THROW(assignerRegistry().create("greedy", withParam, where, "allocation.solver"), ConfigError);
  EXPECT_THROW(costModelRegistry().create("travel_time", {}, where, "allocation.cost"), UnknownNameError);
}

}  // namespace
}  // namespace rbso
