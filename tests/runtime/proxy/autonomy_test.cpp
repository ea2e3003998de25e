// Algorithm 2: whether the proxy asks its RAP or decides, and transfer of control when a person
// does not answer in time.
#include <gtest/gtest.h>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

/// A person who fights fires better than any brigade, with the given autonomy policy.
std::string roster_with_person(const std::string& policy) {
  return R"(<Roster>
  <Team Name="Response Team" MaxAsked="100%"/>
  <Rap Id="alice" Kind="person" Adapter="scripted">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="1.0"/>
    <Autonomy Policy=")" +
         policy + R"(" Timeout="30"/>
  </Rap>
  <Rap Id="brigade-1" Kind="agent" Adapter="scripted">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="0.5"/>
  </Rap>
  <Rap Id="observer" Kind="agent" Adapter="scripted">
    <Member Team="Response Team"/>
  </Rap>
</Roster>)";
}

class Autonomy : public PlanTest {};

TEST_F(Autonomy, APersonIsAskedAndAccepts) {
  load(roster_with_person("ask"), kFightFire);
  sense("observer", fire("b3"));
  settle();
  ASSERT_EQ(rap("alice").offers().size(), 1u);
  EXPECT_EQ(rap("alice").offers()[0].role.role, (RoleRef{"Fight Fire[location=b3]", "Primary"}));
  EXPECT_EQ(rap("alice").offers()[0].role.kind, RoleKind::Domain);
  EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "alice");
  EXPECT_TRUE(rap("alice").holds({"Fight Fire[location=b3]", "Primary"}));
}

TEST_F(Autonomy, APersonWhoRejectsHasTheRolePassedOn) {
  load(roster_with_person("ask"), kFightFire);
  rap("alice").answer_offers(ScriptedRap::Answer::Reject);
  sense("observer", fire("b3"));
  settle();
  EXPECT_EQ(rap("alice").offers().size(), 1u);
  EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-1");
  EXPECT_TRUE(rap("alice").holding().empty());
}

TEST_F(Autonomy, TheProxyTakesControlBackWhenThePersonDoesNotAnswerInTime) {
  load(roster_with_person("ask-then-decide"), kFightFire);
  rap("alice").answer_offers(ScriptedRap::Answer::Silent);
  sense("observer", fire("b3"));
  advance(seconds(29));
  EXPECT_FALSE(holder("observer", "Fight Fire", at("b3"), "Primary"));
  EXPECT_FALSE(rap("alice").offers()[0].withdrawn);
  advance(seconds(2));
  // At 30 s the proxy decided for her: she is free and the most capable, so it accepted.
  EXPECT_TRUE(rap("alice").offers()[0].withdrawn);
  EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "alice");
  EXPECT_EQ(team().proxy("alice").counters().rap_timeouts, 1u);
}

TEST_F(Autonomy, AnAskThenDecideExpertWhoDoesNotActHasItsProxyAssign) {
  // The chief performs allocation roles himself (Perform ask-then-decide), with 20 s to act.
  load(rescue_roster("0%", "autonomous\" Perform=\"ask-then-decide\" Timeout=\"20"), kFightFire);
  sense("brigade-1", fire("b1"));
  settle();
  sense("brigade-1", fire("b9"));  // brigade-1 is busy; maxAsked 0%: it goes to the chief
  advance(seconds(1));
  ASSERT_EQ(rap("chief").holding(RoleKind::Allocation).size(), 1u) << "the chief was told";
  advance(seconds(18));
  EXPECT_FALSE(holder("brigade-1", "Fight Fire", at("b9"), "Primary")) << "he still may act";
  EXPECT_EQ(team().proxy("chief").counters().allocations_performed, 0u);
  advance(seconds(3));
  // He did not act in time: his proxy took control back and assigned the most capable free RAP.
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b9"), "Primary"), "brigade-2");
  EXPECT_EQ(team().proxy("chief").counters().allocations_performed, 1u);
  EXPECT_TRUE(team().proxy("chief").tasks().empty());
}

TEST_F(Autonomy, AnExpertWhoActsInTimeKeepsControl) {
  load(rescue_roster("0%", "autonomous\" Perform=\"ask-then-decide\" Timeout=\"20"), kFightFire);
  sense("brigade-1", fire("b1"));
  settle();
  sense("brigade-1", fire("b9"));
  advance(seconds(5));
  rap("chief").assign({"Fight Fire[location=b9]", "Primary"}, "brigade-3");
  advance(seconds(30));
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b9"), "Primary"), "brigade-3");
  EXPECT_EQ(team().proxy("chief").counters().allocations_performed, 1u);
}

TEST_F(Autonomy, AnAnswerAfterTheTimeoutIsIgnored) {
  load(roster_with_person("ask-then-decide"), kFightFire);
  rap("alice").answer_offers(ScriptedRap::Answer::Reject, seconds(40));
  sense("observer", fire("b3"));
  advance(seconds(60));
  EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "alice");
}

TEST_F(Autonomy, WithAlwaysAskThePersonIsWaitedFor) {
  load(roster_with_person("ask"), kFightFire);
  rap("alice").answer_offers(ScriptedRap::Answer::Silent);
  sense("observer", fire("b3"));
  advance(seconds(600));
  EXPECT_FALSE(holder("observer", "Fight Fire", at("b3"), "Primary"));
  EXPECT_FALSE(rap("alice").offers()[0].withdrawn);
  rap("alice").answer(rap("alice").offers()[0].id, true);
  settle();
  EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "alice");
}

TEST_F(Autonomy, AnAgentAtCapacitySwapsForAClearlyMoreImportantRole) {
  load(R"(<Roster>
  <Team Name="Response Team"/>
  <Rap Id="brigade-1" Kind="agent" Adapter="scripted">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="1"/>
  </Rap>
  <Rap Id="brigade-2" Kind="agent" Adapter="scripted">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="0.5"/>
  </Rap>
</Roster>)",
       R"(<TeamPlans>
<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"/></Team>
  <Precondition><Key Name="location" Type="Input"/><Key Name="extinguished" Value="False"/></Precondition>
  <Role Name="FightFire" Label="Primary" Priority="0.2"/>
</TeamPlanTemplate>
<TeamPlanTemplate Name="Rescue Children">
  <Team><Id Name="Response Team"/></Team>
  <Precondition><Key Name="location" Type="Input"/><Key Name="children" Value="True"/></Precondition>
  <Role Name="FightFire" Label="Primary" Priority="0.9"/>
</TeamPlanTemplate>
</TeamPlans>)");
  sense("brigade-1", fire("b1"));
  settle();
  sense("brigade-1", Belief("School", "s1").set("location", "s1").set("children", true));
  settle();
  EXPECT_EQ(holder("brigade-1", "Rescue Children", binding("location", "s1"), "Primary"),
            "brigade-1");
  // The less important fire went back to allocation and found brigade-2.
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b1"), "Primary"), "brigade-2");
  ASSERT_EQ(rap("brigade-1").revocations().size(), 1u);
  EXPECT_EQ(rap("brigade-1").revocations()[0].reason, RevokeReason::Reassigned);
}

}  // namespace
}  // namespace rapteam::testing
