// The camera over the city (issue 5 in the rescue team; docs/rescue.md, "The camera over the
// city"): a camera director frames the burning buildings (Watch Fire) and the fires the chief
// holds tasks for, and what the camera sees is what the chief knows of a fire's severity.
#include <optional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/rescue_team/city_camera.hpp>
#include <rapteam/rescue_team/names.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>
#include <rapteam/rescue_team/team_run.hpp>
#include <rapteam/rescue_team/team_setup.hpp>

#include "team_scenarios.hpp"

namespace {

using namespace rapteam::rescue;
using namespace rapteam::rescue::handmade;
using rapteam::rescue_team::chief_severity;
using rapteam::rescue_team::ScenarioFile;
using rapteam::rescue_team::TeamRun;
using testing::HasSubstr;

struct FarApartFires {
  ScenarioFile file;
  LotRef a1;
  LotRef a2;
  LotRef b;
};

// A 1,000 m x 100 m strip: two houses burning side by side at the west end (A), one alone at the
// east end (B), 800 m away: no frame of the camera (at most 400 m wide) holds both ends, and A,
// with twice the requests, wins it. Nobody fights the fires, so they go on changing.
FarApartFires far_apart_fires() {
  Scenario s = hand_made_city(20, 2);
  const LotRef a1 = add_building(s, {1, 0, 0, 0}, Material::Wood, 144.0, 1);
  const LotRef a2 = add_building(s, {1, 0, 1, 0}, Material::Wood, 144.0, 1);
  const LotRef b = add_building(s, {17, 0, 0, 0}, Material::Wood, 144.0, 1);
  s.ignitions = {Ignition{0, a1}, Ignition{0, a2}, Ignition{0, b}};
  s.steps = 30;
  ScenarioFile file{s, {}};
  file.team.chief = rapteam::rescue_team::testing::perfect_chief();
  file.team.max_asked = rapteam::top::MaxAsked::percent(0);  // every task reaches the chief
  file.team.camera.enabled = true;
  return {file, a1, a2, b};
}

TEST(RescueTeamCamera, WithoutACameraTheTeamHasNoneAndFiresCarryNoPosition) {
  FarApartFires t = far_apart_fires();
  t.file.team.camera.enabled = false;
  TeamRun run(t.file);
  for (int i = 0; i < 3; ++i) {
    run.step();
  }
  EXPECT_EQ(run.camera(), nullptr);
  EXPECT_EQ(run.roster_xml().find("camera"), std::string::npos);
  EXPECT_EQ(run.plans_xml().find("Watch Fire"), std::string::npos);
  const BuildingId b = *run.simulation().city().building_at(t.b);
  const auto* fire = run.team()
                         .proxy(rapteam::rescue_team::kChiefId)
                         .belief("Fire", rapteam::rescue_team::building_key(b));
  ASSERT_NE(fire, nullptr) << "headquarters heard of it";
  EXPECT_EQ(fire->belief.get("x"), nullptr);
  EXPECT_FALSE(chief_severity(run.team(), b).has_value());
}

TEST(RescueTeamCamera, TheFrameFollowsTheFiresAndTheChiefSeesTheirSeverityInIt) {
  FarApartFires t = far_apart_fires();
  TeamRun run(t.file);
  ASSERT_NE(run.camera(), nullptr);
  const auto& sim = run.simulation();
  const BuildingId a1 = *sim.city().building_at(t.a1);
  const BuildingId a2 = *sim.city().building_at(t.a2);
  const BuildingId b = *sim.city().building_at(t.b);
  const auto& cam = *run.camera();

  // Step on until B, off camera, has changed since headquarters' call about it, while A burns.
  bool checked = false;
  bool chief_asked = false;
  while (!run.finished() && !checked) {
    run.step();
    chief_asked = chief_asked || cam.chief_requests() > 0;
    const auto seen_b = chief_severity(run.team(), b);
    if (!seen_b || !is_on_fire(sim.fire_state(a1)) || seen_b->state == sim.fire_state(b)) {
      continue;
    }
    checked = true;
    const int now = sim.steps_done();
    // The frame follows the fires: it holds the burning pair, and so not B.
    ASSERT_TRUE(cam.frame().has_value());
    EXPECT_TRUE(cam.sees(a1));
    EXPECT_TRUE(cam.sees(a2));
    EXPECT_FALSE(cam.sees(b));
    // The team's Watch Fire plans gave the director one request per burning building.
    std::size_t from_team = 0;
    for (const auto& [id, request] : cam.director()->requests()) {
      from_team += request.role.has_value() ? 1 : 0;
    }
    EXPECT_EQ(from_team, 3u);
    // Inside the frame: the chief's view is the simulator's, seen this step.
    const auto seen_a = chief_severity(run.team(), a1);
    ASSERT_TRUE(seen_a.has_value());
    EXPECT_EQ(seen_a->state, sim.fire_state(a1));
    EXPECT_EQ(seen_a->step, now);
    EXPECT_TRUE(seen_a->from_camera);
    // Outside: what headquarters' alarm said, steps ago, and no longer true.
    EXPECT_FALSE(seen_b->from_camera);
    EXPECT_LT(seen_b->step, now);
    EXPECT_NE(seen_b->state, sim.fire_state(b));
  }
  ASSERT_TRUE(checked) << "B never changed while A burnt";
  EXPECT_TRUE(chief_asked) << "the chief asked to see the fires of his tasks";
  // The camera itself went there (servo 1 s, well within a 30 s step).
  const auto ptz = cam.camera();
  ASSERT_NE(ptz, nullptr);
  EXPECT_FALSE(ptz->moving());
  EXPECT_EQ(ptz->frame(), *cam.frame());
}

TEST(RescueTeamCamera, AFireOutOfSightIsSeenOnceTheOthersAreOut) {
  FarApartFires t = far_apart_fires();
  t.file.scenario.steps = 60;
  // Two brigades at A's doors: the chief holds B's task until one is free (seed 003's chief),
  // so one brigade alone would be sent to B before A2 is out.
  add_unit(t.file.scenario, UnitKind::FireBrigade, {1, 0});
  add_unit(t.file.scenario, UnitKind::FireBrigade, {1, 0});
  TeamRun run(t.file);
  const auto& sim = run.simulation();
  const BuildingId a1 = *sim.city().building_at(t.a1);
  const BuildingId a2 = *sim.city().building_at(t.a2);
  const BuildingId b = *sim.city().building_at(t.b);
  // Once A is out and headquarters has heard so, its Watch Fire plans end and the camera turns
  // to B, the only fire left: the chief sees B again.
  bool turned = false;
  while (!run.finished() && !turned) {
    run.step();
    turned = !is_on_fire(sim.fire_state(a1)) && !is_on_fire(sim.fire_state(a2)) &&
             is_on_fire(sim.fire_state(b)) && run.camera()->sees(b);
  }
  ASSERT_TRUE(turned);
  // The camera looks at the start of a step, where the director last pointed it.
  ASSERT_FALSE(run.finished());
  run.step();
  ASSERT_TRUE(run.camera()->sees(b));
  const auto seen_b = chief_severity(run.team(), b);
  ASSERT_TRUE(seen_b.has_value());
  EXPECT_TRUE(seen_b->from_camera);
  EXPECT_EQ(seen_b->state, sim.fire_state(b));
  EXPECT_EQ(seen_b->step, sim.steps_done());
}

TEST(RescueTeamCamera, ACameraElementTurnsItOnAndReadsBack) {
  using rapteam::rescue_team::load_scenario_from_text;
  const auto none = load_scenario_from_text("<Scenario/>", "none.xml");
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none.value->team.camera.enabled);
  EXPECT_THAT(rapteam::rescue_team::to_scenario_xml(*none.value),
              testing::Not(HasSubstr("<Camera")));

  const auto on = load_scenario_from_text(
      R"(<Scenario><Camera ZMin="20" ZMax="60" Period="2" Servo="0.5" Eps="0.05"/></Scenario>)",
      "cam.xml");
  ASSERT_TRUE(on.ok());
  const auto& c = on.value->team.camera;
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.zmin, 20.0);
  EXPECT_EQ(c.zmax, 60.0);
  EXPECT_EQ(c.period_s, 2.0);
  EXPECT_EQ(c.servo_s, 0.5);
  EXPECT_EQ(c.eps, 0.05);
  EXPECT_EQ(c.request_width_m, 40.0);
  const auto again =
      load_scenario_from_text(rapteam::rescue_team::to_scenario_xml(*on.value), "again.xml");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.value->team.camera.zmax, 60.0);
  EXPECT_EQ(again.value->team.camera.eps, 0.05);
  EXPECT_TRUE(again.value->team.camera.enabled);
}

TEST(RescueTeamCamera, BadCameraSettingsNameWhereTheyAre) {
  using rapteam::rescue_team::load_scenario_from_text;
  auto first_error = [](const std::string& xml) {
    const auto loaded = load_scenario_from_text(xml, "city.xml");
    return loaded.errors.empty() ? std::string() : loaded.errors.front().str();
  };
  EXPECT_THAT(first_error("<Scenario>\n<Camera Eps=\"1.5\"/>\n</Scenario>"),
              HasSubstr("city.xml:2:"));
  EXPECT_THAT(first_error("<Scenario>\n<Camera ZMin=\"0\"/>\n</Scenario>"), HasSubstr("ZMin"));
  EXPECT_THAT(first_error("<Scenario>\n<Camera ZMin=\"90\" ZMax=\"50\"/>\n</Scenario>"),
              HasSubstr("city.xml:2:1: error: <Camera> ZMin must not be above ZMax"));
  EXPECT_THAT(first_error("<Scenario>\n<Camera Zoom=\"2\"/>\n</Scenario>"), HasSubstr("Zoom"));
}

}  // namespace
