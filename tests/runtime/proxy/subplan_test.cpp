// Sub-plans (docs/top-language.md, "<SubPlan>"): the binding a child runs under, when it starts,
// and how it ends with its parent.
#include <gtest/gtest.h>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

// Packing an order from a bin: a child with inputs of its own (Label: order), one without
// (Quality Check), and a grandchild under the one without (Weigh: order, once packed).
constexpr const char* kPacking = R"(<TeamPlans>
<TeamPlanTemplate Name="Pack Order">
  <Team><Id Name="Response Team"/></Team>
  <Precondition>
    <Key Name="order" Type="Input"/><Key Name="bin" Type="Input"/><Key Name="ready" Value="true"/>
  </Precondition>
  <Postcondition Type="achieved"><Key Name="shipped" Value="true"/></Postcondition>
  <Postcondition Type="unachievable"><Key Name="lost" Value="true"/></Postcondition>
  <Role Name="Pack" Capability="FightFire"/>
  <SubPlan Name="Label"/>
  <SubPlan Name="Quality Check"/>
</TeamPlanTemplate>
<TeamPlanTemplate Name="Label">
  <Team><Id Name="Response Team"/></Team>
  <Precondition><Key Name="order" Type="Input"/></Precondition>
  <Postcondition Type="achieved"><Key Name="labelled" Value="true"/></Postcondition>
</TeamPlanTemplate>
<TeamPlanTemplate Name="Quality Check">
  <Team><Id Name="Response Team"/></Team>
  <Postcondition Type="achieved"><Key Name="checked" Value="true"/></Postcondition>
  <SubPlan Name="Weigh"/>
</TeamPlanTemplate>
<TeamPlanTemplate Name="Weigh">
  <Team><Id Name="Response Team"/></Team>
  <Precondition><Key Name="order" Type="Input"/><Key Name="packed" Value="true"/></Precondition>
</TeamPlanTemplate>
</TeamPlans>)";

const char* const kEveryone[] = {"brigade-1", "brigade-2", "brigade-3", "chief", "observer"};

Belief order(const std::string& id, const std::string& bin) {
  return Belief("Order", id).set("order", id).set("bin", bin).set("ready", true);
}

class SubPlans : public PlanTest {
 protected:
  void start() {
    load(rescue_roster(), kPacking);
    sense("observer", order("o1", "b7"));
    settle();
  }
};

// Issue 9, item 12: the binding a child runs under is the parent's restricted to the child's own
// inputs; a child with no inputs of its own takes the parent's whole binding.
TEST_F(SubPlans, AChildRunsUnderTheParentsBindingRestrictedToItsOwnInputs) {
  start();
  EXPECT_EQ(team().active_plans("Label"), std::vector<std::string>{"Label[order=o1]"});
  const auto* label = plan("observer", "Label", binding("order", "o1"));
  ASSERT_NE(label, nullptr);
  EXPECT_EQ(label->parent, "Pack Order[bin=b7,order=o1]");
}

TEST_F(SubPlans, AChildWithoutInputsRunsUnderTheParentsWholeBinding) {
  start();
  EXPECT_EQ(team().active_plans("Quality Check"),
            std::vector<std::string>{"Quality Check[bin=b7,order=o1]"});
  // Its postconditions are about that binding: a belief about the order and its bin ends it,
  // and its parent goes on.
  sense("brigade-2", order("o1", "b7").set("checked", true));
  settle();
  const Binding whole = {Field{"bin", Value(std::string("b7"))},
                         Field{"order", Value(std::string("o1"))}};
  for (const char* proxy : kEveryone) {
    ASSERT_NE(plan(proxy, "Quality Check", whole), nullptr) << proxy;
    EXPECT_EQ(plan(proxy, "Quality Check", whole)->ended, rapteam::Termination::Achieved) << proxy;
    EXPECT_TRUE(plan(proxy, "Pack Order", whole)->active()) << proxy;
  }
}

// A child that ended is not started again under the same parent: not by the evidence that ended
// it reaching the parent's owner, nor by the next belief about the binding.
TEST_F(SubPlans, AChildThatEndedIsNotStartedAgainUnderTheSameParent) {
  start();
  const std::uint64_t established = messages(MessageType::PlanEstablished);
  sense("brigade-2", order("o1", "b7").set("checked", true));
  sense("brigade-1", Belief("Label", "o1").set("order", "o1").set("labelled", true));
  settle();
  sense("observer", order("o1", "b7").set("note", "fragile"));
  settle();
  EXPECT_TRUE(team().active_plans("Quality Check").empty());
  EXPECT_TRUE(team().active_plans("Label").empty());
  EXPECT_EQ(team().active_plans("Pack Order"),
            std::vector<std::string>{"Pack Order[bin=b7,order=o1]"});
  EXPECT_EQ(messages(MessageType::PlanEstablished), established);
  EXPECT_EQ(team().proxy("observer").counters().plans_instantiated, 3u);  // Pack, Label, QC
}

TEST_F(SubPlans, ASubPlanWithoutInputsPassesTheBindingOnToItsOwnSubPlans) {
  start();
  EXPECT_TRUE(team().active_plans("Weigh").empty());  // its precondition does not hold yet
  sense("observer", order("o1", "b7").set("packed", true));
  settle();
  EXPECT_EQ(team().active_plans("Weigh"), std::vector<std::string>{"Weigh[order=o1]"});
  EXPECT_EQ(plan("observer", "Weigh", binding("order", "o1"))->parent,
            "Quality Check[bin=b7,order=o1]");
}

// Issue 9, item 23: a sub-plan whose parent ends ends as irrelevant (its purpose went with the
// parent), whatever the type the parent ended with, on every member; one that had already ended
// keeps its own end.
TEST_F(SubPlans, ASubPlanEndsIrrelevantWhenItsParentEndsWhateverTheParentsType) {
  start();
  sense("brigade-1", Belief("Label", "o1").set("order", "o1").set("labelled", true));
  settle();
  sense("brigade-3", order("o1", "b7").set("lost", true));
  settle();
  const Binding whole = {Field{"bin", Value(std::string("b7"))},
                         Field{"order", Value(std::string("o1"))}};
  for (const char* proxy : kEveryone) {
    EXPECT_EQ(plan(proxy, "Pack Order", whole)->ended, rapteam::Termination::Unachievable) << proxy;
    EXPECT_EQ(plan(proxy, "Quality Check", whole)->ended, rapteam::Termination::Irrelevant)
        << proxy;
    EXPECT_EQ(plan(proxy, "Label", binding("order", "o1"))->ended, rapteam::Termination::Achieved)
        << proxy;
    EXPECT_EQ(team().proxy(proxy).active_plan_count(), 0u) << proxy;
  }
}

}  // namespace
}  // namespace rapteam::testing
