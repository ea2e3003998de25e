// Two proxies, each in its own "process" (its own ReliableTransport) over a MemoryLink on the
// simulated clock, commit to a plan, allocate its role and end it; the final state is the one the
// same run reaches on the in-process transport, and stays so when the link drops 20 % and repeats
// 10 % of the frames, or reorders them across a reconnection.
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <rapteam/comm/in_process_transport.hpp>
#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/net/fault_injecting_link.hpp>
#include <rapteam/net/memory_link.hpp>
#include <rapteam/net/reliable_transport.hpp>
#include <rapteam/proxy/proxy.hpp>
#include <rapteam/testing/scripted_rap.hpp>
#include <rapteam/top/loader.hpp>

#include "recording_log.hpp"

namespace rapteam::net {
namespace {

using std::chrono::seconds;

constexpr const char* kRoster = R"(<Roster>
  <Team Name="Response Team" MaxAsked="100%" RecirculationDelay="1"/>
  <Rap Id="brigade-1" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="0.9"/>
  </Rap>
  <Rap Id="brigade-2" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="0.6"/>
  </Rap>
</Roster>)";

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

Belief fire(bool extinguished) {
  return Belief("Fire", "b3").set("location", "b3").set("extinguished", extinguished);
}

std::shared_ptr<const state::TeamContext> team_context() {
  auto roster = top::load_roster_from_text(kRoster);
  auto plans = top::load_plans_from_text(kFightFire);
  if (!roster.ok() || !plans.ok()) {
    throw std::runtime_error("the test's roster or plans do not load");
  }
  return std::make_shared<const state::TeamContext>(
      std::make_shared<const top::PlanLibrary>(std::move(*plans.value)),
      std::make_shared<const top::Roster>(std::move(*roster.value)));
}

enum class Network { InProcess, Reliable };

// brigade-1 and brigade-2, each with a scripted RAP that accepts what it is offered.
struct Team {
  explicit Team(Network network, Faults faults = {}) {
    auto context = team_context();
    if (network == Network::InProcess) {
      in_process = std::make_unique<comm::InProcessTransport>(
          executor, 1, comm::LinkConfig{std::chrono::milliseconds(1), 0.0});
    } else {
      memory = std::make_unique<MemoryLink>(executor, log, std::chrono::milliseconds(1));
      faulty = std::make_unique<FaultInjectingLink>(*memory, faults);
    }
    std::uint64_t incarnation = 1;
    for (const char* id : {"brigade-1", "brigade-2"}) {
      Transport* transport = in_process.get();
      if (network == Network::Reliable) {
        ReliableParams params;
        params.incarnation = incarnation++;
        reliable.push_back(std::make_unique<ReliableTransport>(executor, *faulty, log, params));
        transport = reliable.back().get();
      }
      proxies.push_back(
          std::make_unique<proxy::Proxy>(proxy::ProxyConfig{id, context, {}, nullptr},
                                         proxy::ProxyServices{executor, *transport, log},
                                         std::make_unique<rapteam::testing::ScriptedRap>()));
    }
    for (auto& p : proxies) {
      p->start();
    }
  }

  proxy::Proxy& proxy(int i) { return *proxies[static_cast<std::size_t>(i)]; }

  // Fire at b3, seen by brigade-2; the plan is established and its role allocated; then
  // brigade-1, which took it, sees the fire out and the plan ends.
  void run_the_plan() {
    proxy(1).inject(fire(false));
    executor.run_for(seconds(30));
    proxy(0).inject(fire(true));
    executor.run_for(seconds(30));
  }

  // What each proxy believes at the end: its plans, how they ended, their roles' holders, and
  // the roles its RAP holds.
  std::vector<std::string> final_state() const {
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

  comm::SimulatedExecutor executor;
  testing::RecordingLog log;
  std::unique_ptr<comm::InProcessTransport> in_process;
  std::unique_ptr<MemoryLink> memory;
  std::unique_ptr<FaultInjectingLink> faulty;
  std::vector<std::unique_ptr<ReliableTransport>> reliable;
  std::vector<std::unique_ptr<proxy::Proxy>> proxies;  // destroyed before their transports
};

TEST(TwoProxiesOverReliableTransport, CommitToAPlanAllocateItsRoleAndEndIt) {
  Team team(Network::Reliable);
  team.proxy(1).inject(fire(false));
  team.executor.run_for(seconds(30));
  const std::string plan = state::plan_instance_id("Fight Fire", Binding{{"location", "b3"}});
  ASSERT_NE(team.proxy(0).plan(plan), nullptr) << "brigade-1 never heard of the plan";
  EXPECT_TRUE(team.proxy(0).plan(plan)->member);
  // The role is allocated once, and both proxies agree who holds it (brigade-2, which found the
  // fire, offers it to its own RAP first).
  auto holder = team.proxy(1).holder(RoleRef{plan, "Primary"});
  ASSERT_TRUE(holder.has_value());
  EXPECT_EQ(team.proxy(0).holder(RoleRef{plan, "Primary"}), holder);
  EXPECT_EQ(team.proxy(0).roles_held().size() + team.proxy(1).roles_held().size(), 1u);
  // brigade-1 sees the fire out: it ends the joint commitment and tells brigade-2.
  team.proxy(0).inject(fire(true));
  team.executor.run_for(seconds(30));
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(team.proxy(i).plan(plan)->ended.has_value()) << team.proxy(i).id();
    EXPECT_EQ(*team.proxy(i).plan(plan)->ended, Termination::Achieved);
  }
  EXPECT_TRUE(team.proxy(0).roles_held().empty());
  EXPECT_TRUE(team.proxy(1).roles_held().empty());
}

TEST(TwoProxiesOverReliableTransport, ReachTheFinalStateOfTheInProcessTransport) {
  Team simulated(Network::InProcess);
  simulated.run_the_plan();
  Team networked(Network::Reliable);
  networked.run_the_plan();
  ASSERT_FALSE(simulated.final_state().empty());
  EXPECT_EQ(networked.final_state(), simulated.final_state());
}

TEST(TwoProxiesOverReliableTransport, TwentyPercentDroppedAndTenDuplicatedGiveTheSameFinalState) {
  Team clean(Network::Reliable);
  clean.run_the_plan();
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    Team lossy(Network::Reliable, Faults{.drop = 0.2, .duplicate = 0.1, .seed = seed});
    lossy.run_the_plan();
    EXPECT_EQ(lossy.final_state(), clean.final_state()) << "seed " << seed;
    EXPECT_GT(lossy.faulty->dropped() + lossy.faulty->duplicated(), 0u);
    // Every message sent was delivered exactly once.
    std::uint64_t sent = 0;
    std::uint64_t delivered = 0;
    for (const auto& t : lossy.reliable) {
      sent += t->counters().messages.total_sent();
      for (auto n : t->counters().messages.delivered) {
        delivered += n;
      }
    }
    EXPECT_EQ(delivered, sent) << "seed " << seed;
  }
}

TEST(TwoProxiesOverReliableTransport, FramesReorderedByAReconnectionGiveTheSameFinalState) {
  Team clean(Network::Reliable);
  clean.run_the_plan();
  Team reordered(Network::Reliable, Faults{.seed = 9});
  reordered.proxy(1).inject(fire(false));
  reordered.faulty->disconnect();  // everything of the allocation waits, then goes shuffled
  reordered.executor.run_for(std::chrono::milliseconds(300));
  reordered.faulty->reconnect();
  reordered.executor.run_for(seconds(30));
  reordered.proxy(0).inject(fire(true));
  reordered.executor.run_for(seconds(30));
  EXPECT_EQ(reordered.final_state(), clean.final_state());
}

TEST(TwoProxiesOverReliableTransport, AMalformedFrameIsDroppedWithALogLineAndThePlanGoesOn) {
  Team team(Network::Reliable);
  team.memory->inject("brigade-1", std::string("\x01\x02\x03", 3));
  team.run_the_plan();
  EXPECT_TRUE(team.log.contains("brigade-1: dropped a malformed frame: not CBOR"));
  const std::string plan = state::plan_instance_id("Fight Fire", Binding{{"location", "b3"}});
  ASSERT_NE(team.proxy(0).plan(plan), nullptr);
  EXPECT_EQ(team.proxy(0).plan(plan)->ended, Termination::Achieved);
}

}  // namespace
}  // namespace rapteam::net
