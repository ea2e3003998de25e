// The adapter tested with rapteam's C++ fixture (rapteam/testing.hpp): the team runs on the
// simulated clock, RAPs named in the roster get the adapter through the registry, and the test
// asserts on plans, roles and messages by name.
#include "warehouse_robot.hpp"

#include <memory>

#include <gtest/gtest.h>

#include <rapteam/testing.hpp>

namespace {

constexpr const char* kRoster = R"(<Roster>
  <Team Name="Warehouse" MaxAsked="100%"/>
  <Rap Id="picker" Kind="robot" Adapter="warehouse.robot"><Member Team="Warehouse"/>
    <Capability Name="Pick" Value="0.9"/><Parameter Name="work_seconds" Value="20"/></Rap>
  <Rap Id="packer" Kind="robot" Adapter="warehouse.robot"><Member Team="Warehouse"/>
    <Capability Name="Pack" Value="0.8"/></Rap>
  <Rap Id="clerk" Kind="person"><Member Team="Warehouse"/></Rap>
</Roster>)";

constexpr const char* kPlans = R"(<TeamPlanTemplate Name="Fulfil Order">
  <Team><Id Name="Warehouse"/></Team>
  <Precondition><Key Name="order" Type="Input"/><Key Name="shipped" Value="false"/></Precondition>
  <Postcondition Type="achieved"><Key Name="shipped" Type="True"/></Postcondition>
  <Role Name="Pick" Label="Pick"/>
  <Role Name="Pack" Label="Pack"/>
  <Constraint Type="Sequence" Roles="Pick Pack"/>
</TeamPlanTemplate>)";

class WarehouseRobot : public rapteam::testing::PlanTest {
 protected:
  void SetUp() override {
    // The registry serves the robots; the clerk names no adapter, so it is a ScriptedRap.
    auto registry = std::make_shared<rapteam::proxy::AdapterRegistry>();
    warehouse::register_adapters(*registry);
    rapteam::testing::register_adapters(*registry);
    registry->serve_unnamed_with(rapteam::testing::kScriptedAdapter);
    rapteam::testing::HarnessOptions options;
    options.registry = registry;
    load(kRoster, kPlans, options);
  }
};

const rapteam::Binding kO1 = rapteam::testing::binding("order", "o1");

TEST_F(WarehouseRobot, PicksFirstThenPacks) {
  sense("clerk", rapteam::Belief("Order", "o1").set("order", "o1").set("shipped", false));
  advance(std::chrono::seconds(5));
  EXPECT_EQ(holder("clerk", "Fulfil Order", kO1, "Pick"), "picker");
  advance(std::chrono::seconds(20));  // work_seconds: the pick is done, the pack has begun
  EXPECT_EQ(holder("clerk", "Fulfil Order", kO1, "Pack"), "packer");
}

TEST_F(WarehouseRobot, PackingShipsTheOrderAndEndsThePlanEverywhere) {
  sense("clerk", rapteam::Belief("Order", "o1").set("order", "o1").set("shipped", false));
  advance(std::chrono::seconds(60));
  const auto* plan = this->plan("clerk", "Fulfil Order", kO1);
  ASSERT_NE(plan, nullptr);
  EXPECT_FALSE(plan->active());
  EXPECT_EQ(messages(rapteam::MessageType::PlanEnded) > 0, true);
}

}  // namespace
