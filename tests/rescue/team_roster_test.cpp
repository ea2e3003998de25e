// The rescue team's roster is built in code, not parsed from generated XML: a team of any size
// the scenario allows, and mistakes an adapter finds located in the user's scenario file.
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/rescue_team/scenario_file.hpp>
#include <rapteam/rescue_team/team_run.hpp>
#include <rapteam/rescue_team/team_setup.hpp>
#include <rapteam/top/loader.hpp>

namespace {

namespace rt = rapteam::rescue_team;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

TEST(RescueRoster, AThirtyThousandBrigadeTeamIsBuiltWithNoDocumentLimitInTheWay) {
  rapteam::rescue::TeamComposition team;
  team.brigades = 30000;
  team.robots = 2;
  team.paramedics = 1;
  const auto roster = rt::make_roster(team, rt::TeamParameters{});
  EXPECT_EQ(roster.raps().size(), 30000u + 2u + 1u + 1u) << "and the fire chief";
  ASSERT_NE(roster.find_rap("brigade-30000"), nullptr);
  EXPECT_EQ(roster.find_rap("brigade-30000")->adapter, "rescue.brigade");
  // Its text, which only the store keeps, is larger than one XML document may be: going
  // through it, as the team once did, refused the run.
  EXPECT_GT(rt::roster_to_xml(roster).size(), std::size_t{4} << 20);
}

TEST(RescueRoster, TheStoredTextLoadsBackToTheSameTeam) {
  rapteam::rescue::TeamComposition team;
  team.brigades = 3;
  team.robots = 1;
  team.paramedics = 1;
  rt::TeamParameters params;
  params.crowd.enabled = true;
  params.camera.enabled = true;
  params.chief = *rt::ChiefSpec::parse("autonomous");
  params.recirculation_delay_s = 0.000001;  // written without an exponent
  const auto built = rt::make_roster(team, params, {1000.0, 800.0});
  const auto loaded = rapteam::top::load_roster_from_text(rt::roster_to_xml(built), "stored");
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().str();
  const auto& back = *loaded.value;
  ASSERT_EQ(back.raps().size(), built.raps().size());
  for (std::size_t i = 0; i < built.raps().size(); ++i) {
    const auto& a = built.raps()[i];
    const auto& b = back.raps()[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.adapter, b.adapter);
    EXPECT_EQ(a.capacity, b.capacity);
    EXPECT_EQ(a.allocation_expert, b.allocation_expert);
    EXPECT_EQ(a.teams, b.teams);
    EXPECT_EQ(a.capabilities, b.capabilities);
    EXPECT_EQ(a.parameters, b.parameters) << a.id;
    EXPECT_EQ(a.autonomy.mode, b.autonomy.mode) << a.id;
    EXPECT_EQ(a.autonomy.perform, b.autonomy.perform) << a.id;
  }
  ASSERT_EQ(back.teams().size(), 1u);
  EXPECT_EQ(back.teams()[0].max_asked.str(), built.teams()[0].max_asked.str());
  EXPECT_EQ(back.teams()[0].recirculation_delay, built.teams()[0].recirculation_delay);
  EXPECT_EQ(back.teams()[0].communication.cost_of_miscoordination,
            built.teams()[0].communication.cost_of_miscoordination);
}

TEST(RescueRoster, ACameraMistakeAnAdapterFindsIsLocatedInTheScenarioFile) {
  const auto file = rt::load_scenario_from_text(R"(<?xml version="1.0"?>
<Scenario Name="tiny period" Steps="2">
  <Camera Period="0.0000001"/>
</Scenario>
)",
                                                "mine.xml");
  ASSERT_TRUE(file.ok()) << file.errors.front().str();
  try {
    rt::TeamRun run(*file.value);
    FAIL() << "a camera period below a microsecond ran";
  } catch (const std::exception& e) {
    EXPECT_THAT(e.what(), HasSubstr("mine.xml:3:3"));
    EXPECT_THAT(e.what(), HasSubstr("period"));
    EXPECT_THAT(e.what(), Not(HasSubstr("generated-roster.xml")));
  }
}

// Found by fuzz_scenario_numbers: a value whose shortest text has an exponent was written so,
// and the stored scenario did not load again (the reader takes xs:decimal).
TEST(ScenarioWriter, LargeAndTinyNumbersAreWrittenWithoutExponentAndReadBack) {
  const auto file = rt::load_scenario_from_text(R"(<?xml version="1.0"?>
<Scenario Name="far" Steps="2">
  <Units ExtinguishRange="1844674407370955161609551616" ViewRange="0.0000001"/>
</Scenario>
)",
                                                "far.xml");
  ASSERT_TRUE(file.ok()) << file.errors.front().str();
  const std::string written = rt::to_scenario_xml(*file.value);
  EXPECT_THAT(written, HasSubstr(R"(ExtinguishRange="1844674407370955200000000000")"));
  EXPECT_THAT(written, HasSubstr(R"(ViewRange="0.0000001")"));
  const auto again = rt::load_scenario_from_text(written, "written.xml");
  ASSERT_TRUE(again.ok()) << again.errors.front().str();
  EXPECT_EQ(again.value->scenario.units.extinguish_range_m,
            file.value->scenario.units.extinguish_range_m);
  EXPECT_EQ(again.value->scenario.units.view_range_m, file.value->scenario.units.view_range_m);
}

}  // namespace
