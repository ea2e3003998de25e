// STEAM repair when a teammate's proxy fails (Transport::on_peer_status), and its return: the
// in-process transport's failure detector (report_peer_status) says what a network transport
// would after missed heartbeats or a broker's last will, on the simulated clock.
#include <algorithm>
#include <memory>

#include <gtest/gtest.h>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

class PeerFailure : public PlanTest {
 protected:
  void SetUp() override {
    HarnessOptions options;
    options.team.trace = true;
    load(rescue_roster(), kFightFire, options);
  }

  comm::InProcessTransport& transport() { return team().team().transport(); }

  /// Every other proxy's transport comes to believe `peer` is `status`.
  void report_everywhere(const RapId& peer, PeerStatus status) {
    for (const auto& proxy : team().team().proxies()) {
      if (proxy->id() != peer) {
        transport().report_peer_status(proxy->id(), peer, status);
      }
    }
  }

  /// `id`'s process dies: its proxy stops (it sends and hears nothing more), and every teammate
  /// believes it failed.
  void kill(const RapId& id) {
    team().proxy(id).stop();
    report_everywhere(id, PeerStatus::Failed);
  }

  /// `id`'s process starts again with nothing: a new proxy and a new scripted RAP.
  void restart(const RapId& id) {
    auto& proxies = team().team().proxies();
    auto it = std::find_if(proxies.begin(), proxies.end(),
                           [&](const auto& proxy) { return proxy->id() == id; });
    ASSERT_NE(it, proxies.end());
    proxy::ProxyConfig config;
    config.id = id;
    // The team context outlives the team's proxies: a non-owning pointer to it is enough here.
    config.team = std::shared_ptr<const state::TeamContext>(
        std::shared_ptr<const state::TeamContext>{}, &team().team().context());
    *it = std::make_unique<proxy::Proxy>(
        std::move(config), proxy::ProxyServices{team().team().executor(), transport(), null_log_},
        std::make_unique<ScriptedRap>());
    (*it)->start();
    report_everywhere(id, PeerStatus::Back);
  }

  /// Messages of `type` to `to` in the trace from position `from` on.
  std::size_t messages_to(const RapId& to, MessageType type, std::size_t from = 0) {
    const auto& trace = transport().trace();
    return static_cast<std::size_t>(
        std::count_if(trace.begin() + static_cast<std::ptrdiff_t>(from), trace.end(),
                      [&](const comm::TraceEntry& e) { return e.to == to && e.type == type; }));
  }

  const RoleRef primary_b3{"Fight Fire[location=b3]", "Primary"};

 private:
  NullLogSink null_log_;
};

TEST_F(PeerFailure, AFailedProxysRoleIsReallocatedByTheRemainingMember) {
  sense("brigade-1", fire("b3"));
  settle();
  ASSERT_EQ(holder("brigade-2", "Fight Fire", at("b3"), "Primary"), "brigade-1");
  kill("brigade-1");
  settle();
  // brigade-2 is the first member left; its RAP, the most capable one left, takes the role.
  EXPECT_EQ(holder("brigade-2", "Fight Fire", at("b3"), "Primary"), "brigade-2");
  EXPECT_EQ(holder("brigade-3", "Fight Fire", at("b3"), "Primary"), "brigade-2");
  EXPECT_EQ(holder("chief", "Fight Fire", at("b3"), "Primary"), "brigade-2");
  EXPECT_EQ(team().holders("Fight Fire", at("b3"), "Primary"),
            (std::vector<RapId>{"brigade-1", "brigade-2"}))
      << "brigade-1's dead proxy still believes it; nobody alive holds it twice";
  EXPECT_EQ(team().proxy("chief").peers_believed_failed(), std::vector<RapId>{"brigade-1"});
}

TEST_F(PeerFailure, AFailedProxysRapIsNotOfferedRolesWhileFailed) {
  kill("brigade-1");
  settle();
  const std::size_t mark = transport().trace().size();
  sense("observer", fire("b3"));
  settle();
  // brigade-1 is the most capable: without the failure it would have been passed the role.
  EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-2");
  EXPECT_EQ(messages_to("brigade-1", MessageType::AllocationPass, mark), 0u);
  EXPECT_TRUE(rap("brigade-1").offers().empty());
}

TEST_F(PeerFailure, AFailedProxyIsDroppedFromTheJointCommitment) {
  sense("brigade-2", fire("b3"));
  settle();
  ASSERT_TRUE(plan("brigade-2", "Fight Fire", at("b3"))->members.contains("brigade-1"));
  kill("brigade-1");
  settle();
  EXPECT_FALSE(plan("brigade-2", "Fight Fire", at("b3"))->members.contains("brigade-1"));
  EXPECT_FALSE(plan("chief", "Fight Fire", at("b3"))->members.contains("brigade-1"));
  const std::size_t mark = transport().trace().size();
  sense("brigade-2", fire("b3", true));
  settle();
  EXPECT_EQ(plan("chief", "Fight Fire", at("b3"))->ended, Termination::Achieved);
  // Ending the commitment tells every member: the failed one is not one any more.
  EXPECT_EQ(messages_to("brigade-1", MessageType::PlanEnded, mark), 0u);
  EXPECT_GT(messages_to("chief", MessageType::PlanEnded, mark), 0u);
}

TEST_F(PeerFailure, ARoleAllocationRolePassedToAFailedProxyIsAllocatedAgain) {
  team().proxy("brigade-1").stop();  // dead, but nobody knows yet
  sense("observer", fire("b3"));
  settle();
  ASSERT_FALSE(holder("observer", "Fight Fire", at("b3"), "Primary"))
      << "the pass went to brigade-1's dead proxy";
  report_everywhere("brigade-1", PeerStatus::Failed);
  settle();
  // Only the observer knew where the role-allocation role went: it allocates the role again.
  EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-2");
  EXPECT_EQ(holder("brigade-3", "Fight Fire", at("b3"), "Primary"), "brigade-2");
}

TEST_F(PeerFailure, ARestartedProxyRejoinsAndLearnsItsPlansAndRoleHolders) {
  sense("brigade-1", fire("b3"));
  settle();
  kill("brigade-1");
  settle();
  ASSERT_EQ(holder("brigade-2", "Fight Fire", at("b3"), "Primary"), "brigade-2");
  const std::size_t mark = transport().trace().size();
  restart("brigade-1");
  settle();
  const state::PlanInstance* known = plan("brigade-1", "Fight Fire", at("b3"));
  ASSERT_NE(known, nullptr) << "the restarted proxy was not told its plan";
  EXPECT_TRUE(known->active());
  EXPECT_TRUE(known->member);
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b3"), "Primary"), "brigade-2");
  EXPECT_TRUE(plan("brigade-2", "Fight Fire", at("b3"))->members.contains("brigade-1"));
  EXPECT_TRUE(team().proxy("chief").peers_believed_failed().empty());
  // One member (the plan's repairer, brigade-2) tells it: the plan, then its one filled role.
  EXPECT_EQ(messages_to("brigade-1", MessageType::PlanEstablished, mark), 1u);
  EXPECT_EQ(messages_to("brigade-1", MessageType::RoleAccepted, mark), 1u);
  // The team knows the plan ended when it does, brigade-1 included.
  sense("brigade-2", fire("b3", true));
  settle();
  EXPECT_EQ(plan("brigade-1", "Fight Fire", at("b3"))->ended, Termination::Achieved);
}

TEST_F(PeerFailure, ARapWhoseProxyIsBackIsOfferedRolesAgain) {
  kill("brigade-1");
  settle();
  restart("brigade-1");
  settle();
  sense("observer", fire("b5"));
  settle();
  EXPECT_EQ(holder("observer", "Fight Fire", at("b5"), "Primary"), "brigade-1");
}

TEST_F(PeerFailure, AProxyThatWasAwayKeepsItsRoleOverTheLaterReplacement) {
  sense("brigade-1", fire("b3"));
  settle();
  // Cut off, not dead: brigade-1's proxy keeps running and keeps believing it holds the role.
  transport().partition({"brigade-1"});
  report_everywhere("brigade-1", PeerStatus::Failed);
  settle();
  ASSERT_EQ(holder("chief", "Fight Fire", at("b3"), "Primary"), "brigade-2");
  transport().heal();
  report_everywhere("brigade-1", PeerStatus::Back);
  settle();
  // STEAM's one holder per role: the earlier claim keeps it (resolve_conflict), so the RAP that
  // held the role all along keeps it and the replacement gives it back.
  EXPECT_EQ(team().holders("Fight Fire", at("b3"), "Primary"), std::vector<RapId>{"brigade-1"});
  // The observer can do no role of the plan and was not told of it (docs/communication.md).
  for (const char* proxy : {"brigade-1", "brigade-2", "brigade-3", "chief"}) {
    EXPECT_EQ(holder(proxy, "Fight Fire", at("b3"), "Primary"), "brigade-1") << proxy;
  }
  ASSERT_FALSE(rap("brigade-2").revocations().empty());
  EXPECT_EQ(rap("brigade-2").revocations().back().reason, RevokeReason::Reassigned);
}

TEST_F(PeerFailure, AProxyThatLeavesHandsItsRolesToTheTeam) {
  sense("brigade-1", fire("b3"));
  settle();
  team().proxy("brigade-1").leave();
  settle();
  team().proxy("brigade-1").stop();
  EXPECT_TRUE(team().proxy("brigade-1").roles_held().empty());
  EXPECT_EQ(holder("brigade-3", "Fight Fire", at("b3"), "Primary"), "brigade-2");
  EXPECT_EQ(team().holders("Fight Fire", at("b3"), "Primary"), std::vector<RapId>{"brigade-2"});
  // Its teammates know its RAP is gone: the next fire is not offered to it.
  sense("observer", fire("b5"));
  settle();
  EXPECT_EQ(holder("observer", "Fight Fire", at("b5"), "Primary"), "brigade-3");
}

TEST_F(PeerFailure, WithoutAFailureNothingChanges) {
  // The failure detector is silent: the same messages as before peer failures existed.
  sense("brigade-1", fire("b3"));
  settle();
  for (const auto& proxy : team().team().proxies()) {
    EXPECT_TRUE(proxy->peers_believed_failed().empty()) << proxy->id();
  }
  transport().report_peer_status("chief", "brigade-2", PeerStatus::Back);  // never failed
  const std::size_t before = transport().trace().size();
  settle();
  EXPECT_EQ(transport().trace().size(), before);
}

}  // namespace
}  // namespace rapteam::testing
