// Algorithm 1, startTeamPlan: one plan instance per distinct binding of a template's inputs,
// whoever instantiates it and however often the belief changes.
#include <gtest/gtest.h>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

class Instantiation : public PlanTest {};

TEST_F(Instantiation, OnePlanPerBurningBuilding) {
  load(rescue_roster(), kFightFire);
  sense("brigade-1", fire("b3"));
  sense("brigade-1", fire("b4"));
  settle();
  EXPECT_EQ(team().active_plans("Fight Fire"),
            (std::vector<std::string>{"Fight Fire[location=b3]", "Fight Fire[location=b4]"}));
  // brigade-1 took the first fire itself and passed the second to the next most capable.
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b3"), "Primary"), "brigade-1");
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b4"), "Primary"), "brigade-2");
}

TEST_F(Instantiation, AChangedBeliefAboutTheSameBuildingMakesNoSecondPlan) {
  load(rescue_roster(), kFightFire);
  sense("brigade-1", fire("b3"));
  settle();
  sense("brigade-1", fire("b3").set("intensity", 0.7));
  settle();
  EXPECT_EQ(team().active_plans("Fight Fire").size(), 1u);
  EXPECT_EQ(team().proxy("brigade-1").counters().plans_instantiated, 1u);
}

TEST_F(Instantiation, TwoProxiesThatSeeTheSameFireAtOnceEndUpWithOnePlanAndOneHolder) {
  load(rescue_roster(), kFightFire);
  sense("brigade-1", fire("b3"));
  sense("brigade-2", fire("b3"));
  settle();
  EXPECT_EQ(team().active_plans("Fight Fire"), std::vector<std::string>{"Fight Fire[location=b3]"});
  // Both took the role at the same moment; the tie goes to the lower id, everywhere.
  EXPECT_EQ(team().holders("Fight Fire", at("b3"), "Primary"), std::vector<RapId>{"brigade-1"});
  for (const char* proxy : {"brigade-1", "brigade-2", "brigade-3", "chief"}) {
    EXPECT_EQ(holder(proxy, "Fight Fire", at("b3"), "Primary"), "brigade-1") << proxy;
  }
  // The observer can do no role of the plan: it is not told of it (docs/communication.md, "Who
  // hears of a plan"; seed 003: "incapable RAPs may never know anything about it").
  EXPECT_EQ(plan("observer", "Fight Fire", at("b3")), nullptr);
  ASSERT_EQ(rap("brigade-2").revocations().size(), 1u);
  EXPECT_EQ(rap("brigade-2").revocations()[0].reason, RevokeReason::Reassigned);
  EXPECT_TRUE(rap("brigade-1").holds({"Fight Fire[location=b3]", "Primary"}));
}

TEST_F(Instantiation, ManyProxiesSeeingOneFireAgreeOnOneHolderAndEachRelaysItOnce) {
  // Thirty brigades of equal capability all see the fire at the same moment: thirty claims, one
  // winner (the lowest id). Each proxy passes on a holder it learned once, so the claims cost
  // messages in proportion to claims times members, not to every pair of members echoing.
  constexpr int kBrigades = 30;
  std::string roster = R"(<Roster><Team Name="Response Team" MaxAsked="100%"/>)";
  for (int i = 10; i < 10 + kBrigades; ++i) {
    roster += R"(<Rap Id="brigade-)" + std::to_string(i) +
              R"(" Kind="agent" Adapter="scripted" Capacity="1"><Member Team="Response Team"/>)"
              R"(<Capability Name="FightFire" Value="0.5"/></Rap>)";
  }
  roster += "</Roster>";
  load(roster, kFightFire);
  for (int i = 10; i < 10 + kBrigades; ++i) {
    sense("brigade-" + std::to_string(i), fire("b3"));
  }
  settle();
  EXPECT_EQ(team().holders("Fight Fire", at("b3"), "Primary"), std::vector<RapId>{"brigade-10"});
  for (int i = 10; i < 10 + kBrigades; ++i) {
    const std::string id = "brigade-" + std::to_string(i);
    EXPECT_EQ(holder(id, "Fight Fire", at("b3"), "Primary"), "brigade-10") << id;
    EXPECT_EQ(rap(id).holds({"Fight Fire[location=b3]", "Primary"}), i == 10) << id;
  }
  EXPECT_LE(messages(MessageType::RoleAccepted), 2u * kBrigades * kBrigades);
}

TEST_F(Instantiation, ABeliefThatDoesNotMatchThePreconditionStartsNothing) {
  load(rescue_roster(), kFightFire);
  sense("brigade-1", fire("b3", /*extinguished=*/true));
  sense("brigade-1", Belief("Fire", "b5").set("extinguished", false));  // no location
  settle();
  EXPECT_TRUE(team().active_plans("Fight Fire").empty());
}

TEST_F(Instantiation, OnlySensedBeliefsInstantiateUnderTheSensedOnlyPolicy) {
  HarnessOptions options;
  options.team.params.instantiation = coordination::Params::Instantiation::SensedOnly;
  load(rescue_roster(), kFightFire, options);
  team().proxy("brigade-1").inject(fire("b3"), state::Origin::Peer);
  settle();
  EXPECT_TRUE(team().active_plans("Fight Fire").empty());
  sense("brigade-1", fire("b4"));
  settle();
  EXPECT_EQ(team().active_plans("Fight Fire"), std::vector<std::string>{"Fight Fire[location=b4]"});
}

// Issue 9, item 6: the evidence a plan-ended carries tells each member why the plan ended; it
// must not make every member the owner of another plan that evidence happens to start (seed 003,
// Algorithm 1 starts plans on a proxy's own beliefs). The proxy that saw the change starts the
// next plan once and establishes it with the team; the others join it.
TEST_F(Instantiation, EvidenceRelayedWithPlanEndedStartsNoPlanAtTheReceivers) {
  load(rescue_roster(), R"(<TeamPlans>
<TeamPlanTemplate Name="Pick">
  <Team><Id Name="Response Team"/></Team>
  <Precondition><Key Name="order" Type="Input"/><Key Name="ready" Value="true"/></Precondition>
  <Postcondition Type="achieved"><Key Name="picked" Value="true"/></Postcondition>
  <Role Name="Pick" Capability="FightFire"/>
</TeamPlanTemplate>
<TeamPlanTemplate Name="Pack">
  <Team><Id Name="Response Team"/></Team>
  <Precondition><Key Name="order" Type="Input"/><Key Name="picked" Value="true"/></Precondition>
  <Postcondition Type="achieved"><Key Name="packed" Value="true"/></Postcondition>
  <Role Name="Pack" Capability="FightFire"/>
</TeamPlanTemplate>
</TeamPlans>)");
  const auto order = [] { return Belief("Order", "o1").set("order", "o1").set("ready", true); };
  sense("observer", order());
  settle();
  // The observer told its 4 teammates: 3 by plan-established, brigade-1 by the pass of Pick's
  // role, which stands in for it (docs/communication.md, "One message for the same news").
  ASSERT_EQ(messages(MessageType::PlanEstablished), 3u);
  sense("observer", order().set("picked", true));  // ends Pick, starts Pack
  settle();
  const Binding o1 = binding("order", "o1");
  std::uint64_t instantiated = 0;
  for (const char* proxy : {"brigade-1", "brigade-2", "brigade-3", "chief", "observer"}) {
    instantiated += team().proxy(proxy).counters().plans_instantiated;
    // Everyone was told why Pick ended and believes it; only the observer owns Pack.
    ASSERT_NE(team().proxy(proxy).belief("Order", "o1"), nullptr) << proxy;
    EXPECT_EQ(*team().proxy(proxy).belief("Order", "o1")->belief.get("picked"), Value(true));
    ASSERT_NE(plan(proxy, "Pick", o1), nullptr) << proxy;
    EXPECT_EQ(plan(proxy, "Pick", o1)->ended, rapteam::Termination::Achieved) << proxy;
    ASSERT_NE(plan(proxy, "Pack", o1), nullptr) << proxy;
    EXPECT_TRUE(plan(proxy, "Pack", o1)->active()) << proxy;
    EXPECT_EQ(plan(proxy, "Pack", o1)->instantiated_here, std::string(proxy) == "observer")
        << proxy;
  }
  EXPECT_EQ(instantiated, 2u);                            // Pick once, Pack once
  EXPECT_EQ(messages(MessageType::PlanEstablished), 6u);  // 3 for Pick, 3 for Pack
  EXPECT_EQ(team().holders("Pack", o1, "Pack"), std::vector<RapId>{"brigade-1"});
}

TEST_F(Instantiation, OrOfAndPreconditions) {
  load(rescue_roster(), R"(
<TeamPlanTemplate Name="Search Building">
  <Team><Id Name="Response Team"/></Team>
  <Precondition>
    <Key Name="building" Type="Input"/>
    <Key Name="collapsed" Value="True"/>
  </Precondition>
  <Precondition>
    <Key Name="building" Type="Input"/>
    <Key Name="smoke" Value="True"/>
    <Key Name="occupied" Value="True"/>
  </Precondition>
  <Role Name="FightFire" Label="Searcher"/>
</TeamPlanTemplate>)");
  auto building = [](const std::string& id) { return Belief("Building", id).set("building", id); };
  sense("observer", building("smoky").set("smoke", true));  // half of the second group
  sense("observer", building("empty").set("smoke", true).set("occupied", false));
  sense("observer", building("fallen").set("collapsed", true));  // the first group
  settle();
  EXPECT_EQ(team().active_plans("Search Building"),
            std::vector<std::string>{"Search Building[building=fallen]"});
  sense("observer", building("smoky").set("smoke", true).set("occupied", true));  // now whole
  settle();
  EXPECT_EQ(team().active_plans("Search Building"),
            (std::vector<std::string>{"Search Building[building=fallen]",
                                      "Search Building[building=smoky]"}));
}

TEST_F(Instantiation, AFireThatBurnsAgainAfterItsPlanEndedGetsANewIncarnation) {
  load(rescue_roster(), kFightFire);
  sense("brigade-1", fire("b3"));
  settle();
  sense("brigade-1", fire("b3", true));
  settle();
  EXPECT_TRUE(team().active_plans("Fight Fire").empty());
  sense("brigade-1", fire("b3").set("rekindled", true));
  settle();
  EXPECT_EQ(team().active_plans("Fight Fire"),
            std::vector<std::string>{"Fight Fire[location=b3]#2"});
}

}  // namespace
}  // namespace rapteam::testing
