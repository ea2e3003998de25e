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
  for (const char* proxy : {"brigade-1", "brigade-2", "brigade-3", "chief", "observer"}) {
    EXPECT_EQ(holder(proxy, "Fight Fire", at("b3"), "Primary"), "brigade-1") << proxy;
  }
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
