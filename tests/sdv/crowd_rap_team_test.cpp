// The crowd RAP in a team: proxies on the deterministic in-process transport with a simulated
// clock (rapteam/testing.hpp). A plan's decision role goes to the crowd, the crowd votes, its
// consensus ends the decision plan and starts the plan that acts on it; scores survive a restart.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/sdv/store.hpp>
#include <rapteam/sdv_adapter/crowd_rap.hpp>
#include <rapteam/sdv_adapter/roster_options.hpp>
#include <rapteam/testing.hpp>

#include "decision_role.hpp"
#include "temp_store.hpp"

namespace rapteam::testing {
namespace {

using sdv_adapter::CrowdRap;
using sdv_adapter::VoteReceipt;
using sdv_adapter::VoteStatus;

// The crowd decides where the walker goes: a 100 x 100 image, two doors, 30 s to vote, the peak
// cut so that both clusters of votes below are regions.
std::string roster(const std::string& more = "") {
  return R"(<Roster>
  <Team Name="Tele-Actor Team"/>
  <Rap Id="crowd" Kind="person" Adapter="sdv.crowd">
    <Member Team="Tele-Actor Team"/>
    <Capability Name="DecideDirection" Value="1"/>
    <Parameter Name="width" Value="100"/>
    <Parameter Name="height" Value="100"/>
    <Parameter Name="grid" Value="20"/>
    <Parameter Name="sigma" Value="4"/>
    <Parameter Name="cut" Value="peak"/>
    <Parameter Name="period" Value="30"/>
    <Parameter Name="retries" Value="0"/>
    <Parameter Name="choice-field" Value="direction"/>
    <Parameter Name="candidates" Value="left@20,20 right@80,80"/>
  </Rap>
  <Rap Id="walker" Kind="person" Adapter="scripted">
    <Member Team="Tele-Actor Team"/>
    <Capability Name="Walk" Value="1"/>
  </Rap>
)" + more +
         "</Roster>";
}

// The local director (seed 001: the person who puts the questions to the audience) can decide
// too, less well than the crowd: the team's fallback when nobody votes.
const std::string kDirector = R"(<Rap Id="director" Kind="person" Adapter="scripted">
    <Member Team="Tele-Actor Team"/>
    <Capability Name="DecideDirection" Value="0.5"/>
  </Rap>
)";

const std::string kPlans = R"(<TeamPlans>
  <TeamPlanTemplate Name="Decide Direction">
    <Team><Id Name="Tele-Actor Team"/></Team>
    <Precondition Class="Step"><Key Name="step" Type="Input"/><Key Name="decided" Value="false"/></Precondition>
    <Postcondition Type="achieved" Class="Consensus"><Key Name="decided" Value="true"/></Postcondition>
    <Role Name="DecideDirection"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="Walk">
    <Team><Id Name="Tele-Actor Team"/></Team>
    <Precondition Class="Consensus">
      <Key Name="step" Type="Input"/>
      <Key Name="direction" Type="Input"/>
      <Key Name="decided" Value="true"/>
    </Precondition>
    <Postcondition Type="achieved"><Key Name="arrived" Value="true"/></Postcondition>
    <Role Name="Walk"/>
  </TeamPlanTemplate>
</TeamPlans>)";

Belief step(int n) {
  return Belief("Step", "step-" + std::to_string(n)).set("step", n).set("decided", false);
}

class SdvCrowdInATeam : public PlanTest {
 protected:
  /// Loads the team; the crowd RAP gets the adapter (with `store`, if given).
  void load_team(std::shared_ptr<sdv::SdvStore> store = nullptr, const std::string& more = "") {
    crowd_ = nullptr;
    HarnessOptions options;
    options.adapters = [this, store](const top::RapSpec& spec) -> std::unique_ptr<RapAdapter> {
      if (spec.adapter != sdv_adapter::kCrowdAdapter) {
        return nullptr;
      }
      sdv_adapter::CrowdRapOptions o = sdv_adapter::crowd_rap_options(spec);
      o.store = store;
      auto rap = std::make_unique<CrowdRap>(std::move(o));
      crowd_ = rap.get();
      return rap;
    };
    load(roster(more), kPlans, std::move(options));
  }
  CrowdRap& crowd() { return *crowd_; }

  /// `voter` votes `after` seconds into the open period; the receipt lands in receipts_.
  void vote(double after, std::string voter, sdv::Point at) {
    ASSERT_NE(crowd().open_period(), nullptr) << "no period open";
    const sdv_adapter::OpenPeriod& period = *crowd().open_period();
    team().team().executor().schedule_at(
        period.opens_at + seconds(after),
        [this, id = period.id, voter, at] { receipts_.push_back(crowd().vote(id, voter, at)); });
  }
  /// Runs until the open period is over (and a little more for the messages).
  void finish_period() {
    ASSERT_NE(crowd().open_period(), nullptr);
    const TimePoint end = crowd().open_period()->closes_at;
    advance(end - team().now() + seconds(1));
  }

  std::vector<VoteReceipt> receipts_;

 private:
  CrowdRap* crowd_ = nullptr;
};

TEST_F(SdvCrowdInATeam, TheDecisionRoleOpensAVotingPeriodOnTheCrowd) {
  load_team();
  sense("walker", step(1));
  advance(seconds(1));
  EXPECT_EQ(holder("walker", "Decide Direction", binding("step", 1), "DecideDirection"), "crowd");
  ASSERT_NE(crowd().open_period(), nullptr);
  const auto& period = *crowd().open_period();
  EXPECT_EQ(period.closes_at - period.opens_at, seconds(30));
  EXPECT_EQ(period.role.plan_template, "Decide Direction");
  EXPECT_EQ(period.grid.width, 100.0);
}

TEST_F(SdvCrowdInATeam, TheMajorityDecidesWhereTheWalkerGoes) {
  load_team();
  sense("walker", step(1));
  advance(seconds(1));
  vote(1, "ann", {80, 80});
  vote(2, "bob", {81, 79});
  vote(3, "cy", {79, 82});
  vote(4, "dee", {20, 20});
  vote(5, "eve", {21, 19});
  vote(30, "fay", {20, 21});  // late
  vote(30, "gus", {19, 20});  // late: counted, these would have tied the vote
  finish_period();
  ASSERT_EQ(receipts_.size(), 7u);
  EXPECT_EQ(receipts_[4].status, VoteStatus::counted);
  EXPECT_EQ(receipts_[5].status, VoteStatus::late);
  EXPECT_EQ(receipts_[6].status, VoteStatus::late);
  settle();

  // The consensus is on the crowd's blackboard, about the decision plan's instance.
  const auto* record =
      team().proxy("crowd").belief("Consensus", "Decide Direction[step=1]/DecideDirection");
  ASSERT_NE(record, nullptr);
  EXPECT_EQ(*record->belief.get("direction"), Value(std::string("right")));
  EXPECT_EQ(*record->belief.get("votes"), Value(std::int64_t{3}));
  // It ended the decision plan (its postcondition) ...
  EXPECT_TRUE(team().active_plans("Decide Direction").empty());
  // ... and started the plan that acts on it, for the direction the crowd chose.
  Binding walk{Field{"direction", Value(std::string("right"))},
               Field{"step", Value(std::int64_t{1})}};
  EXPECT_EQ(holder("walker", "Walk", walk, "Walk"), "walker");
  ASSERT_EQ(rap("walker").told().size(), 1u);
  EXPECT_EQ(rap("walker").told()[0].role.role.plan, "Walk[direction=right,step=1]");
  EXPECT_EQ(crowd().open_period(), nullptr);
}

TEST_F(SdvCrowdInATeam, EachStepIsDecidedInItsOwnPeriod) {
  load_team();
  sense("walker", step(1));
  advance(seconds(1));
  vote(1, "ann", {20, 20});
  finish_period();
  settle();
  rap("walker").observe(
      Belief("Arrived", "a1").set("step", 1).set("direction", "left").set("arrived", true));
  rap("walker").observe(step(2));
  advance(seconds(1));
  ASSERT_NE(crowd().open_period(), nullptr);
  EXPECT_EQ(crowd().open_period()->id, 2u);
  vote(1, "ann", {80, 80});
  finish_period();
  settle();
  EXPECT_TRUE(team().active_plans("Walk").size() == 1u) << "step 1's walk ended on arrival";
  EXPECT_EQ(holder("walker", "Walk",
                   Binding{Field{"direction", Value(std::string("right"))},
                           Field{"step", Value(std::int64_t{2})}},
                   "Walk"),
            "walker");
  EXPECT_EQ(crowd().leadership().images(), 2u);
}

TEST_F(SdvCrowdInATeam, ScoresSurviveARestart) {
  const auto file = sdv_test::temp_store("crowd_team_restart");
  double ann_after_one = 0.0;
  {
    load_team(std::make_shared<sdv::SdvStore>(file));
    sense("walker", step(1));
    advance(seconds(1));
    vote(3, "ann", {20, 20});   // term (30 - 3) / 30 = 0.9
    vote(15, "bob", {21, 20});  // term 0.5
    vote(6, "cy", {80, 80});    // outside the majority: 0
    finish_period();
    settle();
    ann_after_one = crowd().leadership().score("ann").low_pass;
    EXPECT_NEAR(ann_after_one, 0.1 * 0.9, 1e-9);
  }
  // A new team, new proxies, a new adapter on the same file: the scores are where they were.
  load_team(std::make_shared<sdv::SdvStore>(file));
  EXPECT_EQ(crowd().leadership().images(), 1u);
  EXPECT_NEAR(crowd().leadership().score("ann").low_pass, ann_after_one, 1e-12);
  EXPECT_NEAR(crowd().leadership().score("bob").low_pass, 0.1 * 0.5, 1e-9);
  EXPECT_NEAR(crowd().leadership().score("ann").moving_average, 0.9 / 10, 1e-9);
  EXPECT_EQ(crowd().leadership().score("cy").images_voted, 1u);

  // The next image goes on from them: L2 = 0.9 L1 + 0.1 term.
  sense("walker", step(1));
  advance(seconds(1));
  vote(6, "ann", {80, 80});  // term 0.8, now in the majority
  vote(9, "cy", {81, 80});   // term 0.7
  finish_period();
  EXPECT_EQ(crowd().leadership().images(), 2u);
  EXPECT_NEAR(crowd().leadership().score("ann").low_pass, 0.9 * 0.09 + 0.1 * 0.8, 1e-9);
  EXPECT_NEAR(crowd().leadership().score("bob").low_pass, 0.9 * 0.05, 1e-9) << "sat it out";
  EXPECT_NEAR(crowd().leadership().score("cy").low_pass, 0.1 * 0.7, 1e-9);
  EXPECT_NEAR(crowd().leadership().score("ann").moving_average, (0.9 + 0.8) / 10, 1e-9);
  sdv_test::remove_store(file);
}

TEST_F(SdvCrowdInATeam, NobodyVotingGivesTheRoleBackAndTheTeamAsksAgain) {
  load_team();  // retries = 0
  sense("walker", step(1));
  advance(seconds(1));
  const TimePoint first_close = crowd().open_period()->closes_at;
  finish_period();
  const auto* record =
      team().proxy("crowd").belief("Consensus", "Decide Direction[step=1]/DecideDirection");
  ASSERT_NE(record, nullptr);
  EXPECT_EQ(*record->belief.get("decided"), Value(false));
  EXPECT_EQ(*record->belief.get("outcome"), Value(std::string("no-votes")));
  EXPECT_TRUE(team().active_plans("Walk").empty()) << "nobody walks without a decision";
  EXPECT_FALSE(team().active_plans("Decide Direction").empty());
  // The crowd gave the role up. It is the only RAP that can decide, so role allocation (seed 003,
  // Algorithm 3: nobody left to ask, wait and retry) gives it straight back after the team's
  // recirculation delay, and the question is put to the audience again.
  ASSERT_NE(crowd().open_period(), nullptr);
  EXPECT_EQ(crowd().open_period()->id, 2u);
  EXPECT_EQ(crowd().open_period()->attempt, 1) << "a new assignment, not the adapter's retry";
  EXPECT_GT(crowd().open_period()->opens_at, first_close);
  EXPECT_LE(crowd().open_period()->opens_at, first_close + seconds(2));
  vote(1, "ann", {20, 20});
  finish_period();
  settle();
  EXPECT_EQ(*team()
                 .proxy("crowd")
                 .belief("Consensus", "Decide Direction[step=1]/DecideDirection")
                 ->belief.get("decided"),
            Value(true));
  EXPECT_EQ(team().active_plans("Walk").size(), 1u);
}

TEST_F(SdvCrowdInATeam, NobodyVotingHandsTheDecisionToAnotherRapThatCanDecide) {
  load_team(nullptr, kDirector);
  sense("walker", step(1));
  advance(seconds(1));
  EXPECT_EQ(holder("walker", "Decide Direction", binding("step", 1), "DecideDirection"), "crowd")
      << "the crowd is the more capable";
  finish_period();
  settle();
  EXPECT_EQ(holder("walker", "Decide Direction", binding("step", 1), "DecideDirection"),
            "director");
  EXPECT_EQ(crowd().open_period(), nullptr);
  ASSERT_EQ(rap("director").told().size(), 1u);
  EXPECT_EQ(rap("director").told()[0].role.capability, "DecideDirection");
}

}  // namespace
}  // namespace rapteam::testing
