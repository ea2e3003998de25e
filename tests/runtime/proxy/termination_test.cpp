// Algorithm 1, endTeamPlan, and STEAM's joint commitments: a postcondition seen by any member
// ends the plan for every member, releases every role and tells the RAPs that held them.
#include <gtest/gtest.h>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

constexpr const char* kTwoRolePlan = R"(
<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"/></Team>
  <Precondition>
    <Key Name="location" Type="Input"/>
    <Key Name="extinguished" Value="False"/>
  </Precondition>
  <Postcondition Type="achieved"><Key Name="extinguished" Value="True"/></Postcondition>
  <Postcondition Type="unachievable"><Key Name="collapsed" Value="True"/></Postcondition>
  <Postcondition Type="irrelevant"><Key Name="demolished" Value="True"/></Postcondition>
  <Role Name="FightFire" Label="Primary"/>
  <Role Name="FightFire" Label="Secondary"/>
</TeamPlanTemplate>)";

const char* const kEveryone[] = {"brigade-1", "brigade-2", "brigade-3", "chief", "observer"};

class Termination : public PlanTest {
 protected:
  void start_fire(HarnessOptions options = {}) {
    load(rescue_roster(), kTwoRolePlan, std::move(options));
    sense("observer", fire("b3"));
    settle();
    ASSERT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-1");
    ASSERT_EQ(holder("observer", "Fight Fire", at("b3"), "Secondary"), "brigade-2");
  }

  void expect_ended_everywhere(rapteam::Termination how) {
    for (const char* proxy : kEveryone) {
      const auto* instance = plan(proxy, "Fight Fire", at("b3"));
      ASSERT_NE(instance, nullptr) << proxy;
      EXPECT_EQ(instance->ended, how) << proxy;
      EXPECT_TRUE(team().proxy(proxy).roles_held().empty()) << proxy;
      EXPECT_TRUE(team().proxy(proxy).tasks().empty()) << proxy;
    }
    for (const char* brigade : {"brigade-1", "brigade-2"}) {
      ASSERT_EQ(rap(brigade).revocations().size(), 1u) << brigade;
      EXPECT_EQ(rap(brigade).revocations()[0].reason, RevokeReason::PlanEnded);
      EXPECT_TRUE(rap(brigade).holding().empty());
    }
  }
};

TEST_F(Termination, AchievedSeenByOneHolderEndsItForEveryMember) {
  start_fire();
  sense("brigade-2", fire("b3", true));
  settle();
  expect_ended_everywhere(rapteam::Termination::Achieved);
  // Every member was told why: the observer, which never saw the fire go out, now believes it.
  const auto* belief = team().proxy("observer").belief("Fire", "b3");
  ASSERT_NE(belief, nullptr);
  EXPECT_EQ(*belief->belief.get("extinguished"), Value(true));
}

TEST_F(Termination, Unachievable) {
  start_fire();
  sense("brigade-1", fire("b3").set("collapsed", true));
  settle();
  expect_ended_everywhere(rapteam::Termination::Unachievable);
}

TEST_F(Termination, Irrelevant) {
  start_fire();
  sense("observer", fire("b3").set("demolished", true));
  settle();
  expect_ended_everywhere(rapteam::Termination::Irrelevant);
}

TEST_F(Termination, APostconditionAboutAnotherFireDoesNotEndThisPlan) {
  load(rescue_roster(), kTwoRolePlan);
  sense("observer", fire("b3"));
  sense("observer", fire("b4"));
  settle();
  sense("observer", fire("b4", true));
  settle();
  EXPECT_TRUE(plan("observer", "Fight Fire", at("b3"))->active());
  EXPECT_FALSE(plan("observer", "Fight Fire", at("b4"))->active());
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b3"), "Primary"), "brigade-1");
}

TEST_F(Termination, AnAndPostconditionEndsThePlanOnlyWhenEveryPartHolds) {
  load(rescue_roster(), R"(
<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"/></Team>
  <Precondition><Key Name="location" Type="Input"/><Key Name="extinguished" Value="False"/></Precondition>
  <Postcondition Type="achieved">
    <Key Name="extinguished" Value="True"/>
    <Key Name="checked" Value="True"/>
  </Postcondition>
  <Role Name="FightFire" Label="Primary"/>
</TeamPlanTemplate>)");
  sense("brigade-1", fire("b3"));
  settle();
  sense("brigade-1", fire("b3", true));
  settle();
  EXPECT_TRUE(plan("brigade-1", "Fight Fire", at("b3"))->active());
  // The second part may come from another belief about the same building.
  sense("brigade-1", Belief("Inspection", "b3").set("location", "b3").set("checked", true));
  settle();
  EXPECT_EQ(plan("brigade-1", "Fight Fire", at("b3"))->ended, rapteam::Termination::Achieved);
}

TEST_F(Termination, SubPlansEndWithTheirParent) {
  const std::string roster = R"(<Roster>
  <Team Name="Response Team" MaxAsked="100%"/>
  <Rap Id="brigade-1" Kind="agent" Adapter="scripted">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="1"/>
  </Rap>
  <Rap Id="paramedic" Kind="person" Adapter="scripted">
    <Member Team="Response Team"/><Capability Name="Evacuate" Value="1"/>
  </Rap>
</Roster>)";
  load(roster, R"(<TeamPlans>
<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"/></Team>
  <Precondition><Key Name="location" Type="Input"/><Key Name="extinguished" Value="False"/></Precondition>
  <Postcondition Type="achieved"><Key Name="extinguished" Value="True"/></Postcondition>
  <Role Name="FightFire" Label="Primary"/>
  <SubPlan Name="Evacuate"/>
</TeamPlanTemplate>
<TeamPlanTemplate Name="Evacuate">
  <Team><Id Name="Response Team"/></Team>
  <Postcondition Type="achieved"><Key Name="evacuated" Value="True"/></Postcondition>
  <Role Name="Evacuate" Label="Evacuator"/>
</TeamPlanTemplate>
</TeamPlans>)");
  sense("brigade-1", fire("b3"));
  settle();
  const auto* child = plan("paramedic", "Evacuate", at("b3"));
  ASSERT_NE(child, nullptr);
  EXPECT_EQ(child->parent, "Fight Fire[location=b3]");
  EXPECT_TRUE(rap("paramedic").holds({"Evacuate[location=b3]", "Evacuator"}));

  sense("brigade-1", fire("b3", true));
  settle();
  EXPECT_EQ(plan("paramedic", "Evacuate", at("b3"))->ended, rapteam::Termination::Irrelevant);
  EXPECT_EQ(plan("brigade-1", "Evacuate", at("b3"))->ended, rapteam::Termination::Irrelevant);
  ASSERT_EQ(rap("paramedic").revocations().size(), 1u);
  EXPECT_EQ(rap("paramedic").revocations()[0].reason, RevokeReason::PlanEnded);
}

TEST_F(Termination, ALateAcceptanceOfAnEndedPlanIsTurnedAway) {
  HarnessOptions options;
  options.team.trace = true;
  start_fire(std::move(options));
  sense("observer", fire("b3", true));
  settle();
  expect_ended_everywhere(rapteam::Termination::Achieved);
  // brigade-3 claims the Primary role of the plan that has ended: a role-accepted that arrives
  // after the plan's end (as when it crossed the plan-ended on the way).
  const std::string id = plan("observer", "Fight Fire", at("b3"))->id;
  auto& transport = team().team().transport();
  const std::size_t before = transport.trace().size();
  transport.send(
      Message{"brigade-3", "observer",
              msg::RoleAccepted{id, "Primary", "brigade-3", team().now(), {"brigade-3"}}});
  settle();
  // The observer turns it away: it tells the claimant that the plan is over, and keeps it ended.
  std::size_t told_over = 0;
  for (std::size_t i = before; i < transport.trace().size(); ++i) {
    const auto& entry = transport.trace()[i];
    told_over +=
        entry.type == MessageType::PlanEnded && entry.from == "observer" && entry.to == "brigade-3";
  }
  EXPECT_EQ(told_over, 1u);
  EXPECT_EQ(plan("observer", "Fight Fire", at("b3"))->ended, rapteam::Termination::Achieved);
  EXPECT_NE(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-3");
  // Nothing of the ended plan survives anywhere.
  for (const char* proxy : kEveryone) {
    EXPECT_TRUE(team().proxy(proxy).roles_held().empty()) << proxy;
    EXPECT_EQ(team().proxy(proxy).active_plan_count(), 0u) << proxy;
  }
}

}  // namespace
}  // namespace rapteam::testing
