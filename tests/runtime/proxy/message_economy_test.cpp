// Messages at scale (issue 11, section 2): a proxy tells a teammate only what may be news to it.
// CapabilityInformation goes when communicate? weighs its news (against the last report) above
// the cost of the messages, at most once per capability interval per proxy; role-released and
// plan-ended go only to members who may not know. On the deterministic in-process transport.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

const RoleRef kPrimary{"Fight Fire[location=b3]", "Primary"};

/// A capability that falls with the RAP's reported distance `d` (a state field) from every fire:
/// c = roster value x (1 - d / 100), clamped; the roster's value while nothing is reported.
class DistanceModel final : public allocation::CapabilityModel {
 public:
  double capability(const allocation::CapabilityQuery& query) const override {
    double base = query.rap.capability(query.capability);
    if (query.known == nullptr) {
      return base;
    }
    if (const double* reported = query.known->capability(query.capability)) {
      base = *reported;
    }
    for (const Field& f : query.known->state) {
      if (f.name == "d") {
        if (const auto* d = std::get_if<double>(&f.value)) {
          return base * std::clamp(1.0 - *d / 100.0, 0.0, 1.0);
        }
      }
    }
    return base;
  }
  bool per_capability_only() const override { return false; }
};

class MessageEconomy : public PlanTest {
 protected:
  void load_team(HarnessOptions options = {}) {
    options.team.trace = true;
    load(rescue_roster("100%"), kFightFire, std::move(options));
    settle();
  }
  void report_distance(const std::string& rap, double d) {
    team().proxy(rap).context().report_state({Field{"d", d}});
  }
};

// Before: a brigade that took a fire sent a capability report with its new load to the four
// teammates the role-accepted had just told.
TEST_F(MessageEconomy, ALoadChangeTheRoleMessagesAlreadyToldIsNotReportedAgain) {
  load_team();
  sense("observer", fire("b3"));
  settle();
  ASSERT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-1");
  EXPECT_EQ(messages(MessageType::CapabilityInfo), 0u);
  EXPECT_GE(messages(MessageType::RoleAccepted), 4u) << "the members heard it from the claim";
  // The observer still knows brigade-1 is busy: a second fire goes to brigade-2 first.
  sense("observer", fire("b4"));
  settle();
  EXPECT_EQ(holder("observer", "Fight Fire", at("b4"), "Primary"), "brigade-2");
}

TEST_F(MessageEconomy, ACapabilityChangeIsNewsToEveryTeammate) {
  load_team();
  team().proxy("brigade-3").context().report_capability("FightFire", 0.95);
  settle();
  EXPECT_EQ(messages(MessageType::CapabilityInfo), 4u);
  sense("observer", fire("b3"));
  settle();
  EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-3");
}

// With four recipients and the default costs (1 x news x 20 > 4 x 1), a state change is worth a
// report when it moves the RAP's capability for an active plan's role by more than 0.2.
TEST_F(MessageEconomy, AStateChangeIsReportedOnlyWhenItMovesTheCapabilityEnough) {
  HarnessOptions options;
  options.team.capabilities = std::make_shared<DistanceModel>();
  load_team(std::move(options));
  report_distance("brigade-2", 50.0);
  settle();
  EXPECT_EQ(messages(MessageType::CapabilityInfo), 0u) << "no plan: no role it could miss";

  sense("observer", fire("b3"));
  settle();
  ASSERT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-1");
  const std::uint64_t before = messages(MessageType::CapabilityInfo);
  report_distance("brigade-2", 10.0);  // 0.6 told (nothing reported) -> 0.54: no news
  settle();
  EXPECT_EQ(messages(MessageType::CapabilityInfo), before);
  report_distance("brigade-2", 60.0);  // 0.6 -> 0.24: news
  settle();
  EXPECT_EQ(messages(MessageType::CapabilityInfo), before + 4u);
  advance(std::chrono::seconds(60));
  report_distance("brigade-2", 70.0);  // 0.24 told -> 0.18: no news
  settle();
  EXPECT_EQ(messages(MessageType::CapabilityInfo), before + 4u);
}

TEST_F(MessageEconomy, CapabilityReportsAreRateBoundedPerProxyAndTheLastChangeStillGoes) {
  HarnessOptions options;
  options.team.params.capability_interval = std::chrono::seconds(10);
  load_team(std::move(options));
  auto& context = team().proxy("brigade-3").context();
  context.report_capability("FightFire", 0.5);
  advance(std::chrono::seconds(1));
  EXPECT_EQ(messages(MessageType::CapabilityInfo), 4u);
  context.report_capability("FightFire", 0.7);
  advance(std::chrono::seconds(1));
  context.report_capability("FightFire", 0.95);
  advance(std::chrono::seconds(5));
  EXPECT_EQ(messages(MessageType::CapabilityInfo), 4u) << "within the interval: held back";
  advance(std::chrono::seconds(5));
  EXPECT_EQ(messages(MessageType::CapabilityInfo), 8u) << "the interval ended: one report";
  sense("observer", fire("b3"));
  settle();
  EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-3")
      << "the report that went is the last change";
}

}  // namespace
}  // namespace rapteam::testing
