// Messages at scale (issue 11, section 2): a proxy tells a teammate only what may be news to it.
// CapabilityInformation goes when communicate? weighs its news (against the last report) above
// the cost of the messages, at most once per capability interval per proxy; role-released and
// plan-ended go only to members who may not know. On the deterministic in-process transport.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

const RoleRef kPrimary{"Fight Fire[location=b3]", "Primary"};

// Seed 003's Figure 2: a Fight Fire plan with two roles.
constexpr const char* kTwoRoleFire = R"(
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
  <Role Name="FightFire" Label="Secondary"></Role>
</TeamPlanTemplate>)";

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
  void load_team(HarnessOptions options = {}, const char* plans = kFightFire) {
    options.team.trace = true;
    load(rescue_roster("100%"), plans, std::move(options));
    settle();
    team().team().transport().on_delivery([this](const Message& m) {
      delivered_.push_back(std::string(to_string(m.type())) + " " + m.from + "->" + m.to);
    });
  }
  void report_distance(const std::string& rap, double d) {
    team().proxy(rap).context().report_state({Field{"d", d}});
  }
  /// The receivers of the messages of `type` delivered since the last call, sorted.
  std::vector<std::string> receivers(MessageType type) {
    const std::string prefix = std::string(to_string(type)) + " ";
    std::vector<std::string> out;
    for (const std::string& line : delivered_) {
      if (line.rfind(prefix, 0) == 0) {
        out.push_back(line.substr(line.find("->") + 2));
      }
    }
    delivered_.clear();
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  std::vector<std::string> delivered_;
};

using Receivers = std::vector<std::string>;

// The rule reverted from main (issue 11) weighed a first report against an empty one and found
// a state change that moved no capability no news: no brigade's position ever reached the chief.
TEST_F(MessageEconomy, ATeammatesFirstReportIsNewsToEveryTeammate) {
  HarnessOptions options;
  options.team.capabilities = std::make_shared<DistanceModel>();
  load_team(std::move(options));
  report_distance("brigade-2", 50.0);  // no plan: no capability it reports moves
  settle();
  EXPECT_EQ(receivers(MessageType::CapabilityInfo),
            (Receivers{"brigade-1", "brigade-3", "chief", "observer"}));
}

// An allocation expert (the chief) sees the team only through capability reports: every change
// of a teammate's state is news to him, even one that barely moves a capability.
TEST_F(MessageEconomy, AnAllocationExpertHearsEveryStateChangeTheOthersDoNot) {
  HarnessOptions options;
  options.team.capabilities = std::make_shared<DistanceModel>();
  load_team(std::move(options));
  report_distance("brigade-2", 50.0);
  settle();
  receivers(MessageType::CapabilityInfo);
  sense("observer", fire("b3"));
  settle();
  ASSERT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-1");
  receivers(MessageType::CapabilityInfo);
  advance(std::chrono::seconds(20));
  report_distance("brigade-2", 45.0);  // 0.3 -> 0.33: no news to the brigades
  settle();
  EXPECT_EQ(receivers(MessageType::CapabilityInfo), (Receivers{"chief"}));
}

// Before: a brigade that took a fire sent a capability report with its new load to the four
// teammates the role-accepted had just told. Only the chief, whom the role messages do not tell
// everything (he allocates by the whole team's state), hears it now.
TEST_F(MessageEconomy, ALoadChangeTheRoleMessagesAlreadyToldGoesOnlyToTheExperts) {
  load_team();
  team().proxy("brigade-1").context().report_capability("FightFire", 0.9);
  settle();
  ASSERT_EQ(receivers(MessageType::CapabilityInfo).size(), 4u);
  advance(std::chrono::seconds(20));
  sense("observer", fire("b3"));
  settle();
  ASSERT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-1");
  EXPECT_EQ(receivers(MessageType::CapabilityInfo), (Receivers{"chief"}));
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

// With three brigades to tell and the default costs (1 x news x 20 > 3 x 1), a state change is
// worth a report to them when it moves the RAP's capability for an active plan's role by more
// than 0.15; the chief hears every change.
TEST_F(MessageEconomy, AStateChangeIsReportedOnlyWhenItMovesTheCapabilityEnough) {
  HarnessOptions options;
  options.team.capabilities = std::make_shared<DistanceModel>();
  load_team(std::move(options));
  sense("observer", fire("b3"));
  settle();
  ASSERT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-1");
  receivers(MessageType::CapabilityInfo);
  report_distance("brigade-2", 10.0);  // a first report
  settle();
  EXPECT_EQ(receivers(MessageType::CapabilityInfo).size(), 4u);
  advance(std::chrono::seconds(20));
  report_distance("brigade-2", 15.0);  // 0.54 -> 0.51: news to the chief only
  settle();
  EXPECT_EQ(receivers(MessageType::CapabilityInfo), (Receivers{"chief"}));
  advance(std::chrono::seconds(20));
  report_distance("brigade-2", 60.0);  // 0.54 told -> 0.24: news
  settle();
  EXPECT_EQ(receivers(MessageType::CapabilityInfo),
            (Receivers{"brigade-1", "brigade-3", "chief", "observer"}));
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

// In a team too large to announce plans to, the instantiator tells one teammate, the plan's
// rendezvous, where simultaneous instantiations meet (docs/communication.md). select starts its
// ties there, so the plan's first role-allocation pass usually goes to that teammate; the pass
// carries the plan and its members, and a plan-established beside it would tell it nothing new.
// Before issue 11 both were sent (`rapteam bench allocate --observer`: 3.36 messages per role).
TEST_F(MessageEconomy, APassToThePlansRendezvousTeammateStandsInForItsPlanEstablished) {
  constexpr int kBrigades = 30;
  std::string roster = R"(<Roster><Team Name="Response Team" MaxAsked="100%"/>)";
  roster += R"(<Rap Id="observer" Kind="agent" Adapter="scripted" Capacity="1">)"
            R"(<Member Team="Response Team"/></Rap>)";
  for (int i = 10; i < 10 + kBrigades; ++i) {
    roster += R"(<Rap Id="brigade-)" + std::to_string(i) +
              R"(" Kind="agent" Adapter="scripted" Capacity="1"><Member Team="Response Team"/>)"
              R"(<Capability Name="FightFire" Value="0.5"/></Rap>)";
  }
  roster += "</Roster>";
  load(roster, kFightFire);
  sense("observer", fire("b3"));
  settle();
  const auto holder_id = holder("observer", "Fight Fire", at("b3"), "Primary");
  ASSERT_TRUE(holder_id.has_value());
  EXPECT_EQ(messages(MessageType::PlanEstablished), 0u);
  EXPECT_EQ(messages(MessageType::AllocationPass), 1u);
  EXPECT_EQ(messages(MessageType::RoleAccepted), 1u);
  EXPECT_EQ(team().messages(), 2u) << "one pass and one claim for the role";
  // The holder is the rendezvous (the observer told nobody else) and a member of the plan, as a
  // plan-established would have made it: it ends the plan when it is told the fire is out.
  const auto& plans = team().proxy(*holder_id).plans();
  const auto plan = plans.find("Fight Fire[location=b3]");
  ASSERT_NE(plan, plans.end());
  EXPECT_TRUE(plan->second.member);
  sense("observer", fire("b3", /*extinguished=*/true));
  settle();
  EXPECT_TRUE(team().active_plans("Fight Fire").empty());
  EXPECT_FALSE(rap(*holder_id).holds(kPrimary));
}

// Seed 003, section 4: "incapable RAPs may never know anything about it". The observer can do
// no role of a Fight Fire plan and allocates nothing: a plan brigade-1 starts is announced to the
// brigades and the chief, not to it (before issue 11's establishment rule: to all four).
TEST_F(MessageEconomy, APlanIsNotAnnouncedToATeammateThatCanDoNoneOfItsRoles) {
  load_team();
  receivers(MessageType::PlanEstablished);
  const auto claims = messages(MessageType::RoleAccepted);
  sense("brigade-1", fire("b3"));
  settle();
  EXPECT_EQ(receivers(MessageType::PlanEstablished),
            (Receivers{"brigade-2", "brigade-3", "chief"}));
  EXPECT_EQ(plan("observer", "Fight Fire", at("b3")), nullptr);
  for (const char* proxy : {"brigade-1", "brigade-2", "brigade-3", "chief"}) {
    EXPECT_EQ(holder(proxy, "Fight Fire", at("b3"), "Primary"), "brigade-1") << proxy;
  }
  // Nor does it hear the role's holder or the plan's end: it is not a member.
  EXPECT_EQ(messages(MessageType::RoleAccepted) - claims, 3u);
  sense("brigade-2", fire("b3", /*extinguished=*/true));
  settle();
  EXPECT_TRUE(team().active_plans("Fight Fire").empty());
  EXPECT_EQ(receivers(MessageType::PlanEnded), (Receivers{"brigade-1", "brigade-3", "chief"}));
  EXPECT_FALSE(rap("brigade-1").holds(kPrimary));
}

// Seed 003, section 4.2: "creating role-reallocation roles for several roles and sending all the
// role-reallocation roles to a capable RAP". Every brigade is busy, so both roles of the fire the
// observer finds travel the same way, brigade-1, brigade-2, brigade-3, then up to the chief: one
// pass per hop carries both (4 messages; 8 before), and the first pass stands in for the
// plan-established to brigade-1 (3 announcements; 4 before).
TEST_F(MessageEconomy, RolesOfOnePlanPassedToOneTeammateTogetherTravelInOnePass) {
  load_team({}, kTwoRoleFire);
  sense("brigade-1", fire("b1"));
  settle();
  sense("brigade-3", fire("b2"));
  settle();
  for (const auto& [where, label, who] :
       {std::tuple{"b1", "Primary", "brigade-1"}, std::tuple{"b1", "Secondary", "brigade-2"},
        std::tuple{"b2", "Primary", "brigade-3"}}) {
    ASSERT_EQ(holder("chief", "Fight Fire", at(where), label), who) << where << " " << label;
  }
  receivers(MessageType::AllocationPass);
  const auto announced = messages(MessageType::PlanEstablished);
  sense("observer", fire("b5"));
  settle();
  EXPECT_EQ(receivers(MessageType::AllocationPass),
            (Receivers{"brigade-1", "brigade-2", "brigade-3", "chief"}));
  EXPECT_EQ(messages(MessageType::PlanEstablished) - announced, 3u);
  // Each role was still offered to every brigade and went up to the chief, who holds both: as
  // brigades become free he assigns them.
  sense("brigade-3", fire("b2", /*extinguished=*/true));
  settle();
  sense("brigade-1", fire("b1", /*extinguished=*/true));
  settle();
  const auto primary = holder("observer", "Fight Fire", at("b5"), "Primary");
  const auto secondary = holder("observer", "Fight Fire", at("b5"), "Secondary");
  ASSERT_TRUE(primary.has_value());
  ASSERT_TRUE(secondary.has_value());
  EXPECT_NE(*primary, *secondary);
  EXPECT_TRUE(plan("brigade-1", "Fight Fire", at("b5"))->member);
}

// A RAP gives its role up and its proxy passes the role on at once: the pass says the role is
// open, so the teammate it goes to is not also sent the role-released; it hears of the release
// from the pass, as it would from the message (it no longer counts the old holder).
TEST_F(MessageEconomy, APassFromTheRolesHolderStandsInForItsRoleReleased) {
  load_team();
  sense("observer", fire("b3"));
  settle();
  ASSERT_EQ(holder("brigade-2", "Fight Fire", at("b3"), "Primary"), "brigade-1");
  receivers(MessageType::RoleReleased);
  rap("brigade-1").give_up(kPrimary, "tank empty");
  settle();
  EXPECT_EQ(receivers(MessageType::RoleReleased), (Receivers{"brigade-3", "chief", "observer"}));
  for (const char* proxy : {"brigade-1", "brigade-2", "brigade-3", "chief", "observer"}) {
    EXPECT_EQ(holder(proxy, "Fight Fire", at("b3"), "Primary"), "brigade-2") << proxy;
  }
}

}  // namespace
}  // namespace rapteam::testing
