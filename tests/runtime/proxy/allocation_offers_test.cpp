// Role offers (seed 003, Algorithm 3 with Algorithm 2): to whom a role is offered, in what order,
// how often a RAP that said no is asked again, the acceptance threshold, capacity whoever decides,
// and what happens when every allocation expert declines (docs/role-allocation.md).
#include <algorithm>

#include <gtest/gtest.h>

#include <rapteam/semantics/priority.hpp>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

/// A person who fights fires (asked about every offer) and an observer that senses fires but
/// cannot fight them; no allocation expert.
std::string person_roster(const std::string& max_asked, const std::string& delay) {
  return R"(<Roster>
  <Team Name="Response Team" MaxAsked=")" +
         max_asked + R"(" RecirculationDelay=")" + delay + R"("/>
  <Rap Id="alice" Kind="person" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="1"/>
    <Autonomy Policy="ask"/>
  </Rap>
  <Rap Id="observer" Kind="agent" Adapter="scripted">
    <Member Team="Response Team"/>
  </Rap>
</Roster>)";
}

/// Two brigades and two fire chiefs who are asked about every allocation role they are offered.
std::string two_chiefs_roster(const std::string& max_asked) {
  return R"(<Roster>
  <Team Name="Response Team" MaxAsked=")" +
         max_asked + R"(" RecirculationDelay="1"/>
  <Rap Id="brigade-1" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="0.9"/>
  </Rap>
  <Rap Id="brigade-2" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="0.6"/>
  </Rap>
  <Rap Id="chief-1" Kind="person" Adapter="scripted" AllocationExpert="true">
    <Member Team="Response Team"/>
    <Autonomy Policy="ask"/>
  </Rap>
  <Rap Id="chief-2" Kind="person" Adapter="scripted" AllocationExpert="true">
    <Member Team="Response Team"/>
    <Autonomy Policy="ask"/>
  </Rap>
  <Rap Id="observer" Kind="agent" Adapter="scripted">
    <Member Team="Response Team"/>
  </Rap>
</Roster>)";
}

/// A supervisor of capacity 1 who approves orders, with the given autonomy policy.
std::string supervisor_roster(const std::string& policy) {
  return R"(<Roster>
  <Team Name="Warehouse" MaxAsked="100%" RecirculationDelay="1"/>
  <Rap Id="supervisor" Kind="person" Adapter="scripted" Capacity="1">
    <Member Team="Warehouse"/>
    <Capability Name="Approve" Value="1"/>
    <Autonomy Policy=")" +
         policy + R"("/>
  </Rap>
  <Rap Id="clerk" Kind="agent" Adapter="scripted" Capacity="0">
    <Member Team="Warehouse"/>
  </Rap>
</Roster>)";
}

constexpr const char* kApproval = R"(
<TeamPlanTemplate Name="Ship Order">
  <Team><Id Name="Warehouse"/></Team>
  <Precondition><Key Name="order" Type="Input"/><Key Name="shipped" Value="False"/></Precondition>
  <Role Name="Approve" Label="Approval"/>
</TeamPlanTemplate>)";

Belief order(const std::string& id) {
  return Belief("Order", id).set("order", id).set("shipped", false);
}

Belief priority(const std::string& location, double value) {
  Belief b(std::string(proxy::kPriorityClass), location);
  b.set("location", location).set(std::string(proxy::kPriorityField), value);
  return b;
}

class AllocationOffers : public PlanTest {
 protected:
  std::size_t offers_of(const std::string& rap_id, const RoleRef& role) {
    const auto& offers = rap(rap_id).offers();
    return static_cast<std::size_t>(std::count_if(
        offers.begin(), offers.end(), [&](const auto& o) { return o.role.role == role; }));
  }

  /// Allocation passes at a level, as (from, to) pairs, from the message trace.
  std::vector<std::string> passes(std::uint32_t level) {
    std::vector<std::string> out;
    for (const auto& entry : team().team().transport().trace()) {
      if (entry.type == MessageType::AllocationPass &&
          entry.subject.ends_with(" level " + std::to_string(level))) {
        out.push_back(entry.from + "->" + entry.to);
      }
    }
    return out;
  }

  HarnessOptions traced() {
    HarnessOptions options;
    options.team.trace = true;
    return options;
  }

  const RoleRef b3{"Fight Fire[location=b3]", "Primary"};
};

// Issue 9, item 1: a person who said no was asked again every recirculation round, forever.
TEST_F(AllocationOffers, ARapThatRejectedIsNotOfferedTheSameRoleAgainUntilSomethingChanged) {
  load(person_roster("100%", "1"), kFightFire);
  rap("alice").answer_offers(ScriptedRap::Answer::Reject);
  sense("observer", fire("b3"));
  advance(seconds(70));
  EXPECT_EQ(offers_of("alice", b3), 1u) << "nothing changed: she is not asked again";
  // With nothing left that could change an answer, the team goes idle.
  settle();
  EXPECT_EQ(offers_of("alice", b3), 1u);
  // The role's priority changed: that may change her answer, so she is asked once more.
  team().proxy("alice").inject(priority("b3", 0.9));
  advance(seconds(10));
  EXPECT_EQ(offers_of("alice", b3), 2u);
  EXPECT_DOUBLE_EQ(rap("alice").offers().back().role.priority, 0.9);
}

TEST_F(AllocationOffers, ARapThatRejectedIsNotAskedAgainFasterThanTheRecirculationDelay) {
  load(person_roster("100%", "5"), kFightFire);
  rap("alice").answer_offers(ScriptedRap::Answer::Reject);
  sense("observer", fire("b3"));
  advance(seconds(1));
  ASSERT_EQ(offers_of("alice", b3), 1u);
  // Her capability changed a second after she said no: she may be asked again, but only once the
  // recirculation delay (5 s) has passed since the round ended.
  rap("alice").context().report_capability("FightFire", 0.8);
  advance(seconds(3));
  EXPECT_EQ(offers_of("alice", b3), 1u) << "within the recirculation delay";
  advance(seconds(3));
  EXPECT_EQ(offers_of("alice", b3), 2u);
  advance(seconds(60));
  EXPECT_EQ(offers_of("alice", b3), 2u) << "nothing changed since";
}

TEST_F(AllocationOffers, ARapThatRejectedIsNotAskedAgainWhileTheRoleCirculatesUnderInfinite) {
  load(person_roster("infinite", "1"), kFightFire);
  rap("alice").answer_offers(ScriptedRap::Answer::Reject);
  sense("observer", fire("b3"));
  advance(seconds(30));
  EXPECT_EQ(offers_of("alice", b3), 1u);
}

// Issue 9, item 2: a person who is asked held two roles with Capacity="1".
TEST_F(AllocationOffers, CapacityHoldsForARapWhoIsAsked) {
  for (const char* policy : {"ask", "autonomous"}) {
    SCOPED_TRACE(policy);
    load(supervisor_roster(policy), kApproval);
    sense("clerk", order("o1"));
    settle();
    sense("clerk", order("o2"));
    advance(seconds(30));
    EXPECT_EQ(rap("supervisor").holding().size(), 1u);
    EXPECT_EQ(team().proxy("supervisor").roles_held().size(), 1u);
    EXPECT_EQ(rap("supervisor").offers().size(), std::string(policy) == "ask" ? 1u : 0u)
        << "at capacity, with nothing worth a swap, she is not asked";
  }
}

TEST_F(AllocationOffers, CapacityHoldsWhenAPersonAcceptsTwoOffersThatWereOpenAtOnce) {
  load(supervisor_roster("ask"), kApproval);
  rap("supervisor").answer_offers(ScriptedRap::Answer::Accept, seconds(5));
  sense("clerk", order("o1"));
  sense("clerk", order("o2"));
  advance(seconds(30));
  EXPECT_EQ(rap("supervisor").offers().size(), 2u) << "both offers were made while she was free";
  EXPECT_EQ(rap("supervisor").holding().size(), 1u);
  EXPECT_EQ(team().proxy("supervisor").roles_held().size(), 1u);
}

// Issue 9, item 7: a busy RAP whose capability x 0.25 beat a free one's was asked first.
TEST_F(AllocationOffers, SelectOffersTheRoleToEveryFreeRapBeforeABusyOne) {
  load(R"(<Roster>
  <Team Name="Response Team" MaxAsked="100%"/>
  <Rap Id="brigade-1" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="0.9"/>
  </Rap>
  <Rap Id="brigade-2" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="0.2"/>
  </Rap>
  <Rap Id="observer" Kind="agent" Adapter="scripted"><Member Team="Response Team"/></Rap>
</Roster>)",
       kFightFire, traced());
  sense("observer", fire("b1"));
  settle();
  ASSERT_EQ(holder("observer", "Fight Fire", at("b1"), "Primary"), "brigade-1");
  sense("observer", fire("b9"));
  settle();
  EXPECT_EQ(holder("observer", "Fight Fire", at("b9"), "Primary"), "brigade-2");
  // Straight to the free brigade: no wasted hop through the busy one.
  EXPECT_EQ(passes(1), (std::vector<std::string>{"observer->brigade-1", "observer->brigade-2"}));
}

// Issue 9, item 10: the acceptance threshold is inclusive.
TEST_F(AllocationOffers, AProxyAcceptsARoleWhoseCapabilityIsExactlyMinCapability) {
  for (const auto& [capability, accepted] :
       std::vector<std::pair<std::string, bool>>{{"0.5", true}, {"0.49", false}}) {
    SCOPED_TRACE(capability);
    load(R"(<Roster>
  <Team Name="Response Team" MaxAsked="100%"/>
  <Rap Id="brigade-1" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/><Capability Name="FightFire" Value=")" +
             capability + R"("/>
    <Autonomy Policy="autonomous" MinCapability="0.5"/>
  </Rap>
  <Rap Id="observer" Kind="agent" Adapter="scripted"><Member Team="Response Team"/></Rap>
</Roster>)",
         kFightFire);
    sense("observer", fire("b3"));
    advance(seconds(5));
    EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary").has_value(), accepted);
  }
}

// Issue 9, item 11: when every expert declined, the task bounced between them once per
// recirculation delay for ever and never went back to the brigades.
TEST_F(AllocationOffers,
       WhenEveryExpertDeclinesTheyAreNotAskedAgainAndTheRoleReturnsToTheBrigades) {
  load(two_chiefs_roster("0%"), kFightFire, traced());
  rap("chief-1").answer_offers(ScriptedRap::Answer::Reject);
  rap("chief-2").answer_offers(ScriptedRap::Answer::Reject);
  sense("brigade-1", fire("b1"));
  sense("brigade-2", fire("b2"));
  settle();
  sense("observer", fire("b3"));
  advance(seconds(65));
  EXPECT_EQ(offers_of("chief-1", b3), 1u);
  EXPECT_EQ(offers_of("chief-2", b3), 1u);
  EXPECT_LE(passes(2).size(), 2u) << "observer -> one chief -> the other, once";
  EXPECT_FALSE(holder("observer", "Fight Fire", at("b3"), "Primary"));
  // brigade-2's fire is out: the role goes back to the brigades, and the free one takes it.
  sense("brigade-2", fire("b2", true));
  advance(seconds(10));
  EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-2");
  EXPECT_EQ(offers_of("chief-1", b3), 1u);
  EXPECT_EQ(offers_of("chief-2", b3), 1u);
}

TEST_F(AllocationOffers, AtHundredPercentARoundThatEndsWithEveryExpertDecliningIsNotRepeated) {
  load(two_chiefs_roster("100%"), kFightFire, traced());
  rap("chief-1").answer_offers(ScriptedRap::Answer::Reject);
  rap("chief-2").answer_offers(ScriptedRap::Answer::Reject);
  sense("brigade-1", fire("b1"));
  sense("brigade-2", fire("b2"));
  settle();
  sense("observer", fire("b3"));
  advance(seconds(65));
  EXPECT_EQ(offers_of("chief-1", b3), 1u);
  EXPECT_EQ(offers_of("chief-2", b3), 1u);
  EXPECT_EQ(passes(1).size(), 2u) << "each brigade once";
  EXPECT_LE(passes(2).size(), 2u);
  settle();  // nothing left to do
}

}  // namespace
}  // namespace rapteam::testing
