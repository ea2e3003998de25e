// Scenario files: what loads, what reads back, and the FILE:LINE:COL errors of malformed ones.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/rescue_team/scenario_file.hpp>

namespace {

using rapteam::rescue_team::load_scenario;
using rapteam::rescue_team::load_scenario_from_text;
using rapteam::rescue_team::to_scenario_xml;
using testing::HasSubstr;

std::string first_error(std::string_view xml) {
  auto loaded = load_scenario_from_text(xml, "city.xml");
  EXPECT_FALSE(loaded.ok());
  return loaded.errors.empty() ? std::string() : loaded.errors.front().str();
}

TEST(ScenarioFile, CityWhoseLotCountPassesTwoToThe31IsRefusedAtItsAttribute) {
  // 1000 x 1000 blocks of 100 x 100 lots: 10^10 lots, which wrapped an int and crashed run.
  EXPECT_EQ(first_error("<Scenario>\n"
                        "  <City BlocksX=\"1000\" BlocksY=\"1000\" LotsX=\"100\" LotsY=\"100\"/>\n"
                        "</Scenario>"),
            "city.xml:2:18: error: city.blocks_x: 1000 x 1000 blocks (city.blocks_y) of 100 x 100 "
            "lots (city.lots_x, city.lots_y) make 10000000000 lots; at most 1000000 are allowed");
  // Without BlocksX in the file, at the first dimension the file did write.
  EXPECT_THAT(first_error("<Scenario>\n  <City BlocksY=\"1000\" LotsX=\"100\" LotsY=\"100\"/>\n"
                          "</Scenario>"),
              HasSubstr("city.xml:2:18: error: city.blocks_x: 50 x 1000 blocks"));
  EXPECT_EQ(first_error("<Scenario>\n  <City BlocksX=\"50000\"/>\n</Scenario>"),
            "city.xml:2:18: error: city.blocks_x: 50000 must be between 1 and 1000");
}

TEST(ScenarioFile, CountsAboveTheScenarioLimitsAreRefusedAtTheirAttributes) {
  auto loaded = load_scenario_from_text(
      "<Scenario Steps=\"1000000000\">\n"
      "  <Civilians Count=\"1000000000\"/>\n"
      "  <Team Brigades=\"1000000000\" Robots=\"10001\" Paramedics=\"10001\"/>\n"
      "</Scenario>",
      "big.xml");
  ASSERT_FALSE(loaded.ok());
  std::vector<std::string> errors;
  for (const auto& e : loaded.errors) {
    errors.push_back(e.str());
  }
  EXPECT_THAT(errors,
              testing::UnorderedElementsAre(
                  "big.xml:1:18: error: steps: 1000000000 must be between 1 and 100000",
                  "big.xml:2:21: error: civilians.count: 1000000000 must be between 0 and 100000",
                  "big.xml:3:19: error: team.brigades: 1000000000 must be between 0 and 100000",
                  "big.xml:3:39: error: team.robots: 10001 must be between 0 and 10000",
                  "big.xml:3:58: error: team.paramedics: 10001 must be between 0 and 10000"));
  // The largest allowed counts load (and agree with rapteam run's --steps, --brigades ranges).
  EXPECT_TRUE(
      load_scenario_from_text(R"(<Scenario Steps="100000"><Team Brigades="100000" Robots="10000" )"
                              R"(Paramedics="10000"/></Scenario>)",
                              "max.xml")
          .ok());
  EXPECT_THAT(first_error(R"(<Scenario Steps="0"/>)"), HasSubstr("steps: 0 must be between 1"));
}

TEST(ScenarioFile, ADecimalWithAnExponentIsRefusedSayingSo) {
  EXPECT_EQ(first_error("<Scenario>\n  <Units ExtinguishRange=\"1e3\"/>\n</Scenario>"),
            "city.xml:2:27: error: attribute 'ExtinguishRange' of <Units> must be a number, "
            "written without an exponent (xs:decimal); found '1e3'");
  EXPECT_EQ(first_error("<Scenario>\n  <Units ExtinguishRange=\"far\"/>\n</Scenario>"),
            "city.xml:2:27: error: attribute 'ExtinguishRange' of <Units> must be a number; "
            "found 'far'");
}

TEST(ScenarioFile, ExtinguishRangeAgainstTheLotSizeIsLocatedAtTheCityAttributeThatMakesIt) {
  // The file writes no ExtinguishRange: the message is located at the BlockPitch that makes the
  // default range too short, not at 1:1.
  EXPECT_THAT(first_error("<Scenario>\n  <City BlockPitch=\"400\"/>\n"
                          "</Scenario>"),
              HasSubstr("city.xml:2:21: error: units.extinguish_range_m: "));
  // Written, it is located at the range itself.
  EXPECT_THAT(first_error("<Scenario>\n  <Units ExtinguishRange=\"1\"/>\n</Scenario>"),
              HasSubstr("city.xml:2:27: error: units.extinguish_range_m: "));
}

TEST(ScenarioFile, AnEmptyScenarioIsTheDefault) {
  auto loaded = load_scenario_from_text("<Scenario/>", "empty.xml");
  ASSERT_TRUE(loaded.ok());
  const auto& s = loaded.value->scenario;
  EXPECT_EQ(s.city.blocks_x, 50);
  EXPECT_EQ(s.ignitions.size(), 2u);
  EXPECT_EQ(s.team.brigades, 3);
  EXPECT_EQ(loaded.value->team.step_seconds, 30.0);
}

TEST(ScenarioFile, ReadsTheCityTheFiresTheTeamAndTheCoordination) {
  auto loaded = load_scenario_from_text(R"(
    <Scenario Name="two streets" Seed="9" Steps="40">
      <City BlocksX="8" BlocksY="4" Generate="false" RefugeCount="0">
        <Building Block="2 1" Lot="1 0" Area="144" Floors="1" Material="steel" Brokenness="30"/>
        <Building Block="3 1" Area="225" Floors="2"/>
      </City>
      <Units TankCapacity="5000" ViewRange="120"/>
      <Civilians Count="0"><Civilian Block="2 1" Lot="1 0" Buriedness="5"/></Civilians>
      <Team Brigades="2" Robots="0" Paramedics="0"><Start Unit="brigade-1" At="2 1"/></Team>
      <Ignition Step="3" Block="3 1"/>
      <Breakdown Step="10" Unit="brigade-2"/>
      <Coordination MaxAsked="0%" Chief="simulated-c" StepSeconds="20" FiresReported="2"/>
    </Scenario>)",
                                        "two-streets.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().str();
  const auto& s = loaded.value->scenario;
  EXPECT_EQ(s.name, "two streets");
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.steps, 40);
  EXPECT_EQ(s.city.blocks_x, 8);
  ASSERT_EQ(s.city.buildings.size(), 2u);
  EXPECT_EQ(s.city.buildings[0].material, rapteam::rescue::Material::Steel);
  EXPECT_EQ(s.city.buildings[0].lot.lot_x, 1);
  EXPECT_EQ(s.units.tank_capacity, 5000);
  ASSERT_EQ(s.civilians.listed.size(), 1u);
  EXPECT_EQ(s.civilians.listed[0].buriedness, 5);
  ASSERT_EQ(s.ignitions.size(), 1u) << "a file's ignitions replace the default ones";
  EXPECT_EQ(s.ignitions[0].step, 3);
  ASSERT_EQ(s.team.starts.size(), 1u);
  EXPECT_EQ(s.breakdowns.size(), 1u);
  const auto& t = loaded.value->team;
  ASSERT_TRUE(t.max_asked.has_value());
  EXPECT_EQ(t.max_asked->str(), "0%");
  EXPECT_EQ(t.chief.profile.name, "C");
  EXPECT_EQ(t.step_seconds, 20.0);
  EXPECT_EQ(t.fires_reported, 2);
}

TEST(ScenarioFile, WritingAndReadingBackGivesTheSameScenario) {
  rapteam::rescue_team::ScenarioFile file;
  file.scenario = rapteam::rescue::default_scenario();
  file.scenario.breakdowns = {{12, "brigade-2"}};
  file.team.max_asked = rapteam::top::MaxAsked::infinite();
  file.team.capability.distance_scale_m = 750.0;
  const std::string xml = to_scenario_xml(file);
  auto loaded = load_scenario_from_text(xml, "written.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().str() << "\n" << xml;
  EXPECT_EQ(to_scenario_xml(*loaded.value), xml);
}

// <Crowd> (docs/sdv.md, "Determine priority") turns the crowd on; without it there is none.
TEST(ScenarioFile, ACrowdElementTurnsOnTheCrowdAndReadsBack) {
  auto none = load_scenario_from_text("<Scenario/>", "empty.xml");
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none.value->team.crowd.enabled);
  EXPECT_THAT(to_scenario_xml(*none.value), testing::Not(HasSubstr("<Crowd")));

  auto loaded = load_scenario_from_text(
      R"(<Scenario><Crowd Every="3" Priority="0.8" Leaders="2" Noise="0"/></Scenario>)", "c.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().str();
  const auto& c = loaded.value->team.crowd;
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.every_steps, 3);
  EXPECT_EQ(c.priority, 0.8);
  EXPECT_EQ(c.period_s, 30.0);
  EXPECT_EQ(c.leaders, 2);
  EXPECT_EQ(c.followers, 12);
  EXPECT_EQ(c.noise, 0);
  const std::string xml = to_scenario_xml(*loaded.value);
  auto again = load_scenario_from_text(xml, "written.xml");
  ASSERT_TRUE(again.ok()) << again.errors.front().str() << "\n" << xml;
  EXPECT_EQ(to_scenario_xml(*again.value), xml);

  EXPECT_THAT(first_error("<Scenario>\n<Crowd Priority=\"1.5\"/>\n</Scenario>"),
              HasSubstr("city.xml:2:"));
  EXPECT_THAT(first_error("<Scenario>\n<Crowd Every=\"0\"/>\n</Scenario>"), HasSubstr("Every"));
  EXPECT_THAT(first_error("<Scenario>\n<Crowd Leaders=\"0\" Followers=\"0\" Noise=\"0\"/>\n"
                          "</Scenario>"),
              HasSubstr("city.xml:2:1: error: <Crowd> has nobody to vote"));
}

// Issue 10, item 10: 100,000 leaders, followers and noise each were accepted (15 s a round).
TEST(ScenarioFile, ACrowdLargerThanARunCanAffordIsALocatedError) {
  EXPECT_THAT(first_error("<Scenario>\n<Crowd Leaders=\"10001\"/>\n</Scenario>"),
              HasSubstr("city.xml:2:"));
  EXPECT_THAT(first_error("<Scenario>\n<Crowd Leaders=\"4000\" Followers=\"4000\" "
                          "Noise=\"4000\"/>\n</Scenario>"),
              HasSubstr("city.xml:2:1: error: <Crowd> has 12000 people; Leaders + Followers + "
                        "Noise must be at most 10000"));
}

// Issue 10, item 19: a camera whose search lattice the frame selector refuses passed validate and
// failed in run, unlocated; it is an error at the <Camera>, naming what to change.
TEST(ScenarioFile, ACameraWhoseSearchLatticeIsTooLargeIsAnErrorAtTheCamera) {
  const std::string error =
      first_error("<Scenario>\n  <Camera ZMin=\"0.01\" ZMax=\"100\" Eps=\"0.1\"/>\n</Scenario>");
  EXPECT_THAT(error, HasSubstr("city.xml:2:3: error: <Camera> over this 2500 x 1000 m city: "));
  EXPECT_THAT(error, HasSubstr("lattice"));
  const auto good = load_scenario_from_text(
      "<Scenario>\n  <Camera ZMin=\"25\" ZMax=\"100\" Eps=\"0.1\"/>\n</Scenario>", "city.xml");
  EXPECT_TRUE(good.ok()) << good.errors.front().str();
}

TEST(ScenarioFile, AMisspelledAttributeIsNamedWithItsPlaceAndTheLikelyName) {
  EXPECT_THAT(first_error("<Scenario>\n  <City BlockX=\"8\"/>\n</Scenario>"),
              HasSubstr("city.xml:2:"));
  EXPECT_THAT(first_error("<Scenario>\n  <City BlockX=\"8\"/>\n</Scenario>"), HasSubstr("BlockX"));
}

TEST(ScenarioFile, AnIgnitionOutsideTheCityPointsAtTheIgnition) {
  const std::string error = first_error(
      "<Scenario>\n"
      "  <City BlocksX=\"4\" BlocksY=\"2\"/>\n"
      "  <Ignition Step=\"0\" Block=\"9 1\"/>\n"
      "  <Team Brigades=\"1\" Robots=\"0\" Paramedics=\"0\"/>\n"
      "</Scenario>");
  EXPECT_THAT(error, HasSubstr("city.xml:3:3: error: ignitions[0]"));
}

TEST(ScenarioFile, ABadValueIsReportedWhereItIsWritten) {
  EXPECT_THAT(first_error("<Scenario>\n<Coordination MaxAsked=\"lots\"/>\n</Scenario>"),
              HasSubstr("city.xml:2:"));
  EXPECT_THAT(first_error("<Scenario>\n<Coordination Chief=\"simulated-d\"/>\n</Scenario>"),
              HasSubstr("simulated-a"));
  EXPECT_THAT(first_error("<Scenario>\n<Ignition Block=\"one two\"/>\n</Scenario>"),
              HasSubstr("city.xml:2:"));
  EXPECT_THAT(first_error("<Scenario>\n<Team Brigades=\"-3\"/>\n</Scenario>"),
              HasSubstr("city.xml:2:"));
}

TEST(ScenarioFile, NotXmlOrAnotherDocumentIsRejectedWithAPosition) {
  EXPECT_THAT(first_error("<Scenario><City></Scenario>"), HasSubstr("city.xml:1:"));
  EXPECT_THAT(first_error("<Roster/>"), HasSubstr("city.xml:1:1"));
  EXPECT_THAT(first_error(""), HasSubstr("city.xml:"));
}

TEST(ScenarioFile, TheShippedExampleLoads) {
  auto loaded = load_scenario(RAPTEAM_SOURCE_DIR "/plans/rescue/scenarios/single-fire.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().str();
  auto missing = load_scenario(RAPTEAM_SOURCE_DIR "/plans/rescue/scenarios/no-such-file.xml");
  ASSERT_FALSE(missing.ok());
  EXPECT_THAT(missing.errors.front().str(), HasSubstr("no-such-file.xml"));
}

}  // namespace
