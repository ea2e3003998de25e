// Seed 003's experiment in the seed's regime (issue 11, docs/rescue.md "The seed's experiment in
// the seed's regime"): the shipped scenario, the chief's knowledge from headquarters, the
// priorities he derives, his reassigning and holding, his response rates, and the tables.
#include <map>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/rescue_team/chief.hpp>
#include <rapteam/rescue_team/experiment.hpp>
#include <rapteam/rescue_team/headquarters.hpp>
#include <rapteam/rescue_team/names.hpp>
#include <rapteam/rescue_team/team_run.hpp>
#include <rapteam/rescue_team/team_setup.hpp>
#include <rapteam/semantics/priority.hpp>

namespace {

using namespace rapteam;
using namespace rapteam::rescue_team;
using testing::HasSubstr;

// --- the regime ---------------------------------------------------------------------------------

TEST(SeedRegime, TheShippedScenarioHasTwoFiresAtStepZeroFixedStartsTrappedCiviliansNoRobots) {
  const ScenarioFile f = seed_regime_scenario();
  EXPECT_EQ(f.scenario.steps, 100);
  ASSERT_EQ(f.scenario.ignitions.size(), 2u);
  for (const auto& i : f.scenario.ignitions) {
    EXPECT_EQ(i.step, 0);
  }
  std::set<std::string> started;
  for (const auto& s : f.scenario.team.starts) {
    started.insert(s.unit);
  }
  for (int b = 1; b <= 10; ++b) {
    EXPECT_TRUE(started.contains("brigade-" + std::to_string(b))) << b;
  }
  EXPECT_EQ(f.scenario.team.robots, 0);
  EXPECT_GT(f.scenario.civilians.count, 0);
  EXPECT_DOUBLE_EQ(f.team.step_seconds, 30.0);
  rescue::Simulation sim(f.scenario);
  int occupied = 0;
  std::set<rescue::BuildingId> seen;
  for (const auto& c : sim.civilians()) {
    if (seen.insert(c.building).second) {
      ++occupied;
    }
  }
  EXPECT_GT(occupied, 1);
}

TEST(SeedRegime, IsTheExperimentsDefault) {
  const auto o = default_experiment();
  EXPECT_EQ(o.base.scenario.name, seed_regime_scenario().scenario.name);
  EXPECT_EQ(o.base.scenario.ignitions.size(), 2u);
}

// --- the chief's knowledge ----------------------------------------------------------------------

ScenarioFile regime(int brigades) {
  ScenarioFile f = seed_regime_scenario();
  rescue::resize_team(f.scenario, brigades, 0, 0);
  return f;
}

std::size_t intel_beliefs(const proxy::Proxy& p, const rescue::Simulation& sim) {
  std::size_t n = 0;
  for (const auto& b : sim.city().buildings()) {
    n += p.belief(kIntelClass, building_key(b.id)) != nullptr ? 1 : 0;
  }
  return n;
}

TEST(ChiefKnowledge, HeadquartersReportsReachOnlyTheChiefsProxyAndOnlyAfterTheDelay) {
  ScenarioFile f = regime(3);
  f.team.alarm_delay_steps = 2;
  TeamRun run(f);
  const auto& sim = run.simulation();
  rescue::BuildingId occupied = sim.civilians().front().building;
  // Step 0: the city holds trapped civilians, the chief's proxy has not heard yet.
  EXPECT_FALSE(chief_intel(run.team().proxy(kChiefId), occupied).known);
  run.step();
  EXPECT_FALSE(chief_intel(run.team().proxy(kChiefId), occupied).known);
  run.step();
  const BuildingIntel intel = chief_intel(run.team().proxy(kChiefId), occupied);
  ASSERT_TRUE(intel.known);
  EXPECT_GT(intel.trapped, 0);
  const auto& b = sim.city().building(occupied);
  EXPECT_DOUBLE_EQ(intel.value, b.floor_area_m2() * b.importance);
  // No brigade's proxy learns any of it.
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(intel_beliefs(run.team().proxy("brigade-" + std::to_string(i)), sim), 0u) << i;
  }
}

TEST(ChiefKnowledge,
     HeadquartersReportsABuildingOnFireWithItsValueOnceAndATrappedCountWhenItChanges) {
  const ScenarioFile f = regime(3);
  rescue::Simulation sim(f.scenario);
  Headquarters hq(sim, 2);
  hq.collect(0);
  EXPECT_TRUE(hq.due(1).empty());
  const auto first = hq.due(2);
  ASSERT_FALSE(first.empty());
  for (const auto& b : first) {
    EXPECT_EQ(b.cls(), kIntelClass);
  }
  hq.collect(0);  // nothing changed: nothing new
  EXPECT_TRUE(hq.due(2).empty());
  sim.step();
  hq.collect(1);
  const auto burning = hq.due(3);  // the two ignitions
  EXPECT_GE(burning.size(), 2u);
}

TEST(ChiefKnowledge, WithoutAChiefThereIsNoHeadquarters) {
  ScenarioFile f = regime(3);
  f.team.chief = ChiefSpec{ChiefMode::None, {}};
  TeamRun run(f);
  for (int s = 0; s < 3; ++s) {
    run.step();
  }
  for (int i = 1; i <= 3; ++i) {
    EXPECT_EQ(intel_beliefs(run.team().proxy("brigade-" + std::to_string(i)), run.simulation()),
              0u);
  }
}

// --- priorities ---------------------------------------------------------------------------------

TEST(ChiefPriority, DerivesAsDocumented) {
  const PriorityRule rule;
  EXPECT_DOUBLE_EQ(derived_priority(BuildingIntel{}, rule), 0.5);  // unknown: the plan's
  EXPECT_NEAR(derived_priority(BuildingIntel{true, 1, 100.0}, rule), 0.92, 1e-12);
  EXPECT_NEAR(derived_priority(BuildingIntel{true, 5, 100.0}, rule), 1.0, 1e-12);
  EXPECT_NEAR(derived_priority(BuildingIntel{true, 9, 100.0}, rule), 1.0, 1e-12);
  EXPECT_NEAR(derived_priority(BuildingIntel{true, 0, 500.0}, rule), 0.45, 1e-12);
  EXPECT_NEAR(derived_priority(BuildingIntel{true, 0, 4000.0}, rule), 0.7, 1e-12);
  // An occupied building outranks the most valuable empty one: "much higher priority".
  EXPECT_GT(derived_priority(BuildingIntel{true, 1, 0.0}, rule),
            derived_priority(BuildingIntel{true, 0, 1e9}, rule) + 0.2);
  // A camera's view of the severity adds, a crowd's priority wins when higher.
  EXPECT_NEAR(derived_priority(BuildingIntel{true, 0, 500.0, 2}, rule), 0.55, 1e-12);
  EXPECT_NEAR(derived_priority(BuildingIntel{true, 0, 500.0, std::nullopt, 0.9}, rule), 0.9, 1e-12);
}

// --- the chief's decisions, on a stand-in for his proxy -----------------------------------------

class FakeContext final : public RapContext {
 public:
  explicit FakeContext(comm::SimulatedExecutor& ex) : ex_(ex) {}
  const RapId& rap() const override { return id_; }
  TimePoint now() const override { return ex_.now(); }
  Executor& executor() override { return ex_; }
  void observe(Belief belief) override { observed.push_back(std::move(belief)); }
  void answer(OfferId, bool) override {}
  void progress(const RoleRef&, double) override {}
  void done(const RoleRef&) override {}
  void give_up(const RoleRef&, std::string) override {}
  void report_capability(std::string, double) override {}
  void report_state(std::vector<Field>) override {}
  void failed(std::string) override {}
  void assign(const RoleRef& role, const RapId& rap) override {
    assigned.emplace_back(role, rap);
    assigned_at.push_back(ex_.now());
  }
  void drop(const RoleRef&) override {}
  void decide(const std::string&, std::optional<Termination>) override {}
  std::vector<TeammateView> teammates(const RoleRef&) const override { return views; }

  std::vector<TeammateView> views;
  std::vector<Belief> observed;
  std::vector<std::pair<RoleRef, RapId>> assigned;
  std::vector<TimePoint> assigned_at;

 private:
  comm::SimulatedExecutor& ex_;
  RapId id_ = "fire-chief";
};

RoleInfo fire_task(int building) {
  RoleInfo r;
  r.kind = RoleKind::Allocation;
  r.name = std::string(capability::fight_fire);
  r.plan_template = "Fight Fire";
  const std::string key = building_key(building);
  r.binding = Binding{{std::string(field::location), key}};
  r.role = RoleRef{"Fight Fire[location=" + key + "]", "Primary"};
  r.level = 1;
  return r;
}

TeammateView brigade(const std::string& id, double capability, std::uint32_t load,
                     std::vector<RoleRef> roles = {}) {
  TeammateView v;
  v.id = id;
  v.kind = "agent";
  v.capability = capability;
  v.load = load;
  v.capacity = 1;
  v.roles = std::move(roles);
  return v;
}

struct ChiefFixture {
  comm::SimulatedExecutor ex;
  FakeContext ctx{ex};
  RoleJournal journal;
  std::map<rescue::BuildingId, BuildingIntel> known;
  SimulatedChief chief;

  explicit ChiefFixture(ChiefProfile p, std::uint64_t seed = 7)
      : chief("fire-chief", std::move(p), seed, journal) {
    chief.attach(ctx);
    chief.set_knowledge([this](rescue::BuildingId b) {
      auto it = known.find(b);
      return it == known.end() ? BuildingIntel{} : it->second;
    });
  }
};

ChiefProfile certain_chief() {
  ChiefProfile p{"certain", 1.0, 10.0, 1.0};
  p.overload_queue = 0.0;
  return p;
}

TEST(SimulatedChief,
     ReassignsTheBrigadeOnTheLeastImportantFireAndHoldsTheDisplacedRoleUntilABrigadeIsFree) {
  ChiefFixture f(certain_chief());
  f.known[1] = BuildingIntel{true, 0, 100.0};  // largely empty: 0.25
  f.known[2] = BuildingIntel{true, 0, 900.0};  // 0.65
  f.known[3] = BuildingIntel{true, 3, 100.0};  // young children: 0.96
  const RoleRef on1 = fire_task(1).role;
  const RoleRef on2 = fire_task(2).role;
  f.ctx.views = {brigade("brigade-2", 0.9, 1, {on2}), brigade("brigade-1", 0.5, 1, {on1})};

  f.chief.assigned(fire_task(3));
  f.ex.run_for(seconds(20.0));
  ASSERT_EQ(f.ctx.assigned.size(), 1u);
  EXPECT_EQ(f.ctx.assigned[0].first, fire_task(3).role);
  EXPECT_EQ(f.ctx.assigned[0].second, "brigade-1");  // the empty building's, not the nearest
  EXPECT_EQ(f.chief.reassignments(), 1u);

  // The displaced role comes back to him; every brigade is busy on a more important fire: he
  // holds it.
  f.ctx.views = {brigade("brigade-2", 0.9, 1, {on2}),
                 brigade("brigade-1", 0.5, 1, {fire_task(3).role})};
  f.chief.assigned(fire_task(1));
  f.ex.run_for(seconds(20.0));
  EXPECT_EQ(f.ctx.assigned.size(), 1u);
  EXPECT_EQ(f.chief.held(), 1u);

  // Brigade 2 comes free: he gives it the held role.
  f.ctx.views = {brigade("brigade-2", 0.9, 0), brigade("brigade-1", 0.5, 1, {fire_task(3).role})};
  f.chief.teammate_free("brigade-2", {on1});
  f.ex.run_for(seconds(20.0));
  ASSERT_EQ(f.ctx.assigned.size(), 2u);
  EXPECT_EQ(f.ctx.assigned[1].first, on1);
  EXPECT_EQ(f.ctx.assigned[1].second, "brigade-2");
  EXPECT_EQ(f.chief.held(), 0u);
}

TEST(SimulatedChief, DoesNotReassignForAFireThatMattersLessThanTheMargin) {
  ChiefFixture f(certain_chief());
  f.known[1] = BuildingIntel{true, 0, 900.0};   // 0.65
  f.known[2] = BuildingIntel{true, 0, 1000.0};  // 0.70: not 20% more
  f.ctx.views = {brigade("brigade-1", 0.9, 1, {fire_task(1).role})};
  f.chief.assigned(fire_task(2));
  f.ex.run_for(seconds(20.0));
  EXPECT_TRUE(f.ctx.assigned.empty());
  EXPECT_EQ(f.chief.held(), 1u);
}

TEST(SimulatedChief, PostsThePriorityHeDerivesAsAPriorityBeliefAboutThePlansBinding) {
  ChiefFixture f(certain_chief());
  f.known[3] = BuildingIntel{true, 2, 100.0};
  f.ctx.views = {brigade("brigade-1", 0.9, 0)};
  f.chief.assigned(fire_task(3));
  ASSERT_EQ(f.ctx.observed.size(), 1u);
  const Belief& b = f.ctx.observed[0];
  EXPECT_EQ(b.cls(), proxy::kPriorityClass);
  ASSERT_NE(b.get(field::location), nullptr);
  EXPECT_EQ(std::get<std::string>(*b.get(field::location)), "b3");
  EXPECT_NEAR(std::get<double>(*b.get(proxy::kPriorityField)), 0.94, 1e-12);
}

double response_rate(const ChiefProfile& p) {
  ChiefFixture f(p, 11);
  f.ctx.views = {brigade("brigade-1", 0.9, 0)};
  constexpr int kTasks = 2000;
  for (int i = 0; i < kTasks; ++i) {
    const RoleInfo t = fire_task(i);
    f.chief.assigned(t);
    f.ex.run_for(seconds(1000.0));
    f.chief.revoked(t, RevokeReason::Filled);
  }
  return static_cast<double>(f.ctx.assigned.size()) / kTasks;
}

TEST(SimulatedChief, TheSeedsChiefsRespondAtTable3sRates) {
  const double a = response_rate(chief_a());
  const double b = response_rate(chief_b());
  const double c = response_rate(chief_c());
  EXPECT_NEAR(a, 0.28, 0.03);
  EXPECT_NEAR(b, 0.56, 0.03);
  EXPECT_NEAR(c, 0.32, 0.03);
  EXPECT_NEAR(a / b, 0.5, 0.08);  // A answers about half as often as B
  EXPECT_NEAR(c / a, 1.0, 0.25);  // C about as often as A
}

TEST(SimulatedChief, HisDelayGrowsWithHisQueue) {
  auto last_decision = [](double overload_queue) {
    ChiefProfile p = certain_chief();
    p.overload_queue = overload_queue;
    ChiefFixture f(p);
    f.ctx.views = {brigade("brigade-1", 0.9, 0)};
    for (int i = 0; i < 20; ++i) {
      f.chief.assigned(fire_task(i));
    }
    f.ex.run_for(seconds(1000.0));
    EXPECT_EQ(f.ctx.assigned.size(), 20u);
    return to_seconds(f.ctx.assigned_at.back() - TimePoint{});
  };
  // Without overload every task is decided within 1.5 x 10 s; with it the twentieth waits
  // 0.5-1.5 x 10 x (1 + 19 / 5).
  EXPECT_LE(last_decision(0.0), 15.0);
  EXPECT_GE(last_decision(5.0), 24.0);
}

// --- the report ---------------------------------------------------------------------------------

ExperimentRun fake_run(int brigades, const std::string& max_asked, const std::string& chief,
                       double destroyed, std::uint64_t roles, std::uint64_t performed) {
  ExperimentRun r;
  r.brigades = brigades;
  r.max_asked = max_asked;
  r.chief = chief;
  r.summary.destroyed_share = destroyed;
  r.summary.chief_roles = roles;
  r.summary.chief_performed = performed;
  r.summary.chief_performed_share = roles > 0 ? static_cast<double>(performed) / roles : 0.0;
  return r;
}

TEST(ExperimentTables, ShowOursBesideTheSeedsWithSpreadAndSayWhichFindingsReproduce) {
  std::vector<ExperimentRun> runs;
  for (const char* chief : {"A", "B", "C"}) {
    for (double jitter : {0.0, 0.01}) {
      runs.push_back(fake_run(3, "0%", chief, 0.30 + jitter, 40, 10));
      runs.push_back(fake_run(3, "100%", chief, 0.50 + jitter, 20, 5));
      runs.push_back(fake_run(3, "infinite", chief, 0.70 + jitter, 0, 0));
      runs.push_back(fake_run(10, "0%", chief, 0.20 + jitter, 60, 10));
      runs.push_back(fake_run(10, "100%", chief, 0.20 + jitter, 10, 5));
      runs.push_back(fake_run(10, "infinite", chief, 0.60 + jitter, 0, 0));
    }
  }
  const std::string text = format_tables(tabulate(std::move(runs)));
  EXPECT_THAT(text, HasSubstr("Table 1"));
  EXPECT_THAT(text, HasSubstr("mean (sd) of 6 runs"));
  EXPECT_THAT(text, HasSubstr("58 (3.56)"));  // the seed's 3 brigades, 0%
  EXPECT_THAT(text, HasSubstr("73 (4.24)"));  // 10 brigades, infinite
  EXPECT_THAT(text, HasSubstr("30.50 ("));    // ours
  EXPECT_THAT(text, HasSubstr("Table 2"));
  EXPECT_THAT(text, HasSubstr("864 (79.90)"));
  EXPECT_THAT(text, HasSubstr("Table 3"));
  EXPECT_THAT(text, HasSubstr("0.61"));
  EXPECT_THAT(text, HasSubstr("The seed's findings"));
  EXPECT_THAT(text, HasSubstr("0% below 100%: reproduces"));
  EXPECT_THAT(text, HasSubstr("infinite above 100%: reproduces"));
  EXPECT_THAT(text, HasSubstr("0% above 100%: within the noise"));
  EXPECT_THAT(text, HasSubstr("roles at 0% above 100%: reproduces"));
}

TEST(ExperimentTables, ADifferenceInsideTwiceItsStandardErrorIsNoise) {
  EXPECT_EQ(compare(Stat{10.0, 1.0, 4}, Stat{11.0, 1.0, 4}), Verdict::WithinNoise);
  EXPECT_EQ(compare(Stat{10.0, 1.0, 4}, Stat{12.0, 1.0, 4}), Verdict::Below);
  EXPECT_EQ(compare(Stat{14.0, 1.0, 4}, Stat{12.0, 1.0, 4}), Verdict::Above);
  EXPECT_EQ(compare(Stat{}, Stat{12.0, 1.0, 4}), Verdict::WithinNoise);
}

}  // namespace
