// The allocation expert's part of Algorithm 3 (seed 003, section 4.2): an expert who holds a
// role-allocation role tries again when a teammate becomes free, whether its proxy performs the
// role or its person does; a dropped role goes back to the team; an expert assigns only within
// the plan's team; and an AND partner does not go on alone when its partner loses the role.
#include <algorithm>

#include <gtest/gtest.h>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

/// A warehouse: one packer (capacity 1), an order desk that senses orders but cannot pack, and a
/// supervisor who is the allocation expert. `perform` is the supervisor's Perform policy.
std::string warehouse_roster(const std::string& perform = "autonomous") {
  return R"(<Roster>
  <Team Name="Warehouse" MaxAsked="100%" RecirculationDelay="1"/>
  <Rap Id="packer" Kind="robot" Adapter="scripted" Capacity="1">
    <Member Team="Warehouse"/><Capability Name="Pack" Value="1"/>
  </Rap>
  <Rap Id="desk" Kind="agent" Adapter="scripted" Capacity="0">
    <Member Team="Warehouse"/>
  </Rap>
  <Rap Id="supervisor" Kind="person" Adapter="scripted" Capacity="0" AllocationExpert="true">
    <Member Team="Warehouse"/><Autonomy Policy="autonomous" Perform=")" +
         perform + R"("/>
  </Rap>
  <Team Name="Contractors"/>
  <Rap Id="contractor" Kind="robot" Adapter="scripted" Capacity="1">
    <Member Team="Contractors"/><Capability Name="Pack" Value="1"/>
  </Rap>
</Roster>)";
}

/// One plan per order; the order ships when it is packed and someone says so.
constexpr const char* kPackOrder = R"(
<TeamPlanTemplate Name="Pack Order">
  <Team><Id Name="Warehouse"/></Team>
  <Precondition><Key Name="order" Type="Input"/><Key Name="shipped" Value="false"/></Precondition>
  <Postcondition Type="achieved"><Key Name="shipped" Value="true"/></Postcondition>
  <Role Name="Pack" Label="Packer"/>
</TeamPlanTemplate>)";

Belief order(const std::string& id, bool shipped = false) {
  return Belief("Order", id).set("order", id).set("shipped", shipped);
}

Binding of(const std::string& id) {
  return binding("order", id);
}

RoleRef packing(const std::string& id) {
  return RoleRef{"Pack Order[order=" + id + "]", "Packer"};
}

class AllocationExperts : public PlanTest {
 protected:
  /// The packer packs o1; o2, found by `finder`, finds nobody free and reaches the supervisor,
  /// who holds it.
  void packer_busy_and_o2_held(const char* finder = "desk") {
    sense("packer", order("o1"));
    advance(std::chrono::milliseconds(100));
    ASSERT_EQ(holder("packer", "Pack Order", of("o1"), "Packer"), "packer");
    sense(finder, order("o2"));
    advance(std::chrono::milliseconds(100));
    ASSERT_FALSE(holder(finder, "Pack Order", of("o2"), "Packer"));
    const auto tasks = team().proxy("supervisor").tasks();
    ASSERT_EQ(tasks.size(), 1u);
    ASSERT_EQ(tasks.front().role, packing("o2"));
    ASSERT_EQ(tasks.front().stage, proxy::TaskStage::Performing);
  }
};

// --- Holding: an expert tries again when a teammate becomes free (item 3) ---------------------

TEST_F(AllocationExperts, AnAutonomousExpertAssignsAHeldRoleWhenTheBusyRapFinishesItsRole) {
  load(warehouse_roster(), kPackOrder);
  packer_busy_and_o2_held();
  rap("packer").done(packing("o1"));  // o1 is packed but not yet shipped: its plan goes on
  advance(std::chrono::milliseconds(100));
  EXPECT_EQ(holder("desk", "Pack Order", of("o2"), "Packer"), "packer");
  EXPECT_TRUE(team().proxy("supervisor").tasks().empty());
}

TEST_F(AllocationExperts, AnAutonomousExpertAssignsAHeldRoleWhenTheBusyRapGivesItsRoleUp) {
  load(warehouse_roster(), kPackOrder);
  packer_busy_and_o2_held();
  rap("packer").give_up(packing("o1"), "jammed");
  advance(std::chrono::milliseconds(100));
  // The packer is free: the supervisor gives it the role it held (o2); o1, which the packer
  // just gave up, is the one left for him to hold now.
  EXPECT_EQ(holder("desk", "Pack Order", of("o2"), "Packer"), "packer");
  const auto tasks = team().proxy("supervisor").tasks();
  ASSERT_EQ(tasks.size(), 1u);
  EXPECT_EQ(tasks.front().role, packing("o1"));
}

TEST_F(AllocationExperts, AnAutonomousExpertAssignsAHeldRoleWhenThePlanOfTheBusyRapEnds) {
  load(warehouse_roster(), kPackOrder);
  packer_busy_and_o2_held();
  sense("packer", order("o1", true));
  advance(std::chrono::milliseconds(100));
  EXPECT_EQ(holder("desk", "Pack Order", of("o2"), "Packer"), "packer");
  EXPECT_TRUE(team().proxy("supervisor").tasks().empty());
}

TEST_F(AllocationExperts, AHeldRoleTheExpertsProxyOncePassedOnIsAssignedWhenTheRapIsFree) {
  // The supervisor's proxy found o2 itself and passed it to the packer, who said no; the pass came
  // back to it escalated. That pass must not count as load on the packer for ever.
  load(warehouse_roster(), kPackOrder);
  packer_busy_and_o2_held("supervisor");
  rap("packer").done(packing("o1"));
  advance(std::chrono::milliseconds(100));
  // The desk can do no role of the plan and was not told of it (docs/communication.md).
  EXPECT_EQ(holder("supervisor", "Pack Order", of("o2"), "Packer"), "packer");
  EXPECT_TRUE(team().proxy("supervisor").tasks().empty());
}

TEST_F(AllocationExperts, AnExpertWhoseOwnRapFinishesItsRoleAssignsAHeldRoleToIt) {
  // A supervisor who packs too: his proxy holds o3 while both he and the packer are busy, and
  // gives it to him when he finishes his own order.
  load(R"(<Roster>
  <Team Name="Warehouse" MaxAsked="100%"/>
  <Rap Id="packer" Kind="robot" Adapter="scripted" Capacity="1">
    <Member Team="Warehouse"/><Capability Name="Pack" Value="1"/>
  </Rap>
  <Rap Id="desk" Kind="agent" Adapter="scripted" Capacity="0"><Member Team="Warehouse"/></Rap>
  <Rap Id="supervisor" Kind="person" Adapter="scripted" Capacity="1" AllocationExpert="true">
    <Member Team="Warehouse"/><Capability Name="Pack" Value="0.5"/>
    <Autonomy Policy="autonomous" Perform="autonomous"/>
  </Rap>
</Roster>)",
       kPackOrder);
  sense("packer", order("o1"));
  sense("supervisor", order("o2"));
  advance(std::chrono::milliseconds(100));
  ASSERT_EQ(holder("packer", "Pack Order", of("o2"), "Packer"), "supervisor");
  sense("desk", order("o3"));
  advance(std::chrono::milliseconds(100));
  ASSERT_FALSE(holder("desk", "Pack Order", of("o3"), "Packer"));
  ASSERT_EQ(team().proxy("supervisor").tasks().size(), 1u);
  rap("supervisor").done(packing("o2"));
  advance(std::chrono::milliseconds(100));
  EXPECT_EQ(holder("desk", "Pack Order", of("o3"), "Packer"), "supervisor");
  EXPECT_TRUE(team().proxy("supervisor").tasks().empty());
}

TEST_F(AllocationExperts, AnExpertWhoAsksItsPersonIsToldWhenATeammateBecomesFree) {
  load(warehouse_roster("ask"), kPackOrder);
  packer_busy_and_o2_held();
  ASSERT_EQ(rap("supervisor").holding(RoleKind::Allocation).size(), 1u);
  EXPECT_TRUE(rap("supervisor").teammates_free().empty());
  rap("packer").done(packing("o1"));
  advance(std::chrono::milliseconds(100));
  // His proxy does not decide for him; it tells him who is free and for which of his tasks.
  EXPECT_FALSE(holder("desk", "Pack Order", of("o2"), "Packer"));
  ASSERT_EQ(rap("supervisor").teammates_free().size(), 1u);
  EXPECT_EQ(rap("supervisor").teammates_free()[0].teammate, "packer");
  EXPECT_EQ(rap("supervisor").teammates_free()[0].roles, std::vector<RoleRef>{packing("o2")});
  rap("supervisor").assign(packing("o2"), "packer");
  advance(std::chrono::milliseconds(100));
  EXPECT_EQ(holder("desk", "Pack Order", of("o2"), "Packer"), "packer");
}

TEST_F(AllocationExperts, AnExpertWhoAsksItsPersonIsNotToldOfAFreeTeammateWhenHeHoldsNothing) {
  load(warehouse_roster("ask"), kPackOrder);
  sense("packer", order("o1"));
  advance(std::chrono::milliseconds(100));
  rap("packer").done(packing("o1"));
  advance(std::chrono::milliseconds(100));
  EXPECT_TRUE(rap("supervisor").teammates_free().empty());
}

// --- Dropping: the role goes back to the team (item 8) -----------------------------------------

TEST_F(AllocationExperts, ADroppedRoleGoesBackToTheTeamAfterTheRecirculationDelay) {
  load(warehouse_roster("ask"), kPackOrder);
  packer_busy_and_o2_held();
  rap("supervisor").drop(packing("o2"));
  rap("packer").done(packing("o1"));  // the packer is willing now
  advance(std::chrono::milliseconds(500));
  EXPECT_FALSE(holder("desk", "Pack Order", of("o2"), "Packer")) << "not before the delay";
  EXPECT_TRUE(rap("supervisor").holding(RoleKind::Allocation).empty());
  advance(std::chrono::seconds(1));
  EXPECT_EQ(holder("desk", "Pack Order", of("o2"), "Packer"), "packer");
  EXPECT_TRUE(team().proxy("supervisor").tasks().empty());
  EXPECT_EQ(rap("supervisor").told().size(), 1u) << "the supervisor was not bothered again";
}

TEST_F(AllocationExperts, ADroppedRoleNobodyTakesIsHeldInAllocationUntilATeammateIsFree) {
  load(warehouse_roster("ask"), kPackOrder);
  packer_busy_and_o2_held();
  rap("supervisor").drop(packing("o2"));
  advance(std::chrono::milliseconds(500));
  EXPECT_TRUE(rap("supervisor").holding(RoleKind::Allocation).empty());
  advance(std::chrono::seconds(1));
  // Passed to the packer again (still busy), who declines; the expert who dropped it counts as
  // asked in that round, so the round ends and the role is held in allocation (Algorithm 3,
  // lines 1-4; "When nobody takes a role"): not orphaned, and the expert is not asked again
  // while nothing changed.
  EXPECT_TRUE(rap("supervisor").holding(RoleKind::Allocation).empty());
  EXPECT_EQ(rap("supervisor").told().size(), 1u);
  EXPECT_TRUE(plan("desk", "Pack Order", of("o2"))->active());
  EXPECT_FALSE(holder("desk", "Pack Order", of("o2"), "Packer"));
  // News that may change an answer (the packer is free) starts the next round: it takes it.
  rap("packer").done(packing("o1"));
  advance(std::chrono::seconds(2));
  EXPECT_EQ(holder("desk", "Pack Order", of("o2"), "Packer"), "packer");
}

// Before issue 11 a dropped role under a finite maxAsked was held for news that may never come:
// with nothing else happening it never went back to the team.
TEST_F(AllocationExperts, ADroppedRoleGoesBackToTheTeamAfterTheDelayWithoutWaitingForNews) {
  load(warehouse_roster("ask"), kPackOrder);
  packer_busy_and_o2_held();
  const std::uint64_t passes = messages(MessageType::AllocationPass);
  rap("supervisor").drop(packing("o2"));
  advance(std::chrono::milliseconds(1500));  // nothing else happens
  EXPECT_GT(messages(MessageType::AllocationPass), passes)
      << "the dropped role was passed to the packer after the recirculation delay";
  EXPECT_TRUE(plan("desk", "Pack Order", of("o2"))->active());
}

// Before issue 11 the expert's drop was not his "no": when the returned role escalated again
// with nothing changed, he was asked it again at every recirculation.
TEST_F(AllocationExperts, AnExpertWhoDroppedARoleIsNotAskedItAgainWhileNothingChanged) {
  load(warehouse_roster("ask"), kPackOrder);
  packer_busy_and_o2_held();
  rap("supervisor").drop(packing("o2"));
  advance(std::chrono::seconds(10));
  EXPECT_EQ(rap("supervisor").told().size(), 1u) << "asked once, before the drop";
  EXPECT_TRUE(rap("supervisor").holding(RoleKind::Allocation).empty());
  EXPECT_TRUE(plan("desk", "Pack Order", of("o2"))->active());
}

// --- Assignments stay inside the plan's team (item 9) -------------------------------------------

TEST_F(AllocationExperts, AnAssignmentToARapOutsideThePlansTeamIsRefusedWithAReason) {
  load(warehouse_roster("ask"), kPackOrder);
  std::vector<std::string> refusals;
  team().team().transport().on_delivery([&](const Message& m) {
    if (const auto* refused = std::get_if<msg::AssignmentRefused>(&m.body)) {
      refusals.push_back(m.from + "->" + m.to + ": " + refused->reason);
    }
  });
  packer_busy_and_o2_held();
  rap("supervisor").assign(packing("o2"), "contractor");  // packs well, but is not on the team
  advance(std::chrono::milliseconds(100));
  ASSERT_EQ(refusals.size(), 1u);
  EXPECT_EQ(refusals[0], "contractor->supervisor: this RAP is not in the plan's team 'Warehouse'");
  EXPECT_TRUE(rap("contractor").holding().empty());
  EXPECT_EQ(team().proxy("contractor").plan("Pack Order[order=o2]"), nullptr)
      << "the outsider did not join the plan";
  EXPECT_FALSE(holder("desk", "Pack Order", of("o2"), "Packer"));
  // The supervisor still holds the task and may choose again.
  ASSERT_EQ(team().proxy("supervisor").tasks().size(), 1u);
  rap("supervisor").assign(packing("o2"), "packer");
  advance(std::chrono::milliseconds(100));
  EXPECT_EQ(holder("desk", "Pack Order", of("o2"), "Packer"), "packer");
}

// --- AND partners: a partner that loses its role holds the other (item 5) -----------------------

const std::string kRescueRoster = R"(<Roster>
  <Team Name="Rescue Team" MaxAsked="100%"/>
  <Rap Id="robot-1" Kind="robot" Adapter="scripted" Capacity="1">
    <Member Team="Rescue Team"/><Capability Name="Search" Value="1"/>
  </Rap>
  <Rap Id="medic-1" Kind="person" Adapter="scripted" Capacity="1">
    <Member Team="Rescue Team"/><Capability Name="Treat" Value="1"/>
  </Rap>
  <Rap Id="chief" Kind="person" Adapter="scripted" Capacity="0" AllocationExpert="true">
    <Member Team="Rescue Team"/><Autonomy Policy="autonomous" Perform="ask"/>
  </Rap>
</Roster>)";

constexpr const char* kRescuePlans = R"(<TeamPlans>
<TeamPlanTemplate Name="Rescue Civilian">
  <Team><Id Name="Rescue Team"/></Team>
  <Precondition><Key Name="building" Type="Input"/><Key Name="trapped" Value="True"/></Precondition>
  <Postcondition Type="achieved"><Key Name="rescued" Value="True"/></Postcondition>
  <Role Name="Search" Label="Robot"/>
  <Role Name="Treat" Label="Paramedic"/>
  <Constraint Type="AND" Roles="Robot Paramedic"/>
</TeamPlanTemplate>
<TeamPlanTemplate Name="Search Site">
  <Team><Id Name="Rescue Team"/></Team>
  <Precondition><Key Name="site" Type="Input"/><Key Name="collapsed" Value="True"/></Precondition>
  <Postcondition Type="achieved"><Key Name="searched" Value="True"/></Postcondition>
  <Role Name="Search" Label="Robot"/>
</TeamPlanTemplate>
</TeamPlans>)";

TEST_F(AllocationExperts, AnAndPartnerIsHeldWhenTheExpertReassignsTheOtherRolesHolder) {
  load(kRescueRoster, kRescuePlans);
  const RoleRef robot{"Rescue Civilian[building=b7]", "Robot"};
  const RoleRef paramedic{"Rescue Civilian[building=b7]", "Paramedic"};
  sense("robot-1", Belief("Civilian", "c-b7").set("building", "b7").set("trapped", true));
  advance(std::chrono::milliseconds(100));
  ASSERT_TRUE(rap("robot-1").holds(robot));
  ASSERT_TRUE(rap("medic-1").holds(paramedic));

  // A collapsed site needs the only robot; the chief sends it there.
  sense("robot-1", Belief("Site", "s1").set("site", "s1").set("collapsed", true));
  advance(std::chrono::milliseconds(100));
  const RoleRef search{"Search Site[site=s1]", "Robot"};
  ASSERT_EQ(rap("chief").holding(RoleKind::Allocation).size(), 1u);
  rap("chief").assign(search, "robot-1");
  advance(std::chrono::milliseconds(100));
  ASSERT_TRUE(rap("robot-1").holds(search));
  ASSERT_FALSE(rap("robot-1").holds(robot));

  // The paramedic must not go on alone: she is told to stop, but keeps her role.
  EXPECT_FALSE(rap("medic-1").holds(paramedic));
  ASSERT_FALSE(rap("medic-1").revocations().empty());
  EXPECT_EQ(rap("medic-1").revocations().back().reason, RevokeReason::PartnerLost);
  EXPECT_EQ(holder("medic-1", "Rescue Civilian", binding("building", "b7"), "Paramedic"),
            "medic-1");
  EXPECT_EQ(holder("robot-1", "Rescue Civilian", binding("building", "b7"), "Paramedic"),
            "medic-1");
  EXPECT_FALSE(holder("medic-1", "Rescue Civilian", binding("building", "b7"), "Robot"));

  // The robot's role went back to allocation and reached the chief; once it is filled again,
  // the two start together again.
  rap("robot-1").done(search);
  advance(std::chrono::milliseconds(100));
  rap("chief").assign(robot, "robot-1");
  advance(std::chrono::milliseconds(100));
  EXPECT_TRUE(rap("robot-1").holds(robot));
  EXPECT_TRUE(rap("medic-1").holds(paramedic));
  EXPECT_EQ(rap("medic-1").told().size(), 2u);
}

TEST_F(AllocationExperts, APausedAndPartnerHearsWhenThePlanEnds) {
  load(kRescueRoster, kRescuePlans);
  const RoleRef paramedic{"Rescue Civilian[building=b7]", "Paramedic"};
  sense("robot-1", Belief("Civilian", "c-b7").set("building", "b7").set("trapped", true));
  advance(std::chrono::milliseconds(100));
  ASSERT_TRUE(rap("medic-1").holds(paramedic));
  rap("robot-1").give_up({"Rescue Civilian[building=b7]", "Robot"}, "stuck");
  advance(std::chrono::milliseconds(100));
  ASSERT_EQ(rap("medic-1").revocations().size(), 1u);
  EXPECT_EQ(rap("medic-1").revocations()[0].reason, RevokeReason::PartnerLost);
  // She still has the role, paused; when the plan ends she hears that too.
  sense("medic-1", Belief("Civilian", "c-b7").set("building", "b7").set("rescued", true));
  advance(std::chrono::milliseconds(100));
  ASSERT_EQ(rap("medic-1").revocations().size(), 2u);
  EXPECT_EQ(rap("medic-1").revocations()[1].reason, RevokeReason::PlanEnded);
}

}  // namespace
}  // namespace rapteam::testing
