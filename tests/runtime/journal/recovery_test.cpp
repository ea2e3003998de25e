// Crash recovery on the simulated clock (issue 14): a team whose every proxy journals to SQLite
// plays one scenario that makes its proxies handle every kind of input; the same scenario is then
// played again with one proxy crashed at one input - before its journal commit, and after it -
// and restarted from its journal. The team must end as it did without the crash: the same roles
// held by the same RAPs (none held twice, none lost), the same plans in the same states, and no
// effect applied twice (the counts of roles taken and plans started are the same).
#include <algorithm>
#include <chrono>
#include <set>

#include <gtest/gtest.h>

#include "crash_team.hpp"

namespace rapteam::testing {
namespace {

using namespace std::chrono_literals;
using Kind = proxy::Event::Kind;

constexpr const char* kRoster = R"(<Roster>
  <Team Name="Rescue Team" MaxAsked="100%" RecirculationDelay="1"/>
  <Rap Id="brigade-1" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Rescue Team"/><Capability Name="FightFire" Value="0.9"/>
    <Autonomy Policy="ask"/>
  </Rap>
  <Rap Id="brigade-2" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Rescue Team"/><Capability Name="FightFire" Value="0.6"/>
    <Autonomy Policy="ask"/>
  </Rap>
  <Rap Id="robot-1" Kind="robot" Adapter="scripted" Capacity="1">
    <Member Team="Rescue Team"/><Capability Name="Search" Value="1"/>
  </Rap>
  <Rap Id="chief" Kind="person" Adapter="scripted" Capacity="0" AllocationExpert="true">
    <Member Team="Rescue Team"/><Autonomy Policy="autonomous" Perform="ask"/>
  </Rap>
  <Rap Id="observer" Kind="agent" Adapter="scripted">
    <Member Team="Rescue Team"/>
  </Rap>
</Roster>)";

constexpr const char* kPlans = R"(<TeamPlans>
<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Rescue Team"/></Team>
  <Precondition><Key Name="location" Type="Input"/><Key Name="extinguished" Value="False"/></Precondition>
  <Postcondition Type="achieved"><Key Name="extinguished" Type="True"/></Postcondition>
  <Role Name="FightFire" Label="Primary"/>
</TeamPlanTemplate>
<TeamPlanTemplate Name="Search">
  <Team><Id Name="Rescue Team"/></Team>
  <Precondition><Key Name="building" Type="Input"/><Key Name="trapped" Value="True"/></Precondition>
  <Role Name="Search" Label="Robot"/>
  <TimeLimit Seconds="60" Otherwise="unachievable"/>
</TeamPlanTemplate>
<TeamPlanTemplate Name="Search Site">
  <Team><Id Name="Rescue Team"/></Team>
  <Precondition><Key Name="site" Type="Input"/><Key Name="collapsed" Value="True"/></Precondition>
  <Postcondition Type="achieved"><Key Name="searched" Value="True"/></Postcondition>
  <Role Name="Search" Label="Robot"/>
</TeamPlanTemplate>
</TeamPlans>)";

Belief fire(const std::string& at, bool out = false) {
  return Belief("Fire", at).set("location", at).set("extinguished", out);
}

/// The scenario: every step acts on what the team holds then, so that it reads the same with a
/// crash or without. Returns the team's outcome.
TeamOutcome play(const TempDir& dir, std::shared_ptr<CrashPlan> plan) {
  HarnessOptions options;
  options.team.journals = [&dir,
                           plan](const top::RapSpec& spec) -> std::unique_ptr<proxy::EventJournal> {
    // The team's context is not known here; the identity only has to be the same on every open.
    journal::Identity identity{spec.id, "crash-test-team", "the crash-recovery test's team"};
    return std::make_unique<CrashingJournal>(
        std::make_unique<journal::SqliteJournal>(dir.file(spec.id + ".journal"), identity), spec.id,
        plan);
  };
  TeamHarness team = TeamHarness::from_text(kRoster, kPlans, options);
  team.team().start();
  auto at = [&](Duration d) { run_until(team, team.now() + d); };
  auto held = [&](const RapId& rap) {
    auto roles = team.rap(rap).holding(RoleKind::Domain);
    return roles.empty() ? std::optional<RoleRef>() : std::optional<RoleRef>(roles.front().role);
  };

  // A fire: the brigades are asked (answers), the members hear of it (messages).
  team.sense("brigade-1", fire("b3"));
  at(1s);
  for (const RapId b : {"brigade-1", "brigade-2"}) {
    if (auto role = held(b)) {
      team.rap(b).progress(*role, 0.5);
      team.rap(b).report_capability("FightFire", 0.8);
      team.rap(b).report_state({Field{"x", std::int64_t{3}}, Field{"water", 0.75}});
    }
  }
  at(1s);
  // A second fire seen by the observer (an observation), taken by the other brigade.
  team.rap("observer").observe(fire("b4"));
  at(2s);
  // The holder of b3 gives it up: reallocated, retried after the recirculation delay (timers).
  for (const RapId b : {"brigade-1", "brigade-2"}) {
    if (auto role = held(b); role && role->plan == "Fight Fire[location=b3]") {
      team.rap(b).give_up(*role);
    }
  }
  at(3s);
  for (const RapId b : {"brigade-1", "brigade-2"}) {
    if (auto role = held(b); role && role->plan == "Fight Fire[location=b4]") {
      team.rap(b).done(*role);
    }
  }
  at(3s);
  // A teammate's proxy believed failed, then back.
  team.team().transport().report_peer_status("brigade-2", "brigade-1", PeerStatus::Failed);
  at(1s);
  team.team().transport().report_peer_status("brigade-2", "brigade-1", PeerStatus::Back);
  at(1s);
  // A trapped civilian (a time-limited search) and two collapsed sites the only robot cannot
  // also take: the chief assigns one and drops the other.
  team.sense("robot-1", Belief("Civilian", "c7").set("building", "b7").set("trapped", true));
  at(1s);
  team.sense("robot-1", Belief("Site", "s1").set("site", "s1").set("collapsed", true));
  at(1s);
  auto chief_roles = [&] { return team.rap("chief").holding(RoleKind::Allocation); };
  if (auto roles = chief_roles(); !roles.empty()) {
    team.rap("chief").assign(roles.front().role, "robot-1");
  }
  at(1s);
  team.sense("observer", Belief("Site", "s2").set("site", "s2").set("collapsed", true));
  at(1s);
  for (const auto& role : chief_roles()) {
    if (role.role.plan == "Search Site[site=s2]") {
      team.rap("chief").drop(role.role);
    }
  }
  at(60s);
  // The time limit's question reaches the chief, who says go on.
  for (const auto& q : team.rap("chief").holding(RoleKind::MetaReasoning)) {
    team.rap("chief").decide(q.role.plan, std::nullopt);
  }
  at(2s);
  team.rap("brigade-1").fail("out of water");
  at(2s);
  team.sense("brigade-2", fire("b3", true));
  at(2s);
  team.proxy("observer").leave();
  at(5s);
  return outcome_of(team);
}

struct Reference {
  TeamOutcome outcome;
  std::vector<std::pair<RapId, Kind>> commits;
};

const Reference& reference() {
  static const Reference r = [] {
    TempDir dir("reference");
    auto plan = std::make_shared<CrashPlan>();
    Reference out;
    out.outcome = play(dir, plan);
    out.commits = plan->log;
    return out;
  }();
  return r;
}

/// The first input of each kind in the reference run: (proxy, its commit number).
std::map<Kind, std::pair<RapId, std::uint64_t>> first_of_each_kind() {
  std::map<Kind, std::pair<RapId, std::uint64_t>> out;
  std::map<RapId, std::uint64_t> n;
  for (const auto& [proxy, kind] : reference().commits) {
    const std::uint64_t k = ++n[proxy];
    out.emplace(kind, std::make_pair(proxy, k));
  }
  return out;
}

TEST(Recovery, TheScenarioMakesTheProxiesHandleEveryKindOfInput) {
  const auto kinds = first_of_each_kind();
  for (int k = 0; k <= static_cast<int>(Kind::Timer); ++k) {
    EXPECT_TRUE(kinds.contains(static_cast<Kind>(k)))
        << "no '" << to_string(static_cast<Kind>(k)) << "' input in the scenario";
  }
}

TEST(Recovery, NoRoleIsHeldTwiceInTheRunWithoutACrash) {
  std::map<RoleRef, int> holders;
  for (const auto& [proxy, roles] : reference().outcome.roles_held) {
    for (const auto& role : roles) {
      EXPECT_EQ(++holders[role], 1) << role.str() << " held twice";
    }
  }
  EXPECT_GT(reference().outcome.roles_accepted, 0u);
}

class CrashAtEachKind : public ::testing::TestWithParam<std::tuple<Kind, CrashPoint>> {};

TEST_P(CrashAtEachKind, TheTeamEndsAsWithoutTheCrash) {
  const auto [kind, point] = GetParam();
  const auto kinds = first_of_each_kind();
  auto it = kinds.find(kind);
  ASSERT_NE(it, kinds.end()) << "the scenario has no '" << to_string(kind) << "' input";
  TempDir dir(std::string(to_string(kind)) + (point == CrashPoint::BeforeCommit ? "-b" : "-a"));
  auto plan = std::make_shared<CrashPlan>();
  plan->proxy = it->second.first;
  plan->commit = it->second.second;
  plan->point = point;
  const TeamOutcome outcome = play(dir, plan);
  ASSERT_TRUE(plan->fired);
  EXPECT_EQ(outcome, reference().outcome) << "with the crash of " << it->second.first << " at "
                                          << "its input " << it->second.second << ":\n"
                                          << describe(outcome) << "without:\n"
                                          << describe(reference().outcome);
  std::map<RoleRef, int> holders;
  for (const auto& [proxy, roles] : outcome.roles_held) {
    for (const auto& role : roles) {
      EXPECT_EQ(++holders[role], 1) << role.str() << " held twice";
    }
  }
}

std::vector<Kind> all_kinds() {
  std::vector<Kind> out;
  for (int k = 0; k <= static_cast<int>(Kind::Timer); ++k) {
    out.push_back(static_cast<Kind>(k));
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Recovery, CrashAtEachKind,
                         ::testing::Combine(::testing::ValuesIn(all_kinds()),
                                            ::testing::Values(CrashPoint::BeforeCommit,
                                                              CrashPoint::AfterCommit)),
                         [](const auto& p) {
                           std::string name(to_string(std::get<0>(p.param)));
                           std::erase(name, '-');
                           return name + (std::get<1>(p.param) == CrashPoint::BeforeCommit
                                              ? "_BeforeItsCommit"
                                              : "_AfterItsCommit");
                         });

}  // namespace
}  // namespace rapteam::testing
