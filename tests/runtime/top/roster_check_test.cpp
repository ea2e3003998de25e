// Plans checked against the roster they will run with: the team exists, and every role has at
// least one RAP of that team able to fill it. Errors point into the plan file.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/top/loader.hpp>

namespace rapteam::top {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

const char* kRoster = R"(<Roster>
  <Team Name="Response Team"/>
  <Team Name="Medics"/>
  <Rap Id="brigade-1" Kind="agent"><Member Team="Response Team"/>
    <Capability Name="FightFire" Value="0.9"/></Rap>
  <Rap Id="medic-1" Kind="agent"><Member Team="Medics"/>
    <Capability Name="Heal" Value="0.8"/><Capability Name="Search" Value="0"/></Rap>
</Roster>)";

std::vector<std::string> check(std::string_view plans) {
  auto library = load_plans_from_text(plans, "p.xml");
  auto roster = load_roster_from_text(kRoster, "r.xml");
  EXPECT_TRUE(library.ok()) << library.errors.front().str();
  EXPECT_TRUE(roster.ok()) << roster.errors.front().str();
  std::vector<std::string> out;
  for (const auto& d : check_plans_against_roster(library.get(), roster.get())) {
    out.push_back(d.str());
  }
  return out;
}

TEST(PlansAgainstRoster, Figure2FitsTheRescueRoster) {
  const std::string dir = std::string(RAPTEAM_SOURCE_DIR) + "/plans/rescue/";
  auto library = load_plans({dir + "fight-fire.xml"});
  auto roster = load_roster(dir + "roster.xml");
  EXPECT_THAT(check_plans_against_roster(library.get(), roster.get()), IsEmpty());
}

TEST(PlansAgainstRoster, UnknownTeam) {
  EXPECT_THAT(check(R"(<TeamPlanTemplate Name="A">
  <Team><Id Name="Respons Team"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
</TeamPlanTemplate>)"),
              ElementsAre("p.xml:2:19: error: plan 'A' is for unknown team 'Respons Team'; did "
                          "you mean 'Response Team'?"));
  EXPECT_THAT(check(R"(<TeamPlanTemplate Name="A">
  <Team><Id Name="Police"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
</TeamPlanTemplate>)"),
              ElementsAre("p.xml:2:19: error: plan 'A' is for unknown team 'Police'; the roster "
                          "defines Response Team, Medics"));
}

TEST(PlansAgainstRoster, ARoleNoMemberCanFill) {
  EXPECT_THAT(
      check(R"(<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
  <Role Name="FightFire" Label="Primary"/>
  <Role Name="Heal"/>
  <Role Name="Dig" Label="Second" Capability="FightFire"/>
</TeamPlanTemplate>)"),
      // A medic can heal, but is not in the Response Team.
      ElementsAre("p.xml:5:3: error: role 'Heal' needs capability 'Heal', which no RAP of team "
                  "'Response Team' has; RAP 'medic-1' has it, but is not a member of team "
                  "'Response Team'"));
  // A capability of 0 is no capability.
  EXPECT_THAT(check(R"(<TeamPlanTemplate Name="Search">
  <Team><Id Name="Medics"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
  <Role Name="FightFire" Label="Primary" Capability="Search"/>
</TeamPlanTemplate>)"),
              ElementsAre("p.xml:4:3: error: role 'FightFire' (Primary) needs capability "
                          "'Search', which no RAP of team 'Medics' has; the nearest capability "
                          "team 'Medics' has is 'Heal'"));
}

TEST(PlansAgainstRoster, ACapabilityNobodyHasNamesTheNearestOneTheTeamHas) {
  EXPECT_THAT(check(R"(<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
  <Role Name="FightFires" Label="Primary"/>
</TeamPlanTemplate>)"),
              ElementsAre("p.xml:4:3: error: role 'FightFires' (Primary) needs capability "
                          "'FightFires', which no RAP of team 'Response Team' has; did you mean "
                          "'FightFire'?"));
}

std::vector<std::string> unused(std::string_view roster, std::string_view plans) {
  auto library = load_plans_from_text(plans, "p.xml");
  auto loaded = load_roster_from_text(roster, "r.xml");
  EXPECT_TRUE(library.ok() && loaded.ok());
  std::vector<std::string> out;
  for (const auto& d : check_capabilities_used(library.get(), loaded.get())) {
    EXPECT_EQ(d.severity, Diagnostic::Severity::Warning);
    out.push_back(d.str());
  }
  return out;
}

TEST(CapabilitiesUsed, ACapabilityNoPlanNeedsIsAWarningWithDidYouMean) {
  const char* plans = R"(<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="T"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
  <Role Name="FightFire" Label="Primary"/>
</TeamPlanTemplate>)";
  EXPECT_THAT(unused(R"(<Roster>
  <Team Name="T"/>
  <Rap Id="a" Kind="agent"><Member Team="T"/>
    <Capability Name="FightFire" Value="0.9"/><Capability Name="FightFier" Value="0.5"/></Rap>
  <Rap Id="b" Kind="agent"><Member Team="T"/>
    <Capability Name="FightFier" Value="0.5"/><Capability Name="Swim" Value="1"/></Rap>
</Roster>)",
                     plans),
              // Once per capability, at its first listing; a hint only for a likely typo.
              ElementsAre("r.xml:4:47: warning: RAP 'a' lists capability 'FightFier', which no "
                          "plan needs; did you mean 'FightFire'?",
                          "r.xml:6:47: warning: RAP 'b' lists capability 'Swim', which no plan "
                          "needs"));
  EXPECT_THAT(unused(R"(<Roster><Team Name="T"/><Rap Id="a" Kind="agent"><Member Team="T"/>
    <Capability Name="FightFire" Value="0.9"/></Rap></Roster>)",
                     plans),
              IsEmpty());
}

}  // namespace
}  // namespace rapteam::top
