// The message budget of the default rescue run (issue 11, section 2). The target is 20
// messages per allocated role. With the capability rule of docs/communication.md ("Only news")
// the runtime sent 52.7 on the default seed (44-60 over seeds 1-5); the churn round of issue 11
// (a brigade keeps a role it took with an empty tank, docs/rescue.md) brought it to 47.2
// (42.9-49.9). The round after it (a plan announced only to the teammates that may act on it;
// one pass for the roles of one plan going to one teammate, standing in for that teammate's
// plan-established and role-released) cut it to 29.2 (3,129 messages for 107 allocated roles;
// 26.0-31.1 over seeds 1-5, destroyed share within 0.02 points). The budget is 30: it fails when
// proxies become chattier than that. Why 20 is not reached with seed-justified rules is in
// docs/communication.md ("Measured"). Runs `rapteam run --json --no-db` as a user would (about
// half a second in a release build, a few seconds under the sanitizers) and reads the summary's
// counts; the failure message gives the counts per message type.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"

namespace {

constexpr double kBudgetPerAllocatedRole = 30.0;

TEST(MessageBudget, TheDefaultRescueRunStaysWithinItsMessagesPerAllocatedRole) {
#if RAPTEAM_WITH_RESCUE
  const auto r = rapteam::cli_test::run_cli("run --json --no-db");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  const auto roles = summary.at("roles_allocated").get<std::uint64_t>();
  const auto messages = summary.at("messages").get<std::uint64_t>();
  ASSERT_GT(roles, 0u) << "the default run allocated no role";
  const double per_role = static_cast<double>(messages) / static_cast<double>(roles);
  EXPECT_LE(per_role, kBudgetPerAllocatedRole)
      << messages << " messages for " << roles << " allocated roles; by type "
      << summary.at("messages_by_type").dump();
#else
  GTEST_SKIP() << "built without the rescue component (RAPTEAM_WITH_RESCUE=OFF)";
#endif
}

}  // namespace
