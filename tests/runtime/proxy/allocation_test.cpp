// Algorithm 3: role-allocation roles, maxAsked, select, escalation to the allocation expert, and
// reallocation when a RAP fails.
#include <algorithm>

#include <gtest/gtest.h>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

class Allocation : public PlanTest {
 protected:
  /// Every brigade gets a fire of its own first, so that none is free for the next one.
  void keep_every_brigade_busy() {
    sense("brigade-1", fire("b1"));
    sense("brigade-2", fire("b2"));
    sense("brigade-3", fire("b3"));
    settle();
    for (const char* brigade : {"brigade-1", "brigade-2", "brigade-3"}) {
      ASSERT_EQ(team().proxy(brigade).roles_held().size(), 1u) << brigade;
    }
  }

  /// Allocation passes at a level, as (from, to) pairs, from the message trace.
  std::vector<std::string> passes(std::uint32_t level) {
    std::vector<std::string> out;
    for (const auto& entry : team().team().transport().trace()) {
      if (entry.type == MessageType::AllocationPass &&
          entry.subject.ends_with(" level " + std::to_string(level))) {
        out.push_back(entry.from + "->" + entry.to);
      }
    }
    return out;
  }

  HarnessOptions traced() {
    HarnessOptions options;
    options.team.trace = true;
    return options;
  }
};

TEST_F(Allocation, MostCapableFirst) {
  load(rescue_roster(), kFightFire, traced());
  sense("observer", fire("b4"));
  sense("observer", fire("b5"));
  sense("observer", fire("b6"));
  settle();
  EXPECT_EQ(holder("observer", "Fight Fire", at("b4"), "Primary"), "brigade-1");
  EXPECT_EQ(holder("observer", "Fight Fire", at("b5"), "Primary"), "brigade-2");
  EXPECT_EQ(holder("observer", "Fight Fire", at("b6"), "Primary"), "brigade-3");
  // Each role travelled once: the observer knew whom it had already given one to.
  EXPECT_EQ(passes(1), (std::vector<std::string>{"observer->brigade-1", "observer->brigade-2",
                                                 "observer->brigade-3"}));
}

TEST_F(Allocation, MaxAskedZeroEscalatesToTheChiefWithoutOfferingPeers) {
  load(rescue_roster("0%"), kFightFire, traced());
  sense("brigade-1", fire("b1"));
  settle();
  sense("brigade-1", fire("b9"));  // brigade-1 is busy: it says no and gives up at once
  settle();
  EXPECT_TRUE(passes(1).empty());
  EXPECT_EQ(passes(2), std::vector<std::string>{"brigade-1->chief"});
  // The chief's proxy, acting for him, gave it to the most capable free brigade.
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b9"), "Primary"), "brigade-2");
  EXPECT_EQ(team().proxy("chief").counters().allocation_roles_taken, 1u);
  EXPECT_EQ(team().proxy("chief").counters().allocations_performed, 1u);
}

TEST_F(Allocation, MaxAskedHundredPercentAsksEveryCapableRapOnceThenEscalates) {
  load(rescue_roster("100%"), kFightFire, traced());
  keep_every_brigade_busy();
  sense("observer", fire("b9"));
  settle();
  // The observer cannot fight fires: it counts as asked but not as a capable RAP asked.
  EXPECT_EQ(passes(1), (std::vector<std::string>{"observer->brigade-1", "brigade-1->brigade-2",
                                                 "brigade-2->brigade-3"}));
  EXPECT_EQ(passes(2), std::vector<std::string>{"brigade-3->chief"});
  // Nobody is free: the chief holds the role.
  const auto tasks = team().proxy("chief").tasks();
  ASSERT_EQ(tasks.size(), 1u);
  EXPECT_EQ(tasks.front().stage, proxy::TaskStage::Performing);
  EXPECT_FALSE(holder("observer", "Fight Fire", at("b9"), "Primary"));
}

TEST_F(Allocation, TheChiefHoldsARoleUntilABrigadeIsFree) {
  load(rescue_roster("100%"), kFightFire, traced());
  keep_every_brigade_busy();
  sense("observer", fire("b9"));
  settle();
  ASSERT_FALSE(holder("observer", "Fight Fire", at("b9"), "Primary"));
  sense("brigade-2", fire("b2", true));  // brigade-2's fire is out: it is free again
  advance(seconds(5));
  EXPECT_EQ(holder("observer", "Fight Fire", at("b9"), "Primary"), "brigade-2");
  EXPECT_TRUE(team().proxy("chief").tasks().empty());
}

TEST_F(Allocation, MaxAskedInfiniteNeverEscalatesAndKeepsCirculating) {
  load(rescue_roster("infinite"), kFightFire, traced());
  keep_every_brigade_busy();
  sense("observer", fire("b9"));
  advance(seconds(10));
  EXPECT_TRUE(passes(2).empty());
  const auto level1 = passes(1);
  for (const char* brigade : {"brigade-1", "brigade-2", "brigade-3"}) {
    const auto received = std::count_if(level1.begin(), level1.end(), [&](const std::string& p) {
      return p.ends_with(std::string("->") + brigade);
    });
    EXPECT_GE(received, 2) << brigade << " should have been offered the role again and again";
  }
  EXPECT_EQ(team().proxy("chief").counters().allocation_roles_taken, 0u);
  for (const auto& proxy : team().team().proxies()) {
    EXPECT_EQ(proxy->counters().escalations, 0u) << proxy->id();
  }
}

TEST_F(Allocation, EscalationStopsAtMaxMetaLevel) {
  // MaxMetaLevel 1: a role-allocation role may not escalate to r'' (level 2), so with maxAsked
  // 0% it never reaches the chief; the proxy keeps it at level 1 until something changes.
  load(rescue_roster("0%\" MaxMetaLevel=\"1"), kFightFire, traced());
  sense("brigade-1", fire("b1"));
  settle();
  sense("brigade-1", fire("b9"));  // brigade-1 is busy: it says no and cannot escalate
  advance(seconds(5));
  EXPECT_TRUE(passes(2).empty());
  EXPECT_FALSE(holder("brigade-1", "Fight Fire", at("b9"), "Primary"));
  EXPECT_EQ(team().proxy("chief").counters().allocation_roles_taken, 0u);
  for (const auto& proxy : team().team().proxies()) {
    EXPECT_EQ(proxy->counters().escalations, 0u) << proxy->id();
  }
  const auto tasks = team().proxy("brigade-1").tasks();
  ASSERT_EQ(tasks.size(), 1u);
  EXPECT_EQ(tasks.front().role, (RoleRef{"Fight Fire[location=b9]", "Primary"}));
  EXPECT_EQ(tasks.front().level, 1u);
  EXPECT_EQ(tasks.front().stage, proxy::TaskStage::Waiting);
  EXPECT_EQ(tasks.front().round, 0u) << "nothing changed: no new round";
  // brigade-1's first fire is out: its load fell, so the held role goes round again.
  sense("brigade-1", fire("b1", true));
  advance(seconds(2));
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b9"), "Primary"), "brigade-1");
}

TEST_F(Allocation, EscalationGoesUpToMaxMetaLevel) {
  // The same with the default MaxMetaLevel 2: it escalates once, to the chief.
  load(rescue_roster("0%"), kFightFire, traced());
  sense("brigade-1", fire("b1"));
  settle();
  sense("brigade-1", fire("b9"));
  settle();
  EXPECT_EQ(passes(2), std::vector<std::string>{"brigade-1->chief"});
  EXPECT_EQ(team().proxy("brigade-1").counters().escalations, 1u);
  EXPECT_TRUE(team().proxy("brigade-1").tasks().empty());
}

TEST_F(Allocation, APersonChiefAssignsHoldsAndDrops) {
  load(rescue_roster("0%", "autonomous\" Perform=\"ask"), kFightFire, traced());
  sense("brigade-1", fire("b1"));
  settle();
  sense("brigade-1", fire("b8"));
  sense("brigade-1", fire("b9"));
  settle();
  // The chief was told he has two allocation roles; until he acts, he holds them.
  const auto tasks = rap("chief").holding(RoleKind::Allocation);
  ASSERT_EQ(tasks.size(), 2u);
  EXPECT_FALSE(holder("brigade-1", "Fight Fire", at("b8"), "Primary"));
  rap("chief").assign({"Fight Fire[location=b8]", "Primary"}, "brigade-3");
  rap("chief").drop({"Fight Fire[location=b9]", "Primary"});
  advance(std::chrono::milliseconds(500));
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b8"), "Primary"), "brigade-3");
  EXPECT_FALSE(holder("brigade-1", "Fight Fire", at("b9"), "Primary"));
  EXPECT_TRUE(rap("chief").holding(RoleKind::Allocation).empty());
  EXPECT_EQ(team().proxy("chief").counters().allocations_performed, 1u);
  // The dropped role went back to the team after the recirculation delay (1 s), and the one
  // free brigade took it.
  advance(std::chrono::seconds(1));
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b9"), "Primary"), "brigade-2");
  EXPECT_TRUE(team().proxy("chief").tasks().empty());
}

TEST_F(Allocation, AnExpertMayAssignABusyBrigadeWhoseOldRoleIsReallocated) {
  load(rescue_roster("0%", "autonomous\" Perform=\"ask"), kFightFire, traced());
  sense("brigade-1", fire("b1"));
  sense("brigade-2", fire("b2"));
  settle();
  sense("brigade-1", fire("b9"));
  settle();
  rap("chief").assign({"Fight Fire[location=b9]", "Primary"}, "brigade-1");
  settle();
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b9"), "Primary"), "brigade-1");
  // The abandoned fire goes back to allocation and finds brigade-3, the only free one... after
  // maxAsked 0% sends it to the chief again.
  EXPECT_EQ(rap("chief").holding(RoleKind::Allocation).size(), 1u);
  EXPECT_EQ(rap("chief").holding(RoleKind::Allocation)[0].role,
            (RoleRef{"Fight Fire[location=b1]", "Primary"}));
}

TEST_F(Allocation, AFailedRapsRoleIsReallocated) {
  load(rescue_roster(), kFightFire, traced());
  sense("brigade-1", fire("b3"));
  settle();
  ASSERT_EQ(holder("brigade-1", "Fight Fire", at("b3"), "Primary"), "brigade-1");
  rap("brigade-1").fail("engine fire");
  settle();
  EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b3"), "Primary"), "brigade-2");
  EXPECT_EQ(holder("brigade-3", "Fight Fire", at("b3"), "Primary"), "brigade-2");
  EXPECT_TRUE(team().proxy("brigade-1").roles_held().empty());
  EXPECT_EQ(passes(1), std::vector<std::string>{"brigade-1->brigade-2"});
}

TEST_F(Allocation, ARapThatGivesItsRoleUpLaterHasItReallocated) {
  load(rescue_roster(), kFightFire);
  sense("brigade-2", fire("b3"));
  settle();
  rap("brigade-2").give_up({"Fight Fire[location=b3]", "Primary"}, "tank empty");
  settle();
  // It does not come back to brigade-2, which just said no.
  EXPECT_EQ(holder("brigade-2", "Fight Fire", at("b3"), "Primary"), "brigade-1");
}

TEST_F(Allocation, AFailedRapIsNotChosenAgain) {
  load(rescue_roster(), kFightFire);
  rap("brigade-1").fail("offline");
  settle();
  sense("observer", fire("b3"));
  settle();
  EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-2");
}

}  // namespace
}  // namespace rapteam::testing
