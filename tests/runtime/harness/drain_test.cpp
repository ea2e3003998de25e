// TeamHarness::drain(), what a declarative <Settle/> does: messages in flight arrive, timers after
// them wait for advance(); and the in-process transport's partition and in-flight queries it and
// the plan tests' network steps are built on.
#include <gtest/gtest.h>

#include <rapteam/comm/in_process_transport.hpp>
#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/testing/team_harness.hpp>

#include "plan_test_files.hpp"

namespace rapteam::testing {
namespace {

using namespace std::chrono_literals;

Belief suspicious(const std::string& area) {
  return Belief("Area", area).set("area", area).set("suspicious", true);
}

TEST(TeamHarnessDrain, StopsBeforeATimerThatNoMessageWaitsFor) {
  auto team = TeamHarness::from_text(files::roster("autonomous"), files::plans());
  team.sense("observer", suspicious("a1"));
  ASSERT_TRUE(team.drain());
  EXPECT_LT(team.now(), TimePoint{} + 1s) << "the clock moved only for messages";
  const auto* plan = team.plan("observer", "Watch", binding("area", "a1"));
  ASSERT_NE(plan, nullptr);
  EXPECT_TRUE(plan->active()) << "the 30 s time limit waits for advance()";
  EXPECT_EQ(team.holder("observer", "Watch", binding("area", "a1"), "Watcher"), "alice");
}

TEST(TeamHarnessDrain, SettleStillRunsTimersForTheCppFixture) {
  auto team = TeamHarness::from_text(files::roster("autonomous"), files::plans());
  team.sense("observer", suspicious("a1"));
  ASSERT_TRUE(team.settle());
  EXPECT_FALSE(team.plan("observer", "Watch", binding("area", "a1"))->active());
}

TEST(InProcessTransportPartition, LosesMessagesAcrossThePartitionOnly) {
  comm::SimulatedExecutor executor;
  comm::InProcessTransport transport(executor, 1);
  transport.record_trace(true);
  int a = 0;
  int b = 0;
  int c = 0;
  transport.attach("a", [&](Message) { ++a; });
  transport.attach("b", [&](Message) { ++b; });
  transport.attach("c", [&](Message) { ++c; });
  transport.partition({"a"});
  auto send = [&](const char* from, const char* to) {
    transport.send(Message{from, to, msg::PlanDecision{"p", std::nullopt, from}});
  };
  send("a", "b");
  send("b", "a");
  send("b", "c");
  EXPECT_TRUE(transport.next_delivery().has_value()) << "b -> c is on its way";
  executor.run_until_idle();
  EXPECT_EQ(a, 0);
  EXPECT_EQ(b, 0);
  EXPECT_EQ(c, 1);
  EXPECT_FALSE(transport.next_delivery().has_value());
  transport.heal();
  send("a", "b");
  executor.run_until_idle();
  EXPECT_EQ(b, 1);
}

}  // namespace
}  // namespace rapteam::testing
