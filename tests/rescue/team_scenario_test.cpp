// Scenario tests of the rescue team (issue 3): proxies, adapters and the fire chief on small
// hand-made cities where every outcome can be worked out by hand.
#include <optional>
#include <set>

#include <gtest/gtest.h>

#include <rapteam/rescue_team/crowd_priority.hpp>
#include <rapteam/rescue_team/names.hpp>
#include <rapteam/rescue_team/summary_json.hpp>
#include <rapteam/rescue_team/team_run.hpp>

#include "team_scenarios.hpp"

namespace {

using namespace rapteam::rescue;
using namespace rapteam::rescue::handmade;
using rapteam::rescue_team::ChiefMode;
using rapteam::rescue_team::ChiefSpec;
using rapteam::rescue_team::ScenarioFile;
using rapteam::rescue_team::TeamRun;
using rapteam::rescue_team::testing::events_for;
using rapteam::rescue_team::testing::first_event;
using rapteam::rescue_team::testing::perfect_chief;

bool on_fire(const Simulation& sim, BuildingId b) {
  const auto s = sim.fire_state(b);
  return s == FireState::Heating || s == FireState::Burning || s == FireState::Inferno;
}

// A one-storey 144 m2 wooden house is put out by one brigade at its door within a couple of steps
// of spraying (docs/rescue-simulator.md, "Calibrating water"), so one brigade suffices.
TEST(RescueTeam, SingleFireWithOneBrigadeIsPutOut) {
  Scenario s = hand_made_city(4, 2);
  const LotRef house = add_building(s, {1, 0, 0, 0}, Material::Wood, 144.0, 1);
  s.ignitions = {Ignition{0, house}};
  add_unit(s, UnitKind::FireBrigade, {1, 0});
  s.steps = 15;
  ScenarioFile file{s, {}};
  file.team.chief.mode = ChiefMode::None;
  TeamRun run(file);
  run.run_to_end();

  const BuildingId b = *run.simulation().city().building_at(house);
  EXPECT_FALSE(on_fire(run.simulation(), b));
  // Put out with water, not burnt out: most of its fuel is left.
  EXPECT_GE(run.simulation().fire(b).fuel, 0.5 * run.simulation().city().building(b).initial_fuel)
      << to_string(run.simulation().fire_state(b));
  const auto events = events_for(run, "Fight Fire[location=b" + std::to_string(b) + "]/");
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().event, "assigned");
  EXPECT_EQ(events.front().rap, "brigade-1");
  // Its plan ended achieved when the brigade saw the fire out, so the brigade was released.
  const auto ended = std::find_if(events.begin(), events.end(), [](const auto& e) {
    return e.event == "revoked" && e.detail == "plan-ended";
  });
  EXPECT_NE(ended, events.end());
}

// Three fires, two brigades and maxAsked = 0%: the first brigade that says no hands the role to
// the fire chief at once, and he assigns a brigade to it.
TEST(RescueTeam, MoreFiresThanBrigadesAsksTheChiefWhoAllocates) {
  Scenario s = hand_made_city(5, 2);
  for (int x : {1, 2, 3}) {
    s.ignitions.push_back(Ignition{0, add_building(s, {x, 0, 0, 0}, Material::Wood, 144.0, 1)});
  }
  add_unit(s, UnitKind::FireBrigade, {2, 0});
  add_unit(s, UnitKind::FireBrigade, {2, 0});
  s.steps = 10;
  ScenarioFile file{s, {}};
  file.team.chief = perfect_chief();
  file.team.max_asked = rapteam::top::MaxAsked::percent(0);
  TeamRun run(file);
  run.run_to_end();

  const auto summary = run.summary();
  EXPECT_GT(summary.chief_roles, 0u);
  EXPECT_GT(summary.chief_performed, 0u);
  const auto* assigned = first_event(run, "chief-assigned", "fire-chief");
  ASSERT_NE(assigned, nullptr);
  // The brigade he chose was told to start that role.
  const auto events = events_for(run, assigned->role);
  EXPECT_TRUE(std::any_of(events.begin(), events.end(), [&](const auto& e) {
    return e.event == "assigned" && e.rap == assigned->detail && e.step >= assigned->step;
  }));
}

// With maxAsked = infinite the chief is never asked: the brigades keep passing the roles around.
TEST(RescueTeam, InfiniteMaxAskedNeverAsksTheChief) {
  Scenario s = hand_made_city(5, 2);
  for (int x : {1, 2, 3}) {
    s.ignitions.push_back(Ignition{0, add_building(s, {x, 0, 0, 0}, Material::Wood, 144.0, 1)});
  }
  add_unit(s, UnitKind::FireBrigade, {2, 0});
  add_unit(s, UnitKind::FireBrigade, {2, 0});
  s.steps = 6;
  ScenarioFile file{s, {}};
  file.team.chief = perfect_chief();
  file.team.max_asked = rapteam::top::MaxAsked::infinite();
  TeamRun run(file);
  run.run_to_end();
  EXPECT_EQ(run.summary().chief_roles, 0u);
  EXPECT_GT(run.summary().allocation_passes, 0u);
}

// brigade-1 breaks down while fighting a fire: its role goes back to allocation and the free
// brigade-3 takes it.
TEST(RescueTeam, BrigadeThatBreaksDownHasItsRoleReallocated) {
  Scenario s = hand_made_city(6, 6);
  const LotRef house = add_building(s, {1, 0, 0, 0}, Material::Wood, 225.0, 2);
  s.ignitions = {Ignition{0, house}};
  add_unit(s, UnitKind::FireBrigade, {1, 0});
  add_unit(s, UnitKind::FireBrigade, {1, 0});
  add_unit(s, UnitKind::FireBrigade, {5, 5});
  s.breakdowns = {Breakdown{2, "brigade-1"}};
  s.steps = 8;
  ScenarioFile file{s, {}};
  file.team.chief.mode = ChiefMode::None;
  TeamRun run(file);
  run.run_to_end();

  const auto* failed = first_event(run, "failed", "brigade-1");
  ASSERT_NE(failed, nullptr) << "brigade-1 held a role when it broke down";
  const auto events = events_for(run, failed->role);
  EXPECT_TRUE(std::any_of(events.begin(), events.end(),
                          [&](const auto& e) {
                            return e.event == "assigned" && e.rap != "brigade-1" &&
                                   e.step >= failed->step;
                          }))
      << "nobody took " << failed->role << " after brigade-1 broke down";
}

// A damaged building with a trapped civilian and a robot at its door.
Scenario rescue_city() {
  Scenario s = hand_made_city(4, 2);
  add_building(s, {1, 0, 0, 0}, Material::Wood, 144.0, 1);
  s.city.buildings.back().brokenness = 60;
  s.civilians.listed = {CivilianSpec{{1, 0, 0, 0}, 10000, 0, 2}};
  add_unit(s, UnitKind::SearchRobot, {1, 0});
  add_unit(s, UnitKind::Paramedic, {3, 2});
  s.steps = 15;
  return s;
}

// The robot and paramedic roles are AND-constrained: when the paramedic role cannot be filled
// (maxAsked 0% sends it straight up, and there is no fire chief), the robot holds its role but is
// never told to start it, and the civilian stays trapped.
TEST(RescueTeam, RescueDoesNotStartUntilBothRobotAndParamedicAreAssigned) {
  ScenarioFile file{rescue_city(), {}};
  file.team.chief.mode = ChiefMode::None;
  file.team.max_asked = rapteam::top::MaxAsked::percent(0);
  TeamRun run(file);
  run.run_to_end();

  const auto rescue = events_for(run, "Rescue Civilian[civilian=c0]/");
  EXPECT_TRUE(std::none_of(rescue.begin(), rescue.end(),
                           [](const auto& e) { return e.event == "assigned"; }));
  const auto& plans = run.team().proxy("robot-1").plans();
  const auto plan = plans.find("Rescue Civilian[civilian=c0]");
  ASSERT_NE(plan, plans.end()) << "the robot found the civilian and started the plan";
  const auto robot_role = *plan->second.role_index("Robot");
  EXPECT_EQ(plan->second.roles[robot_role].holder, "robot-1");
  EXPECT_FALSE(plan->second.roles[robot_role].started);
  EXPECT_FALSE(run.simulation().civilians()[0].rescued);
}

// ... and once the paramedic takes the other role, both start and the civilian is freed.
TEST(RescueTeam, RobotAndParamedicTogetherRescueTheCivilian) {
  ScenarioFile file{rescue_city(), {}};
  file.team.chief.mode = ChiefMode::None;
  TeamRun run(file);
  run.run_to_end();

  const auto rescue = events_for(run, "Rescue Civilian[civilian=c0]/");
  auto told = [&](const std::string& label) {
    return std::find_if(rescue.begin(), rescue.end(), [&](const auto& e) {
      return e.event == "assigned" && e.role == "Rescue Civilian[civilian=c0]/" + label;
    });
  };
  ASSERT_NE(told("Robot"), rescue.end());
  ASSERT_NE(told("Paramedic"), rescue.end());
  EXPECT_EQ(told("Robot")->rap, "robot-1");
  EXPECT_EQ(told("Paramedic")->rap, "paramedic-1");
  EXPECT_TRUE(run.simulation().civilians()[0].rescued);
  EXPECT_EQ(run.summary().civilians_rescued, 1);
}

TEST(RescueTeam, SameSeedGivesTheSameRun) {
  auto make = [] {
    ScenarioFile file{default_scenario(), {}};
    file.scenario.steps = 25;
    return file;
  };
  TeamRun a(make());
  a.run_to_end();
  TeamRun b(make());
  b.run_to_end();
  EXPECT_EQ(rapteam::rescue_team::summary_to_json(a.summary()),
            rapteam::rescue_team::summary_to_json(b.summary()));
  ASSERT_EQ(a.journal().events().size(), b.journal().events().size());
  for (std::size_t i = 0; i < a.journal().events().size(); ++i) {
    const auto& x = a.journal().events()[i];
    const auto& y = b.journal().events()[i];
    ASSERT_EQ(x.role + x.rap + x.event + x.detail, y.role + y.rap + y.event + y.detail) << i;
  }
  ASSERT_EQ(a.step_samples().size(), b.step_samples().size());
  for (std::size_t i = 0; i < a.step_samples().size(); ++i) {
    EXPECT_EQ(a.step_samples()[i].score.destroyed_share, b.step_samples()[i].score.destroyed_share);
    EXPECT_EQ(a.step_samples()[i].messages, b.step_samples()[i].messages);
  }
}

TEST(RescueTeam, ATerminalChiefNeedsATerminal) {
  ScenarioFile file{default_scenario(), {}};
  file.team.chief.mode = ChiefMode::Terminal;
  EXPECT_THROW(TeamRun run(file), std::invalid_argument);
}

}  // namespace

// Determine priority (issue 4; docs/sdv.md): two equal fires, A next to the only brigade and B a
// block further on, in a building that matters more (a school: importance 5). On its own the
// brigade fights A, the nearer. With a crowd voting on the city map, whose leaders point at B,
// the majority consensus region holds B and not A; B's Fight Fire roles get priority 0.9 against
// A's 0.5 on every proxy, and the brigade leaves A for B (0.9 x c_B > 1.2 x 0.5 x c_A: the swap
// margin is 20 %), so B is put out first.
namespace priority {

struct TwoFires {
  ScenarioFile file;
  LotRef a;
  LotRef b;
};

TwoFires two_equal_fires() {
  Scenario s = hand_made_city(6, 2);
  // The brigade stands at intersection (2, 0), x = 100 m: A's door (block 1, east lot) is there,
  // B's (block 3, west lot) 50 m on; A and B are 100 m apart, beyond each other's radiation.
  const LotRef a = add_building(s, {1, 0, 1, 0}, Material::Wood, 144.0, 1);
  const LotRef b = add_building(s, {3, 0, 0, 0}, Material::Wood, 144.0, 1);
  s.city.buildings.back().importance = 5;
  s.ignitions = {Ignition{0, a}, Ignition{0, b}};
  add_unit(s, UnitKind::FireBrigade, {2, 0});
  s.steps = 12;
  ScenarioFile file{s, {}};
  file.team.chief.mode = ChiefMode::None;
  file.team.max_asked = rapteam::top::MaxAsked::infinite();  // roles keep coming round
  return {file, a, b};
}

// The step at which a building stopped burning, or -1.
int put_out_at(const TeamRun& run, BuildingId building) {
  int at = -1;
  for (const auto& c : run.fire_changes()) {
    const bool was = c.from == FireState::Heating || c.from == FireState::Burning ||
                     c.from == FireState::Inferno;
    const bool is =
        c.to == FireState::Heating || c.to == FireState::Burning || c.to == FireState::Inferno;
    if (c.building == building && was && !is) {
      at = c.step;
    }
  }
  return at;
}

// The building of the first Fight Fire role brigade-1 was told to start.
std::string first_fire_fought(const TeamRun& run) {
  const auto* e = first_event(run, "assigned", "brigade-1");
  return e == nullptr ? "" : e->role.substr(0, e->role.find('/'));
}

std::optional<double> priority_belief(const TeamRun& run, std::string_view proxy,
                                      BuildingId building) {
  const auto* record = run.team().proxy(proxy).belief(rapteam::rescue_team::kPriorityClass,
                                                      rapteam::rescue_team::building_key(building));
  if (record == nullptr) {
    return std::nullopt;
  }
  const auto* v = record->belief.get(rapteam::proxy::kPriorityField);
  return v == nullptr ? std::nullopt : std::optional<double>(std::get<double>(*v));
}

TEST(RescueTeamCrowd, WithoutACrowdTheBrigadeFightsTheNearerFireFirst) {
  TwoFires t = two_equal_fires();
  TeamRun run(t.file);
  run.run_to_end();
  const BuildingId a = *run.simulation().city().building_at(t.a);
  const BuildingId b = *run.simulation().city().building_at(t.b);
  EXPECT_EQ(run.crowd(), nullptr);
  EXPECT_EQ(first_fire_fought(run), "Fight Fire[location=b" + std::to_string(a) + "]");
  ASSERT_GE(put_out_at(run, a), 0);
  EXPECT_TRUE(put_out_at(run, b) < 0 || put_out_at(run, a) < put_out_at(run, b));
}

TEST(RescueTeamCrowd, TheCrowdsRegionRaisesItsFireAndTheBrigadeGoesThereFirst) {
  TwoFires t = two_equal_fires();
  t.file.team.crowd.enabled = true;
  t.file.team.crowd.period_s = 20.0;  // decided within the step that opened it (30 s)
  TeamRun run(t.file);
  const BuildingId a = *run.simulation().city().building_at(t.a);
  const BuildingId b = *run.simulation().city().building_at(t.b);
  ASSERT_NE(run.crowd(), nullptr);

  run.step();  // the fires burn; headquarters opens the first round
  EXPECT_EQ(run.crowd()->rounds(), 1u);
  run.step();  // the crowd has decided; the next step's proxies weigh the roles
  ASSERT_GE(run.crowd()->decisions(), 1u);
  EXPECT_EQ(run.crowd()->raised(), std::set<BuildingId>{b});
  // On every proxy: B's Fight Fire roles are worth 0.9, A's keep the plan's 0.5 (no belief).
  for (std::string_view proxy : {"brigade-1", "crowd"}) {
    EXPECT_EQ(priority_belief(run, proxy, b), std::optional<double>(0.9)) << proxy;
    EXPECT_EQ(priority_belief(run, proxy, a), std::nullopt) << proxy;
  }
  // The crowd answered the Determine Priority role with a decision, the plan's postcondition.
  bool decided = false;
  run.team().proxy("crowd").for_each_belief([&](const auto& record) {
    const auto* v = record.belief.get("decided");
    decided = decided ||
              (record.belief.cls() == "PriorityDecision" && v != nullptr && std::get<bool>(*v));
  });
  EXPECT_TRUE(decided);

  run.run_to_end();
  const int out_a = put_out_at(run, a);
  const int out_b = put_out_at(run, b);
  ASSERT_GE(out_b, 0) << "the raised fire was put out";
  EXPECT_TRUE(out_a < 0 || out_b < out_a) << "B out at " << out_b << ", A at " << out_a;
  // The brigade was told to start a role on B while A still burnt.
  const auto on_b = events_for(run, "Fight Fire[location=b" + std::to_string(b) + "]/");
  EXPECT_TRUE(std::any_of(on_b.begin(), on_b.end(), [&](const auto& e) {
    return e.event == "assigned" && e.rap == "brigade-1" && (out_a < 0 || e.step < out_a);
  }));
}

}  // namespace priority
