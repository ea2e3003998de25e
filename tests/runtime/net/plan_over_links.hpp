// The plan test of two_proxies_test.cpp (a fire found by the second proxy, its role allocated,
// the fire seen out by the first and the plan ended), for running over real links on the real
// clock: each proxy in its own "process" (its own link and ReliableTransport), optionally with a
// FaultInjectingLink under the reliable transport. Its final state must be the one the same test
// reaches on the simulated clock and the in-process transport (simulated_final_state). Every wait
// is a condition bounded in time (the caller's run_until); nothing asserts how long it took.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include <rapteam/comm/in_process_transport.hpp>
#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/net/fault_injecting_link.hpp>
#include <rapteam/net/reliable_transport.hpp>
#include <rapteam/proxy/proxy.hpp>
#include <rapteam/testing/scripted_rap.hpp>
#include <rapteam/top/loader.hpp>

namespace rapteam::net::plan_over_links {

inline std::shared_ptr<const state::TeamContext> team_context(const RapId& first,
                                                              const RapId& second) {
  const std::string roster = fmt::format(R"(<Roster>
  <Team Name="Response Team" MaxAsked="100%" RecirculationDelay="1"/>
  <Rap Id="{}" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="0.9"/>
  </Rap>
  <Rap Id="{}" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="0.6"/>
  </Rap>
</Roster>)",
                                         first, second);
  constexpr const char* kFightFire = R"(
<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"></Id></Team>
  <Precondition>
    <Key Name="location" Type="Input"></Key>
    <Key Name="extinguished" Value="False"></Key>
  </Precondition>
  <Postcondition Type="achieved">
    <Key Name="extinguished" Type="True"></Key>
  </Postcondition>
  <Role Name="FightFire" Label="Primary"></Role>
</TeamPlanTemplate>)";
  auto r = top::load_roster_from_text(roster);
  auto plans = top::load_plans_from_text(kFightFire);
  if (!r.ok() || !plans.ok()) {
    throw std::runtime_error("the test's roster or plans do not load");
  }
  return std::make_shared<const state::TeamContext>(
      std::make_shared<const top::PlanLibrary>(std::move(*plans.value)),
      std::make_shared<const top::Roster>(std::move(*r.value)));
}

inline Belief fire(bool extinguished) {
  return Belief("Fire", "b3").set("location", "b3").set("extinguished", extinguished);
}

inline const std::string& plan_id() {
  static const std::string id = state::plan_instance_id("Fight Fire", Binding{{"location", "b3"}});
  return id;
}

/// What each proxy believes: its plans, how they ended, their roles' status and holders, and the
/// roles its RAP holds.
inline std::vector<std::string> final_state(
    const std::vector<std::unique_ptr<proxy::Proxy>>& proxies) {
  std::vector<std::string> lines;
  for (const auto& p : proxies) {
    for (const auto& [id, plan] : p->plans()) {
      std::string line = fmt::format("{}: {} member={} ended={}", p->id(), id, plan.member,
                                     plan.ended ? to_string(*plan.ended) : "no");
      for (const auto& role : plan.roles) {
        line +=
            fmt::format(" role(status={} holder={})", static_cast<int>(role.status), role.holder);
      }
      lines.push_back(line);
    }
    lines.push_back(fmt::format("{}: holds {} roles", p->id(), p->roles_held().size()));
  }
  return lines;
}

inline std::unique_ptr<proxy::Proxy> make_proxy(
    const RapId& id, const std::shared_ptr<const state::TeamContext>& context, Executor& executor,
    Transport& transport, LogSink& log) {
  return std::make_unique<proxy::Proxy>(proxy::ProxyConfig{id, context, {}, nullptr},
                                        proxy::ProxyServices{executor, transport, log},
                                        std::make_unique<rapteam::testing::ScriptedRap>());
}

/// The plan test on the simulated clock and the in-process transport: the final state.
inline std::vector<std::string> simulated_final_state(const RapId& first, const RapId& second,
                                                      LogSink& log) {
  comm::SimulatedExecutor executor;
  comm::InProcessTransport transport(executor, 1,
                                     comm::LinkConfig{std::chrono::milliseconds(1), 0.0});
  const auto context = team_context(first, second);
  std::vector<std::unique_ptr<proxy::Proxy>> proxies;
  proxies.push_back(make_proxy(first, context, executor, transport, log));
  proxies.push_back(make_proxy(second, context, executor, transport, log));
  for (auto& p : proxies) {
    p->start();
  }
  proxies[1]->inject(fire(false));
  executor.run_for(std::chrono::seconds(30));
  proxies[0]->inject(fire(true));
  executor.run_for(std::chrono::seconds(30));
  return final_state(proxies);
}

/// Two proxies over `links` (one per "process", `links[i]` for `ids[i]`), each under a
/// ReliableTransport of its own (with a FaultInjectingLink between when `faults` inject any), on
/// `executor`, started at once (a link that learns its peers' endpoints only once they listen is
/// told them by the caller afterwards; what was sent before is retried). run_the_plan's
/// `run_until` runs the links' event loop until its condition holds or its time bound passes.
struct RealTeam {
  RealTeam(Executor& executor, LogSink& log, std::vector<Link*> links, std::vector<RapId> ids,
           Faults faults, ReliableParams params = {})
      : ids_(ids) {
    const auto context = team_context(ids[0], ids[1]);
    for (std::size_t i = 0; i < 2; ++i) {
      Link* link = links[i];
      if (faults.drop > 0.0 || faults.duplicate > 0.0) {
        Faults own = faults;
        own.seed = faults.seed + i;
        faulty.push_back(std::make_unique<FaultInjectingLink>(*link, own));
        link = faulty.back().get();
      }
      params.incarnation = i + 1;
      reliable.push_back(std::make_unique<ReliableTransport>(executor, *link, log, params));
      proxies.push_back(make_proxy(ids[i], context, executor, *reliable.back(), log));
    }
    for (auto& p : proxies) {
      p->start();
    }
  }

  /// The plan test; false (with what was seen) if a step's condition did not come true in time.
  ::testing::AssertionResult run_the_plan(
      const std::vector<std::string>& expected,
      const std::function<bool(const std::function<bool()>&)>& run_until) {
    proxies[1]->inject(fire(false));
    const RoleRef role{plan_id(), "Primary"};
    const bool allocated = run_until([&] {
      const proxy::Proxy& a = *proxies[0];
      const proxy::Proxy& b = *proxies[1];
      return a.plan(plan_id()) != nullptr && a.plan(plan_id())->member &&
             b.holder(role).has_value() && a.holder(role) == b.holder(role);
    });
    if (!allocated) {
      return ::testing::AssertionFailure()
             << "the plan was not established and its role allocated in time:\n"
             << fmt::format("{}", fmt::join(final_state(proxies), "\n"));
    }
    proxies[0]->inject(fire(true));
    if (!run_until([&] { return final_state(proxies) == expected; })) {
      return ::testing::AssertionFailure()
             << "the simulated run's final state was not reached in time:\n"
             << fmt::format("{}", fmt::join(final_state(proxies), "\n")) << "\nexpected:\n"
             << fmt::format("{}", fmt::join(expected, "\n"));
    }
    return ::testing::AssertionSuccess();
  }

  std::uint64_t faults_injected() const {
    std::uint64_t n = 0;
    for (const auto& f : faulty) {
      n += f->dropped() + f->duplicated();
    }
    return n;
  }

  std::vector<RapId> ids_;
  // Destroyed in reverse: the proxies before their transports, those before the fault layers.
  std::vector<std::unique_ptr<FaultInjectingLink>> faulty;
  std::vector<std::unique_ptr<ReliableTransport>> reliable;
  std::vector<std::unique_ptr<proxy::Proxy>> proxies;
};

}  // namespace rapteam::net::plan_over_links
