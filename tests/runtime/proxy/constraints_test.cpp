// Role constraints (AND: start together; XOR: one of; Sequence: in order) and time limits.
#include <gtest/gtest.h>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

const std::string kRescueRoster = R"(<Roster>
  <Team Name="Rescue Team" MaxAsked="100%"/>
  <Rap Id="robot-1" Kind="robot" Adapter="scripted">
    <Member Team="Rescue Team"/><Capability Name="Search" Value="1"/>
  </Rap>
  <Rap Id="medic-1" Kind="person" Adapter="scripted">
    <Member Team="Rescue Team"/><Capability Name="Treat" Value="1"/>
    <Autonomy Policy="ask"/>
  </Rap>
  <Rap Id="medic-2" Kind="person" Adapter="scripted">
    <Member Team="Rescue Team"/><Capability Name="Treat" Value="0.5"/>
  </Rap>
</Roster>)";

Belief trapped(const std::string& building) {
  return Belief("Civilian", "c-" + building).set("building", building).set("trapped", true);
}

Binding in(const std::string& building) {
  return binding("building", building);
}

std::string rescue_plan(const std::string& constraint) {
  return R"(
<TeamPlanTemplate Name="Rescue Civilian">
  <Team><Id Name="Rescue Team"/></Team>
  <Precondition><Key Name="building" Type="Input"/><Key Name="trapped" Value="True"/></Precondition>
  <Postcondition Type="achieved"><Key Name="rescued" Value="True"/></Postcondition>
  <Role Name="Search" Label="Robot"/>
  <Role Name="Treat" Label="Paramedic"/>
  )" + constraint +
         R"(
</TeamPlanTemplate>)";
}

class Constraints : public PlanTest {};

TEST_F(Constraints, AndRolesStartOnlyWhenBothAreAssigned) {
  load(kRescueRoster, rescue_plan(R"(<Constraint Type="AND" Roles="Robot Paramedic"/>)"));
  rap("medic-1").answer_offers(ScriptedRap::Answer::Silent);  // the paramedic is thinking
  sense("robot-1", trapped("b7"));
  advance(seconds(60));
  EXPECT_EQ(holder("robot-1", "Rescue Civilian", in("b7"), "Robot"), "robot-1");
  EXPECT_TRUE(rap("robot-1").told().empty()) << "the robot must not go in alone";

  rap("medic-1").answer(rap("medic-1").offers()[0].id, true);
  settle();
  ASSERT_EQ(rap("robot-1").told().size(), 1u);
  ASSERT_EQ(rap("medic-1").told().size(), 1u);
  // They start together: each as soon as its proxy knows both are assigned.
  EXPECT_GE(rap("robot-1").told()[0].at, rap("medic-1").told()[0].at);
  EXPECT_LE(rap("robot-1").told()[0].at - rap("medic-1").told()[0].at,
            std::chrono::milliseconds(10));
}

TEST_F(Constraints, XorFillsExactlyOneOfItsRoles) {
  load(kRescueRoster, R"(
<TeamPlanTemplate Name="Assess">
  <Team><Id Name="Rescue Team"/></Team>
  <Precondition><Key Name="building" Type="Input"/><Key Name="trapped" Value="True"/></Precondition>
  <Role Name="Search" Label="ByRobot"/>
  <Role Name="Treat" Label="ByMedic"/>
  <Constraint Type="XOR" Roles="ByRobot ByMedic"/>
</TeamPlanTemplate>)");
  sense("robot-1", trapped("b7"));
  settle();
  const auto* instance = plan("robot-1", "Assess", in("b7"));
  ASSERT_NE(instance, nullptr);
  EXPECT_EQ(instance->roles[0].status, state::RoleState::Status::Assigned);
  EXPECT_EQ(instance->roles[1].status, state::RoleState::Status::Withdrawn);
  EXPECT_TRUE(rap("medic-1").holding().empty());
  EXPECT_TRUE(rap("medic-2").holding().empty());
}

TEST_F(Constraints, ASequenceAllocatesTheNextRoleWhenThePreviousIsDone) {
  load(kRescueRoster, rescue_plan(R"(<Constraint Type="Sequence" Roles="Robot Paramedic"/>)"));
  sense("robot-1", trapped("b7"));
  settle();
  EXPECT_EQ(holder("robot-1", "Rescue Civilian", in("b7"), "Robot"), "robot-1");
  EXPECT_TRUE(rap("medic-1").offers().empty());
  EXPECT_EQ(plan("robot-1", "Rescue Civilian", in("b7"))->roles[1].status,
            state::RoleState::Status::Waiting);
  rap("robot-1").done({"Rescue Civilian[building=b7]", "Robot"});
  settle();
  EXPECT_EQ(rap("medic-1").offers().size(), 1u);
  EXPECT_EQ(holder("robot-1", "Rescue Civilian", in("b7"), "Paramedic"), "medic-1");
}

TEST_F(Constraints, ATimeLimitWithNoExpertAppliesItsDefault) {
  load(kRescueRoster, R"(
<TeamPlanTemplate Name="Search">
  <Team><Id Name="Rescue Team"/></Team>
  <Precondition><Key Name="building" Type="Input"/><Key Name="trapped" Value="True"/></Precondition>
  <Role Name="Search" Label="Robot"/>
  <TimeLimit Seconds="60" Otherwise="unachievable"/>
</TeamPlanTemplate>)");
  sense("robot-1", trapped("b7"));
  advance(seconds(100));
  EXPECT_TRUE(plan("robot-1", "Search", in("b7"))->active());
  advance(seconds(30));
  // 60 s to the question, 60 s unanswered (nobody is an allocation expert), then the default.
  EXPECT_EQ(plan("robot-1", "Search", in("b7"))->ended, rapteam::Termination::Unachievable);
  EXPECT_TRUE(rap("robot-1").holding().empty());
}

TEST_F(Constraints, ATimeLimitQuestionGoesToTheExpertWhoDecides) {
  load(R"(<Roster>
  <Team Name="Rescue Team"/>
  <Rap Id="robot-1" Kind="robot" Adapter="scripted">
    <Member Team="Rescue Team"/><Capability Name="Search" Value="1"/>
  </Rap>
  <Rap Id="chief" Kind="person" Adapter="scripted" AllocationExpert="true">
    <Member Team="Rescue Team"/><Autonomy Policy="autonomous" Perform="ask"/>
  </Rap>
</Roster>)",
       R"(
<TeamPlanTemplate Name="Search">
  <Team><Id Name="Rescue Team"/></Team>
  <Precondition><Key Name="building" Type="Input"/><Key Name="trapped" Value="True"/></Precondition>
  <Role Name="Search" Label="Robot"/>
  <TimeLimit Seconds="60" Otherwise="unachievable"/>
</TeamPlanTemplate>)");
  sense("robot-1", trapped("b7"));
  advance(seconds(61));
  const auto questions = rap("chief").holding(RoleKind::MetaReasoning);
  ASSERT_EQ(questions.size(), 1u);
  team().proxy("chief").context().decide("Search[building=b7]", std::nullopt);
  advance(seconds(50));
  EXPECT_TRUE(plan("robot-1", "Search", in("b7"))->active()) << "the chief said go on";
  EXPECT_TRUE(rap("chief").holding(RoleKind::MetaReasoning).empty());
  advance(seconds(20));
  // The limit started again when he decided (at 61 s), so the question is back at 121 s.
  ASSERT_EQ(rap("chief").holding(RoleKind::MetaReasoning).size(), 1u);
  team().proxy("chief").context().decide("Search[building=b7]", rapteam::Termination::Irrelevant);
  settle();
  EXPECT_EQ(plan("robot-1", "Search", in("b7"))->ended, rapteam::Termination::Irrelevant);
}

}  // namespace
}  // namespace rapteam::testing
