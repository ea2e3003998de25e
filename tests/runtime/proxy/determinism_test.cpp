// The same inputs and seed give the same run, message for message, on a lossy network too; and a
// proxy whose plans would not settle stops with an error instead of spinning.
#include <gtest/gtest.h>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

std::vector<std::string> run_once(std::uint64_t seed) {
  HarnessOptions options;
  options.team.trace = true;
  options.team.seed = seed;
  options.team.link.loss = 0.2;
  options.team.link.latency = std::chrono::milliseconds(25);
  auto team = TeamHarness::from_text(rescue_roster("100%"), kFightFire, options);
  for (int i = 0; i < 6; ++i) {
    team.sense(i % 2 == 0 ? "observer" : "brigade-1", fire("b" + std::to_string(i)));
  }
  team.advance(seconds(30));
  team.sense("brigade-2", fire("b1", true));
  team.advance(seconds(30));
  return team.trace();
}

TEST(Determinism, TheSameSeedGivesTheSameMessageTraceTwice) {
  const auto first = run_once(7);
  const auto second = run_once(7);
  ASSERT_GT(first.size(), 10u);
  EXPECT_EQ(first, second);
  // And the seed matters: losses fall elsewhere.
  EXPECT_NE(first, run_once(8));
}

TEST(SettleBound, APlanSetThatDoesNotSettleStopsWithAnErrorAndTheProxyGoesOn) {
  class Lines final : public LogSink {
   public:
    void write(LogLevel level, std::string_view, std::string_view text) override {
      if (level == LogLevel::Error) {
        errors.emplace_back(text);
      }
    }
    std::vector<std::string> errors;
  } lines;
  HarnessOptions options;
  options.team.log = &lines;
  options.team.params.settle_bound = 3;  // far fewer changes than starting a plan takes
  auto team = TeamHarness::from_text(rescue_roster(), kFightFire, options);
  team.sense("brigade-1", fire("b3"));
  ASSERT_TRUE(team.settle());
  EXPECT_EQ(team.proxy("brigade-1").counters().settle_failures, 1u);
  ASSERT_FALSE(lines.errors.empty());
  EXPECT_NE(lines.errors[0].find("did not settle"), std::string::npos);
  // The proxy still works: a later event is handled.
  team.sense("brigade-1", fire("b3", true));
  EXPECT_TRUE(team.settle());
}

}  // namespace
}  // namespace rapteam::testing
