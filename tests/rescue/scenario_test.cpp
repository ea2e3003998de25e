#include "rapteam/rescue/scenario.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hand_made_city.hpp"
#include "rapteam/rescue/simulation.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;
using namespace rapteam::rescue;

// The one message validate() gives about a field, failing the test if there is not exactly one.
std::string only_error(const Scenario& s) {
  const auto errors = validate(s);
  EXPECT_THAT(errors, SizeIs(1));
  return errors.empty() ? std::string() : errors.front();
}

TEST(Scenario, DefaultScenarioIsValidAndMatchesTheSeedsSetup) {
  const Scenario s = default_scenario();
  EXPECT_THAT(validate(s), IsEmpty());
  EXPECT_EQ(s.city.blocks_x, 50);
  EXPECT_EQ(s.city.blocks_y, 20);
  EXPECT_EQ(s.steps, 100);
  EXPECT_EQ(s.ignitions.size(), 2u);
  EXPECT_EQ(s.team.brigades, 3);
  EXPECT_EQ(s.units.tank_capacity, 7500);
  EXPECT_EQ(s.units.max_water_per_step, 500);
}

TEST(Scenario, IgnitionOutsideTheCityNamesTheFieldAndTheCitySize) {
  Scenario s = default_scenario();
  s.ignitions[1].lot = LotRef{60, 3, 0, 0};
  const std::string e = only_error(s);
  EXPECT_THAT(e, HasSubstr("ignitions[1].lot"));
  EXPECT_THAT(e, HasSubstr("block (60, 3)"));
  EXPECT_THAT(e, HasSubstr("50 x 20"));
}

TEST(Scenario, IgnitionOfARefugeIsRejected) {
  Scenario s = handmade::hand_made_city();
  const LotRef lot = handmade::add_building(s, {1, 1, 0, 0});
  s.city.buildings.back().refuge = true;
  s.ignitions.push_back({0, lot});
  EXPECT_THAT(only_error(s), HasSubstr("refuges do not burn"));
}

TEST(Scenario, IgnitionOfAnEmptyLotInAHandMadeCityIsRejected) {
  Scenario s = handmade::hand_made_city();
  handmade::add_building(s, {1, 1, 0, 0});
  s.ignitions.push_back({0, {2, 2, 1, 1}});
  EXPECT_THAT(only_error(s), HasSubstr("has no building"));
}

TEST(Scenario, EveryProblemIsReportedNotJustTheFirst) {
  Scenario s = default_scenario();
  s.steps = -1;
  s.units.max_water_per_step = -5;
  s.city.high_importance_share = 1.5;
  s.team.starts.push_back({"brigade-9", {0, 0}});
  const auto errors = validate(s);
  EXPECT_THAT(errors, SizeIs(4));
  EXPECT_THROW(Simulation{s}, std::invalid_argument);
}

TEST(Scenario, CityWhoseLotCountWouldWrapAnIntIsRefusedNotBuilt) {
  Scenario s = default_scenario();
  s.city.blocks_x = 1000;
  s.city.blocks_y = 1000;
  s.city.lots_x = 100;
  s.city.lots_y = 100;  // 10^10 lots: wrapped an int, and City::build wrote past its lot table
  EXPECT_THAT(validate(s),
              testing::Contains(HasSubstr("make 10000000000 lots; at most 1000000 are allowed")));
  EXPECT_THROW(Simulation{s}, std::invalid_argument);
  s.city.blocks_x = 46341;  // each dimension is bounded too
  EXPECT_THAT(validate(s), testing::Contains("city.blocks_x: 46341 must be between 1 and 1000"));
}

TEST(Scenario, CountsAreBoundedByTheScenarioLimits) {
  Scenario s = default_scenario();
  s.steps = ScenarioLimits::kMaxSteps + 1;
  s.team.brigades = ScenarioLimits::kMaxBrigades + 1;
  s.team.robots = ScenarioLimits::kMaxRobots + 1;
  s.team.paramedics = ScenarioLimits::kMaxParamedics + 1;
  s.civilians.count = ScenarioLimits::kMaxCivilians + 1;
  EXPECT_THAT(validate(s), SizeIs(5));
  s.steps = ScenarioLimits::kMaxSteps;
  s.team.brigades = ScenarioLimits::kMaxBrigades;
  s.team.robots = ScenarioLimits::kMaxRobots;
  s.team.paramedics = ScenarioLimits::kMaxParamedics;
  s.civilians.count = ScenarioLimits::kMaxCivilians;
  EXPECT_THAT(validate(s), IsEmpty());
}

TEST(Scenario, StartOfAnUnknownUnitSaysWhichUnitsExist) {
  Scenario s = default_scenario();
  s.team.starts.push_back({"brigade-x", {0, 0}});
  const std::string e = only_error(s);
  EXPECT_THAT(e, HasSubstr("'brigade-x'"));
  EXPECT_THAT(e, HasSubstr("3 brigades"));
}

TEST(Scenario, BuildingTooBigForItsLotIsRejected) {
  Scenario s = handmade::hand_made_city();
  handmade::add_building(s, {0, 0, 0, 0}, Material::Steel, 900.0);  // 30 m side, 20 m lot
  EXPECT_THAT(only_error(s), HasSubstr("does not fit in a 20 m lot"));
}

TEST(Scenario, ExtinguishRangeShorterThanTheWayToAnEntranceIsRejected) {
  Scenario s = default_scenario();
  s.units.extinguish_range_m = 10.0;
  EXPECT_THAT(only_error(s), HasSubstr("units.extinguish_range_m"));
}

TEST(Scenario, RandomCiviliansNeedDamagedBuildings) {
  Scenario s = handmade::hand_made_city();
  handmade::add_building(s, {0, 0, 0, 0});
  s.civilians.count = 3;
  EXPECT_THAT(only_error(s), HasSubstr("damaged buildings"));
  s.city.buildings.back().brokenness = 30;
  EXPECT_THAT(validate(s), IsEmpty());
}

TEST(Scenario, HandMadeCityWithoutBuildingsIsRejected) {
  const Scenario s = handmade::hand_made_city();
  EXPECT_THAT(only_error(s), HasSubstr("no buildings"));
}

TEST(Scenario, ResizeTeamDropsStartsAndBreakdownsOfUnitsThatNoLongerExist) {
  Scenario s = default_scenario();
  s.breakdowns.push_back({10, "brigade-3"});
  resize_team(s, 1, 1, 1);
  EXPECT_THAT(validate(s), IsEmpty());
  EXPECT_THAT(s.team.starts, SizeIs(3));  // brigade-1, robot-1, paramedic-1
  EXPECT_THAT(s.breakdowns, IsEmpty());
  resize_team(s, 10, 1, 1);
  EXPECT_THAT(validate(s), IsEmpty());
}

TEST(Scenario, UnitNamesAreKindDashNumber) {
  EXPECT_EQ(parse_unit_name("robot-12")->number, 12);
  EXPECT_EQ(parse_unit_name("paramedic-1")->kind, UnitKind::Paramedic);
  EXPECT_FALSE(parse_unit_name("robot-0"));
  EXPECT_FALSE(parse_unit_name("robot-01"));
  EXPECT_FALSE(parse_unit_name("robot-"));
  EXPECT_FALSE(parse_unit_name("brigade1"));
  EXPECT_FALSE(parse_unit_name("chief-1"));
  EXPECT_TRUE(team_has_unit(TeamComposition{3, 0, 0, {}}, "brigade-3"));
  EXPECT_FALSE(team_has_unit(TeamComposition{3, 0, 0, {}}, "brigade-4"));
}

}  // namespace
