// The crowd RAP adapter call by call, against a recording RapContext on a simulated clock: the
// voting period, which votes count, the answer it posts, retries, revocation, the queue, bad votes.
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/sdv/store.hpp>
#include <rapteam/sdv_adapter/crowd_rap.hpp>
#include <rapteam/testing/recording_context.hpp>

#include "decision_role.hpp"
#include "temp_store.hpp"

namespace rapteam::sdv_adapter {
namespace {

using rapteam::testing::RecordingContext;
using sdv::Point;
using sdv_test::decision_role;

// A 100 x 100 image on a 20 x 20 grid (5-unit cells), sigma 4, the peak cut (seed 001) so that
// every cluster whose peak reaches a tenth of the highest is a region: easy to check by hand.
CrowdRapOptions small_crowd(std::shared_ptr<sdv::SdvStore> store = nullptr) {
  CrowdRapOptions o;
  o.crowd = "visitors";
  o.analysis.session.grid = sdv::ImageGrid{100, 100, 20, 20, 1};
  o.analysis.session.covariance = sdv::Covariance::isotropic(4);
  o.analysis.session.consensus.cut = sdv::Cut::peak;
  DecisionSpec d;
  d.capability = "DecideDirection";
  d.period = seconds(30);
  d.retries = 1;
  d.candidates = fixed_candidates({{"left", {20, 20}, {}}, {"right", {80, 80}, {}}});
  d.beliefs.choice_field = "direction";
  o.decisions.push_back(std::move(d));
  o.store = std::move(store);
  return o;
}

struct Recorder final : CrowdListener {
  void period_opened(CrowdRap&, const OpenPeriod& p) override { opened.push_back(p); }
  void period_closed(CrowdRap&, const Decision& d) override { closed.push_back(d); }
  void period_abandoned(CrowdRap&, const OpenPeriod& p) override { abandoned.push_back(p); }
  std::vector<OpenPeriod> opened;
  std::vector<Decision> closed;
  std::vector<OpenPeriod> abandoned;
};

class SdvCrowdRap : public ::testing::Test {
 protected:
  void make(CrowdRapOptions options) {
    rap = std::make_unique<CrowdRap>(std::move(options));
    rap->attach(context);
    rap->listen(recorder);
  }
  /// Runs the clock to `at` seconds.
  void run_until(double at) { context.clock().run_until(TimePoint{} + seconds(at)); }
  /// `voter` votes at `at` seconds in the open period (or the one given).
  void vote_at(double at, std::string voter, Point where, PeriodId period = 1) {
    context.clock().schedule_at(TimePoint{} + seconds(at),
                                [=, this] { by_voter[voter] = rap->vote(period, voter, where); });
  }
  const Value* field(const Belief& b, const char* name) { return b.get(name); }

  RecordingContext context{"crowd"};
  Recorder recorder;
  std::unique_ptr<CrowdRap> rap;
  std::vector<VoteReceipt> receipts;
  std::map<std::string, VoteReceipt> by_voter;
};

TEST_F(SdvCrowdRap, ADecisionRoleOpensAPeriodOfTheSetLength) {
  make(small_crowd());
  run_until(5);
  rap->assigned(decision_role("DecideDirection"));
  ASSERT_NE(rap->open_period(), nullptr);
  EXPECT_EQ(rap->open_period()->id, 1u);
  EXPECT_EQ(rap->open_period()->opens_at, TimePoint{} + seconds(5));
  EXPECT_EQ(rap->open_period()->closes_at, TimePoint{} + seconds(35));
  ASSERT_EQ(recorder.opened.size(), 1u);
  EXPECT_EQ(recorder.opened[0].role.capability, "DecideDirection");
  EXPECT_TRUE(rap->live() != nullptr);
  run_until(34.9);
  EXPECT_NE(rap->open_period(), nullptr) << "still voting before the deadline";
  run_until(35);
  EXPECT_EQ(recorder.closed.size(), 1u);
  // Nobody voted, so the same role is asked again in a new period (retries = 1).
  ASSERT_NE(rap->open_period(), nullptr);
  EXPECT_EQ(rap->open_period()->id, 2u);
  EXPECT_EQ(rap->open_period()->attempt, 2);
}

TEST_F(SdvCrowdRap, VotesDuringThePeriodCountAndLateOnesDoNot) {
  make(small_crowd());
  rap->assigned(decision_role("DecideDirection"));  // opens at 0, closes at 30
  vote_at(1, "ann", {20, 20});
  vote_at(2, "bob", {22, 21});
  vote_at(29.999999, "cy", {18, 19});  // the last microsecond still counts
  vote_at(3, "dee", {80, 80});
  vote_at(4, "eve", {81, 79});
  // Were these counted, the right-hand cluster (4 votes) would beat the left (3).
  vote_at(30, "fay", {80, 81});  // at the deadline: late, even though the close runs after it
  vote_at(30, "gus", {79, 80});
  run_until(31);
  vote_at(40, "hal", {80, 80});  // long after
  run_until(41);

  ASSERT_EQ(by_voter.size(), 8u);
  for (const char* voter : {"ann", "bob", "cy", "dee", "eve"}) {
    EXPECT_EQ(by_voter[voter].status, VoteStatus::counted) << voter;
  }
  EXPECT_NEAR(by_voter["cy"].t, 29.999999, 1e-9);
  for (const char* voter : {"fay", "gus", "hal"}) {
    EXPECT_EQ(by_voter[voter].status, VoteStatus::late) << voter << ": " << by_voter[voter].message;
    EXPECT_EQ(by_voter[voter].message, "voting period 1 is over");
  }
  ASSERT_EQ(recorder.closed.size(), 1u);
  const Decision& d = recorder.closed[0];
  EXPECT_EQ(d.voters(), 5u);
  ASSERT_TRUE(d.decided());
  EXPECT_EQ(d.majority->votes, 3);
}

TEST_F(SdvCrowdRap, TheAnswerIsTheMajorityRegionPostedAsABeliefThenDone) {
  make(small_crowd());
  const RoleInfo role = decision_role("DecideDirection", 7);
  rap->assigned(role);
  vote_at(1, "ann", {20, 20});
  vote_at(2, "bob", {22, 21});
  vote_at(3, "cy", {18, 19});
  vote_at(4, "dee", {80, 80});
  vote_at(5, "eve", {81, 79});
  run_until(30);

  // Two clusters, 3 votes against 2: the left one is the majority region, and the candidate
  // "left" at (20, 20) lies in it.
  ASSERT_EQ(context.observed.size(), 1u);
  const Belief& b = context.observed[0];
  EXPECT_EQ(b.cls(), "Consensus");
  EXPECT_EQ(b.id(), "Decide Direction[step=7]/DecideDirection");
  EXPECT_EQ(*b.get("step"), Value(std::int64_t{7})) << "about the role's plan instance";
  EXPECT_EQ(*b.get("decided"), Value(true));
  EXPECT_EQ(*b.get("outcome"), Value(std::string("majority")));
  EXPECT_EQ(*b.get("votes"), Value(std::int64_t{3}));
  EXPECT_EQ(*b.get("voters"), Value(std::int64_t{5}));
  EXPECT_EQ(*b.get("regions"), Value(std::int64_t{2}));
  EXPECT_EQ(*b.get("direction"), Value(std::string("left")));
  EXPECT_EQ(*b.get("choice_inside"), Value(true));
  // The region surrounds the three votes (cells of 5 units: the box is cell-aligned).
  const double x0 = std::get<double>(*b.get("x0"));
  const double x1 = std::get<double>(*b.get("x1"));
  const double y0 = std::get<double>(*b.get("y0"));
  const double y1 = std::get<double>(*b.get("y1"));
  EXPECT_LE(x0, 15.0);
  EXPECT_GE(x1, 25.0);
  EXPECT_LE(y0, 15.0);
  EXPECT_GE(y1, 25.0);
  EXPECT_LT(x1, 50.0) << "and not the right-hand cluster";
  const double x = std::get<double>(*b.get("x"));
  const double y = std::get<double>(*b.get("y"));
  EXPECT_NEAR(x, 20.0, 3.0);
  EXPECT_NEAR(y, 20.0, 3.0);
  ASSERT_EQ(context.finished.size(), 1u);
  EXPECT_EQ(context.finished[0], role.role);
  EXPECT_TRUE(context.gave_up.empty());
}

TEST_F(SdvCrowdRap, LeadershipScoresFollowFromThePeriod) {
  make(small_crowd());
  rap->assigned(decision_role("DecideDirection"));
  vote_at(1, "ann", {20, 20});   // early, in the majority
  vote_at(20, "bob", {21, 20});  // late, in the majority
  vote_at(21, "cy", {22, 22});   // in the majority
  vote_at(25, "dee", {80, 80});  // outside it
  run_until(30);
  const sdv::LeadershipBoard& board = rap->leadership();
  EXPECT_EQ(board.images(), 1u);
  // Low-pass (seed 000): L_1 = 0.9 * 0 + 0.1 * (T - t) / T with T = 30.
  EXPECT_NEAR(board.score("ann").low_pass, 0.1 * 29.0 / 30.0, 1e-9);
  EXPECT_NEAR(board.score("bob").low_pass, 0.1 * 10.0 / 30.0, 1e-9);
  EXPECT_NEAR(board.score("dee").low_pass, 0.0, 1e-12);
  // Moving average (seed 001, window 10): the one term over 10.
  EXPECT_NEAR(board.score("ann").moving_average, 29.0 / 30.0 / 10.0, 1e-9);
  EXPECT_EQ(board.ranking().front().first, "ann");
}

TEST_F(SdvCrowdRap, NoVotesPostsNoVotesAsksAgainThenGivesTheRoleUp) {
  make(small_crowd());  // retries = 1
  const RoleInfo role = decision_role("DecideDirection");
  rap->assigned(role);
  run_until(30);
  // First period: nobody voted. The team hears so, and the question is asked again at once.
  ASSERT_EQ(context.observed.size(), 1u);
  EXPECT_EQ(*context.observed[0].get("decided"), Value(false));
  EXPECT_EQ(*context.observed[0].get("outcome"), Value(std::string("no-votes")));
  EXPECT_EQ(context.observed[0].get("x"), nullptr) << "no region, so no position";
  EXPECT_EQ(context.observed[0].get("direction"), nullptr);
  ASSERT_NE(rap->open_period(), nullptr);
  EXPECT_EQ(rap->open_period()->attempt, 2);
  EXPECT_EQ(rap->open_period()->opens_at, TimePoint{} + seconds(30));
  EXPECT_TRUE(context.finished.empty());
  EXPECT_TRUE(context.gave_up.empty());

  run_until(60);
  // Second period: nobody again. Retries are used up: the role goes back to the team.
  ASSERT_EQ(context.observed.size(), 2u);
  EXPECT_EQ(*context.observed[1].get("attempt"), Value(std::int64_t{2}));
  EXPECT_EQ(rap->open_period(), nullptr);
  ASSERT_EQ(context.gave_up.size(), 1u);
  EXPECT_EQ(context.gave_up[0].role, role.role);
  EXPECT_EQ(context.gave_up[0].reason, "nobody voted in 2 voting periods");
  EXPECT_TRUE(context.finished.empty());
  EXPECT_EQ(recorder.closed.size(), 2u);
}

TEST_F(SdvCrowdRap, AVoteInTheRetryPeriodDecides) {
  make(small_crowd());
  rap->assigned(decision_role("DecideDirection"));
  vote_at(31, "ann", {80, 80}, 2);
  run_until(60);
  ASSERT_EQ(context.observed.size(), 2u);
  EXPECT_EQ(*context.observed[1].get("decided"), Value(true));
  EXPECT_EQ(*context.observed[1].get("direction"), Value(std::string("right")));
  EXPECT_EQ(context.finished.size(), 1u);
  EXPECT_TRUE(context.gave_up.empty());
}

TEST_F(SdvCrowdRap, MalformedVotesAreRefusedWithAReasonAndTheRestStillCount) {
  make(small_crowd());
  rap->assigned(decision_role("DecideDirection"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  context.clock().schedule_at(TimePoint{} + seconds(1), [&] {
    receipts.push_back(rap->vote(1, "ann", {nan, 10}));
    receipts.push_back(rap->vote(1, "ann", {10, inf}));
    receipts.push_back(rap->vote(1, "ann", {101, 10}));
    receipts.push_back(rap->vote(1, "ann", {-0.5, 10}));
    receipts.push_back(rap->vote(1, "", {10, 10}));
    receipts.push_back(rap->vote(1, std::string(kMaxVoterId + 1, 'x'), {10, 10}));
    receipts.push_back(rap->vote(1, "ann", {10, 10}, sdv::Covariance{-1, 0, 1}));
    receipts.push_back(rap->vote(1, "ann", {10, 10}, sdv::Covariance{1, 2, 1}));
    receipts.push_back(rap->vote(2, "ann", {10, 10}));  // a period that never opened
    receipts.push_back(rap->vote(0, "ann", {10, 10}));
    receipts.push_back(rap->vote(1, "ann", {100, 100}));  // the far corner is on the image
  });
  run_until(30);
  ASSERT_EQ(receipts.size(), 11u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(receipts[i].status, VoteStatus::invalid) << i;
    EXPECT_FALSE(receipts[i].message.empty()) << i;
  }
  EXPECT_NE(receipts[2].message.find("not on the"), std::string::npos) << receipts[2].message;
  EXPECT_EQ(receipts[4].message, "a vote needs a voter id");
  EXPECT_NE(receipts[6].message.find("sigma"), std::string::npos) << receipts[6].message;
  EXPECT_EQ(receipts[8].status, VoteStatus::not_open);
  EXPECT_EQ(receipts[9].status, VoteStatus::not_open);
  EXPECT_EQ(receipts[10].status, VoteStatus::counted);
  ASSERT_EQ(recorder.closed.size(), 1u);
  EXPECT_EQ(recorder.closed[0].voters(), 1u);
  EXPECT_EQ(recorder.closed[0].outcome.votels.size(), 1u) << "refused votes leave no votel";
}

TEST_F(SdvCrowdRap, AVoterMayMoveTheirVoteButNotWithoutEnd) {
  CrowdRapOptions options = small_crowd();
  options.max_votes_per_voter = 3;
  make(std::move(options));
  rap->assigned(decision_role("DecideDirection"));
  context.clock().schedule_at(TimePoint{} + seconds(1), [&] {
    for (int i = 0; i < 4; ++i) {
      receipts.push_back(rap->vote(1, "ann", {10.0 + i, 10}));
    }
  });
  run_until(30);
  ASSERT_EQ(receipts.size(), 4u);
  EXPECT_EQ(receipts[2].status, VoteStatus::counted);
  EXPECT_EQ(receipts[3].status, VoteStatus::invalid);
  ASSERT_EQ(recorder.closed.size(), 1u);
  EXPECT_EQ(recorder.closed[0].outcome.voters[0].at.x, 12.0) << "the last counted vote stands";
}

TEST_F(SdvCrowdRap, ARoleItCannotDecideIsGivenUpAtOnce) {
  make(small_crowd());
  rap->assigned(decision_role("Juggle"));
  EXPECT_EQ(rap->open_period(), nullptr);
  ASSERT_EQ(context.gave_up.size(), 1u);
  EXPECT_EQ(context.gave_up[0].reason, "crowd 'visitors' decides DecideDirection, not 'Juggle'");
}

TEST_F(SdvCrowdRap, OffersOfDecisionRolesAreAcceptedOthersRejected) {
  make(small_crowd());
  rap->offer(1, decision_role("DecideDirection"));
  rap->offer(2, decision_role("Juggle"));
  RoleInfo allocation = decision_role("DecideDirection");
  allocation.kind = RoleKind::Allocation;
  rap->offer(3, allocation);
  ASSERT_EQ(context.answers.size(), 3u);
  EXPECT_EQ(context.answers[0], std::make_pair(OfferId{1}, true));
  EXPECT_EQ(context.answers[1], std::make_pair(OfferId{2}, false));
  EXPECT_EQ(context.answers[2], std::make_pair(OfferId{3}, false));
}

TEST_F(SdvCrowdRap, RolesWaitTheirTurnOnePeriodAtATime) {
  make(small_crowd());
  rap->assigned(decision_role("DecideDirection", 1));
  rap->assigned(decision_role("DecideDirection", 2));
  rap->assigned(decision_role("DecideDirection", 2));  // told twice: still one job
  EXPECT_EQ(rap->queued(), 1u);
  vote_at(1, "ann", {20, 20}, 1);
  vote_at(31, "ann", {80, 80}, 2);
  run_until(30);
  ASSERT_NE(rap->open_period(), nullptr);
  EXPECT_EQ(rap->open_period()->id, 2u);
  EXPECT_EQ(rap->open_period()->role.binding[0].value, Value(std::int64_t{2}));
  run_until(60);
  ASSERT_EQ(context.finished.size(), 2u);
  EXPECT_EQ(*context.observed[0].get("direction"), Value(std::string("left")));
  EXPECT_EQ(*context.observed[1].get("direction"), Value(std::string("right")));
  EXPECT_EQ(rap->leadership().images(), 2u);
}

TEST_F(SdvCrowdRap, ARevokedRoleAbandonsItsPeriodWhichNeverCounts) {
  const auto file = sdv_test::temp_store("crowd_rap_revoked");
  auto store = std::make_shared<sdv::SdvStore>(file);
  make(small_crowd(store));
  const RoleInfo role = decision_role("DecideDirection");
  rap->assigned(role);
  rap->assigned(decision_role("DecideDirection", 2));
  vote_at(1, "ann", {20, 20});
  vote_at(11, "bob", {80, 80}, 2);
  run_until(10);
  rap->revoked(role, RevokeReason::PlanEnded);
  ASSERT_EQ(recorder.abandoned.size(), 1u);
  EXPECT_EQ(recorder.abandoned[0].id, 1u);
  EXPECT_EQ(store->image_state(1), "abandoned");
  EXPECT_EQ(store->votels(1).size(), 1u) << "the abandoned image keeps its votels";
  // The next role's period opens at once.
  ASSERT_NE(rap->open_period(), nullptr);
  EXPECT_EQ(rap->open_period()->id, 2u);
  EXPECT_EQ(rap->open_period()->opens_at, TimePoint{} + seconds(10));
  run_until(100);
  EXPECT_EQ(rap->leadership().images(), 1u) << "only the second period was closed";
  EXPECT_EQ(rap->leadership().score("ann").images_voted, 0u);
  EXPECT_EQ(rap->leadership().score("bob").images_voted, 1u);
  EXPECT_EQ(context.observed.size(), 1u) << "nothing posted for the abandoned period";
  rap.reset();
  store.reset();
  sdv_test::remove_store(file);
}

TEST_F(SdvCrowdRap, CandidatesLeavingTheConsensusAreLoweredAgain) {
  CrowdRapOptions options = small_crowd();
  DecisionSpec& d = options.decisions[0];
  d.beliefs.decision_class = "Priority";
  d.beliefs.candidate_class = "FirePriority";
  d.beliefs.candidate_key = "location";
  // The vote at (21, 21) lies in cell (4, 4), whose centre (22.5, 22.5) is the region's centroid
  // (the region is symmetric about it): b1 is nearer than b2, b9 is far away.
  d.candidates =
      fixed_candidates({{"b2", {19, 19}, {}},
                        {"b1", {22, 22}, {Field{"district", Value(std::string("north"))}}},
                        {"b9", {80, 80}, {}}});
  make(std::move(options));
  rap->assigned(decision_role("DecideDirection", 1));
  rap->assigned(decision_role("DecideDirection", 2));
  vote_at(1, "ann", {21, 21}, 1);
  vote_at(31, "ann", {80, 80}, 2);
  run_until(60);
  ASSERT_EQ(context.observed.size(), 7u);
  // First decision: the Priority belief, then b1 and b2, nearest the centroid first.
  EXPECT_EQ(context.observed[0].cls(), "Priority");
  EXPECT_NEAR(std::get<double>(*context.observed[0].get("x")), 22.5, 1e-9);
  const Belief& b1 = context.observed[1];
  EXPECT_EQ(b1.cls(), "FirePriority");
  EXPECT_EQ(b1.id(), "b1");
  EXPECT_EQ(*b1.get("location"), Value(std::string("b1")));
  EXPECT_EQ(*b1.get("district"), Value(std::string("north")));
  EXPECT_EQ(*b1.get("in_consensus"), Value(true));
  EXPECT_EQ(*b1.get("rank"), Value(std::int64_t{1}));
  EXPECT_EQ(*b1.get("decision"), Value(std::string("Decide Direction[step=1]/DecideDirection")));
  EXPECT_EQ(context.observed[2].id(), "b2");
  EXPECT_EQ(*context.observed[2].get("rank"), Value(std::int64_t{2}));
  // Second decision: b9 raised, then b1 and b2 lowered again.
  EXPECT_EQ(context.observed[3].cls(), "Priority");
  EXPECT_EQ(context.observed[4].id(), "b9");
  EXPECT_EQ(*context.observed[4].get("in_consensus"), Value(true));
  for (int i : {5, 6}) {
    EXPECT_EQ(*context.observed[i].get("in_consensus"), Value(false)) << i;
    EXPECT_EQ(context.observed[i].get("rank"), nullptr) << i;
  }
  EXPECT_EQ(context.observed[5].id(), "b1");
  EXPECT_EQ(context.observed[6].id(), "b2");
}

TEST_F(SdvCrowdRap, ACustomBeliefMakerReplacesTheDefault) {
  CrowdRapOptions options = small_crowd();
  options.decisions[0].make_beliefs = [](const Decision& d) {
    return std::vector<Belief>{Belief("Heading", d.role.role.plan)
                                   .set("step", d.role.binding[0].value)
                                   .set("east", d.centroid.x > 50)};
  };
  make(std::move(options));
  rap->assigned(decision_role("DecideDirection"));
  vote_at(1, "ann", {80, 80});
  run_until(30);
  ASSERT_EQ(context.observed.size(), 1u);
  EXPECT_EQ(context.observed[0].cls(), "Heading");
  EXPECT_EQ(*context.observed[0].get("east"), Value(true));
}

TEST_F(SdvCrowdRap, ACandidateSourceThatThrowsGivesTheRoleUpWithTheReason) {
  CrowdRapOptions options = small_crowd();
  options.decisions[0].candidates = [](const RoleInfo&) -> std::vector<Candidate> {
    throw std::runtime_error("map not loaded");
  };
  make(std::move(options));
  rap->assigned(decision_role("DecideDirection"));
  vote_at(1, "ann", {80, 80});
  run_until(30);
  ASSERT_EQ(context.gave_up.size(), 1u);
  EXPECT_EQ(context.gave_up[0].reason, "crowd 'visitors' could not decide: map not loaded");
  EXPECT_TRUE(context.finished.empty());
}

TEST_F(SdvCrowdRap, TheAdapterChecksItsOptions) {
  const auto rejects = [](CrowdRapOptions o, const std::string& text) {
    try {
      CrowdRap made(std::move(o));
      ADD_FAILURE() << "accepted options that should fail with: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  CrowdRapOptions o = small_crowd();
  o.crowd.clear();
  rejects(o, "needs a crowd name");
  o = small_crowd();
  o.decisions.clear();
  rejects(o, "decides nothing");
  o = small_crowd();
  o.decisions.push_back(o.decisions[0]);
  rejects(o, "listed twice");
  o = small_crowd();
  o.decisions[0].period = Duration::zero();
  rejects(o, "must be positive");
  o = small_crowd();
  o.decisions[0].retries = -1;
  rejects(o, "must not be negative");
  o = small_crowd();
  o.analysis.session.grid.width = -1;
  rejects(o, "width");
}

TEST_F(SdvCrowdRap, ADestroyedAdapterLeavesHarmlessTimers) {
  make(small_crowd());
  rap->assigned(decision_role("DecideDirection"));
  rap.reset();
  run_until(100);  // the closing task finds the adapter gone and does nothing
  EXPECT_TRUE(context.observed.empty());
}

}  // namespace
}  // namespace rapteam::sdv_adapter
