// Role priorities (seed 003, section 4.1.2): a belief of class Priority (proxy::kPriorityClass)
// about a plan's binding overrides the priority the plan gives its roles, wherever a proxy weighs
// them; here, the RoleInfo a RAP is offered.
#include <gtest/gtest.h>

#include <rapteam/semantics/priority.hpp>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

const char* const kRoster = R"(<Roster>
  <Team Name="Response Team" MaxAsked="100%"/>
  <Rap Id="alice" Kind="person" Adapter="scripted">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="1.0"/>
    <Autonomy Policy="ask"/>
  </Rap>
  <Rap Id="observer" Kind="agent" Adapter="scripted">
    <Member Team="Response Team"/>
  </Rap>
</Roster>)";

constexpr const char* kWeightedFire = R"(
<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"/></Team>
  <Precondition>
    <Key Name="location" Type="Input"/>
    <Key Name="extinguished" Value="False"/>
  </Precondition>
  <Postcondition Type="achieved"><Key Name="extinguished" Value="True"/></Postcondition>
  <Role Name="FightFire" Label="Primary" Priority="0.5"/>
</TeamPlanTemplate>)";

Belief priority(const std::string& location, Value value) {
  Belief b(std::string(proxy::kPriorityClass), location);
  b.set("location", location).set(std::string(proxy::kPriorityField), std::move(value));
  return b;
}

class Priority : public PlanTest {
 protected:
  /// The priority alice is offered the Fight Fire role at `location` with.
  double offered(const std::string& location) {
    const RoleRef role{"Fight Fire[location=" + location + "]", "Primary"};
    for (const auto& offer : rap("alice").offers()) {
      if (offer.role.role == role) {
        return offer.role.priority;
      }
    }
    ADD_FAILURE() << "alice was not offered " << role.str();
    return -1;
  }
};

TEST_F(Priority, APriorityBeliefAboutThePlansBindingOverridesTheRolePriority) {
  load(kRoster, kWeightedFire);
  rap("alice").answer_offers(ScriptedRap::Answer::Reject);
  team().proxy("alice").inject(priority("b3", 0.9));
  team().proxy("alice").inject(priority("b5", std::int64_t{7}));      // clamped to 1
  team().proxy("alice").inject(priority("b6", std::string("high")));  // not a number: ignored
  settle();
  for (const char* location : {"b3", "b4", "b5", "b6"}) {
    sense("observer", fire(location));
  }
  // Not settle(): with nobody else capable, the rejected roles circulate until the fires end.
  advance(seconds(1));
  EXPECT_DOUBLE_EQ(offered("b3"), 0.9);
  EXPECT_DOUBLE_EQ(offered("b4"), 0.5) << "no Priority belief: the plan's";
  EXPECT_DOUBLE_EQ(offered("b5"), 1.0);
  EXPECT_DOUBLE_EQ(offered("b6"), 0.5);
}

// Every proxy that learns a priority weighs it in allocation (issue 11): an autonomous brigade
// at capacity trades its role for one whose Priority belief makes it worth more than the swap
// margin, and keeps its role without one.
const char* const kBusyRoster = R"(<Roster>
  <Team Name="Response Team" MaxAsked="100%"/>
  <Rap Id="bob" Kind="agent" Adapter="scripted">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="1.0"/>
    <Autonomy Policy="autonomous"/>
  </Rap>
  <Rap Id="observer" Kind="agent" Adapter="scripted">
    <Member Team="Response Team"/>
  </Rap>
</Roster>)";

TEST_F(Priority, AProxyThatLearnsAHigherPriorityTradesItsHeldRoleForTheMoreImportantOne) {
  load(kBusyRoster, kWeightedFire);
  sense("observer", fire("b3"));
  settle();
  const RoleRef b3{"Fight Fire[location=b3]", "Primary"};
  const RoleRef b4{"Fight Fire[location=b4]", "Primary"};
  ASSERT_TRUE(rap("bob").holds(b3));
  team().proxy("bob").inject(priority("b4", 0.9));
  sense("observer", fire("b4"));
  advance(seconds(1));
  EXPECT_TRUE(rap("bob").holds(b4));
  EXPECT_FALSE(rap("bob").holds(b3));
}

TEST_F(Priority, WithoutAPriorityBeliefABusyProxyKeepsItsRole) {
  load(kBusyRoster, kWeightedFire);
  sense("observer", fire("b3"));
  settle();
  sense("observer", fire("b4"));
  advance(seconds(1));
  EXPECT_TRUE(rap("bob").holds(RoleRef{"Fight Fire[location=b3]", "Primary"}));
  EXPECT_FALSE(rap("bob").holds(RoleRef{"Fight Fire[location=b4]", "Primary"}));
}

}  // namespace
}  // namespace rapteam::testing
