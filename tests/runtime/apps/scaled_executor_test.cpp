// The team clock of `rapteam run --processes` (runtime/apps/scaled_executor.hpp): team time runs
// `scale` times as fast as the clock under it, on the simulated clock here.
#include "scaled_executor.hpp"

#include <vector>

#include <gtest/gtest.h>

#include <rapteam/comm/simulated_executor.hpp>

namespace {

using rapteam::seconds;
using rapteam::TimePoint;

TEST(ScaledExecutor, TeamTimeIsTheInnerTimeTimesTheScale) {
  rapteam::comm::SimulatedExecutor inner(TimePoint{seconds(2.0)});
  rapteam::cli::ScaledExecutor team(inner, 600.0);
  EXPECT_EQ(team.now(), TimePoint{seconds(1200.0)});
  inner.run_for(seconds(0.05));
  EXPECT_EQ(team.now(), TimePoint{seconds(1230.0)}) << "a step of 30 s in 0.05 s";
}

TEST(ScaledExecutor, ATaskDueAtTeamTimeRunsWhenTheInnerClockReachesItOverTheScale) {
  rapteam::comm::SimulatedExecutor inner;
  rapteam::cli::ScaledExecutor team(inner, 600.0);
  std::vector<int> ran;
  team.schedule_after(seconds(30.0), [&] { ran.push_back(2); });
  team.schedule_after(seconds(15.0), [&] { ran.push_back(1); });
  const auto cancelled = team.schedule_after(seconds(20.0), [&] { ran.push_back(3); });
  EXPECT_TRUE(team.cancel(cancelled));
  inner.run_until(TimePoint{seconds(0.0249)});
  EXPECT_TRUE(ran.empty());
  inner.run_until(TimePoint{seconds(0.025)});
  EXPECT_EQ(ran, std::vector<int>{1}) << "15 s of team time is 0.025 s of inner time";
  inner.run_until(TimePoint{seconds(0.05)});
  EXPECT_EQ(ran, (std::vector<int>{1, 2}));
  EXPECT_EQ(team.now(), TimePoint{seconds(30.0)});
}

TEST(ScaledExecutor, NeverStaysNever) {
  rapteam::comm::SimulatedExecutor inner;
  rapteam::cli::ScaledExecutor team(inner, 0.5);
  bool ran = false;
  team.schedule_at(TimePoint::max(), [&] { ran = true; });
  inner.run_until(TimePoint{seconds(1e6)});
  EXPECT_FALSE(ran);
}

}  // namespace
