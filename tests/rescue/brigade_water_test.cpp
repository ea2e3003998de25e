// The fire brigade's tank and its roles (issue 11, "Messages at scale"): a brigade gives its role
// up when its tank runs dry, so that one with water takes over; a role it takes with an empty tank
// it keeps, refilling first, instead of giving it up again at once.
#include <algorithm>
#include <map>

#include <gtest/gtest.h>

#include <rapteam/rescue_team/team_run.hpp>

#include "team_scenarios.hpp"

namespace {

using namespace rapteam::rescue;
using namespace rapteam::rescue::handmade;
using rapteam::rescue_team::ChiefMode;
using rapteam::rescue_team::ScenarioFile;
using rapteam::rescue_team::TeamRun;
using rapteam::rescue_team::testing::events_for;

// Two brigades at the door of a fire that water cannot stop (it outlasts every tank), a refuge
// two blocks away, no chief. Both fight it (Fight Fire has two roles), both tanks run dry in the
// same step, and each brigade's role is passed to the other, whose tank is just as empty. Before
// issue 11 the taker was ordered to the fire dry, gave the role up in the next step, and the two
// roles went back and forth between the two brigades every step until the tanks were full again.
TEST(BrigadeWater, ABrigadeThatTakesARoleWithAnEmptyTankRefillsAndComesInsteadOfGivingItUpAgain) {
  Scenario s = hand_made_city(4, 4);
  s.fire.water_cooling_per_litre = 0.0;
  const LotRef fire = add_building(s, {1, 1, 0, 0}, Material::Wood, 324.0, 3);
  add_building(s, {2, 2, 1, 1});
  s.city.buildings.back().refuge = true;
  s.ignitions = {Ignition{0, fire}};
  add_unit(s, UnitKind::FireBrigade, {1, 1});
  add_unit(s, UnitKind::FireBrigade, {1, 1});
  s.steps = 30;
  ScenarioFile file{s, {}};
  file.team.chief.mode = ChiefMode::None;
  TeamRun run(file);
  run.run_to_end();

  const BuildingId b = *run.simulation().city().building_at(fire);
  const auto events = events_for(run, "Fight Fire[location=b" + std::to_string(b) + "]/");
  std::map<std::string, int> gave_up;
  for (const auto& e : events) {
    if (e.event == "gave-up") {
      EXPECT_EQ(e.detail, "tank empty");
      ++gave_up[e.rap];
    }
  }
  // A 7,500 l tank lasts 15 steps of spraying: each brigade emptied it once in 30 steps.
  ASSERT_FALSE(gave_up.empty()) << "the tanks ran dry and the roles were given up";
  for (const auto& [rap, count] : gave_up) {
    EXPECT_EQ(count, 1) << rap << " gave a role up " << count << " times";
  }
  // The roles stayed with the brigades that took them (each took the other's) while they
  // refilled: two takers after the tanks ran dry, not one a step.
  const auto dry = std::find_if(events.begin(), events.end(),
                                [](const auto& e) { return e.event == "gave-up"; });
  const auto taken_after =
      std::count_if(dry, events.end(), [](const auto& e) { return e.event == "assigned"; });
  EXPECT_EQ(taken_after, 2);
  bool fighting = false;
  for (int u = 0; u < 2; ++u) {
    fighting = fighting || run.simulation().unit(u).activity == Activity::Extinguishing;
  }
  EXPECT_TRUE(fighting) << "a brigade refilled and came back to the fire";
}

}  // namespace
