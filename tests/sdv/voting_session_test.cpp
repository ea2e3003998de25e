// A voting period: votes only while open, later votels replace earlier ones, early close.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <rapteam/sdv/crowd.hpp>
#include <rapteam/sdv/voting_session.hpp>

namespace {

using namespace rapteam::sdv;

SessionOptions options() {
  SessionOptions o;
  o.grid = {.width = 320, .height = 240};
  o.covariance = Covariance::isotropic(10.0);
  return o;
}

TEST(SdvVotingSession, AcceptsVotesOnlyWhileOpen) {
  VotingSession s(options(), 100.0, 30.0);
  EXPECT_THROW(s.cast("ann", {10, 10}, 99.9), VotingClosed);
  s.cast("ann", {10, 10}, 100.0);
  s.cast("bob", {20, 20}, 129.99);
  EXPECT_THROW(s.cast("cy", {30, 30}, 130.0), VotingClosed);
  EXPECT_THROW(s.cast("cy", {400, 30}, 110.0), std::invalid_argument);  // off the image
  EXPECT_THROW(s.cast("", {30, 30}, 110.0), std::invalid_argument);
  EXPECT_EQ(s.voters(), 2u);
  const ImageOutcome out = s.close(135.0);
  EXPECT_DOUBLE_EQ(out.duration, 30.0);
  EXPECT_THROW(s.cast("ann", {10, 10}, 101.0), VotingClosed);
  EXPECT_THROW((void)s.close(136.0), VotingClosed);
}

TEST(SdvVotingSession, ALaterVotelReplacesTheEarlierOne) {
  VotingSession s(options(), 0.0, 60.0);
  s.cast("ann", {50, 50}, 1.0);
  s.cast("ann", {250, 200}, 7.0);
  EXPECT_EQ(s.voters(), 1u);
  EXPECT_EQ(s.ensemble().votes(), 1u);
  EXPECT_EQ(s.votels().size(), 2u);  // both are kept, with their arrival times
  EXPECT_DOUBLE_EQ(s.votels()[1].t, 7.0);
  const Consensus live = s.consensus();
  ASSERT_EQ(live.regions.size(), 1u);
  EXPECT_GT(live.regions[0].bbox.x0, 200.0);  // the region follows the votel that counts
  const ImageOutcome out = s.close(60.0);
  EXPECT_DOUBLE_EQ(out.voters[0].arrived, 7.0);
  EXPECT_EQ(out.consensus.regions.size(), 1u);
}

TEST(SdvVotingSession, ClosingEarlyShortensTheVotingTime) {
  VotingSession s(options(), 10.0, 60.0);
  s.cast("ann", {50, 50}, 12.0);
  EXPECT_THROW((void)s.close(9.0), std::invalid_argument);
  const ImageOutcome out = s.close(25.0);
  EXPECT_DOUBLE_EQ(out.duration, 15.0);
}

TEST(SdvVotingSession, RejectsAPeriodWithoutDuration) {
  EXPECT_THROW(VotingSession(options(), 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(VotingSession(options(), std::nan(""), 10.0), std::invalid_argument);
}

// The refreshing form must give exactly the analysis consensus() gives, whatever `out` held:
// a display reuses one Consensus across refreshes, over ensembles that grow and shrink.
void expect_same(const Consensus& a, const Consensus& b) {
  EXPECT_EQ(a.threshold, b.threshold);
  EXPECT_EQ(a.cut.level, b.cut.level);
  EXPECT_EQ(a.majority, b.majority);
  EXPECT_EQ(a.collaboration, b.collaboration);
  EXPECT_EQ(a.cols, b.cols);
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.labels, b.labels);
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (std::size_t i = 0; i < a.regions.size(); ++i) {
    EXPECT_EQ(a.regions[i].label, b.regions[i].label);
    EXPECT_EQ(a.regions[i].cells, b.regions[i].cells);
    EXPECT_EQ(a.regions[i].votes, b.regions[i].votes);
    EXPECT_EQ(a.regions[i].volume, b.regions[i].volume);
    EXPECT_EQ(a.regions[i].density_ratio, b.regions[i].density_ratio);
  }
}

TEST(SdvVotingSession, TheRefreshingConsensusEqualsTheFreshOneWhateverItHeldBefore) {
  VotingSession s(options(), 0.0, 60.0);
  Consensus shown;
  s.consensus(shown);  // no votes yet: no regions
  expect_same(shown, s.consensus());
  EXPECT_TRUE(shown.regions.empty());
  // Three clusters apart, then everyone moves to one: the reused value had more regions than
  // the new analysis has, and a stale region or label would show.
  const Point clusters[] = {{40, 40}, {280, 40}, {160, 200}};
  for (int i = 0; i < 30; ++i) {
    const Point c = clusters[i % 3];
    s.cast("v" + std::to_string(i), {c.x + i % 5, c.y + i % 4}, 1.0 + i * 0.1);
  }
  s.consensus(shown);
  expect_same(shown, s.consensus());
  EXPECT_EQ(shown.regions.size(), 3u);
  for (int i = 0; i < 30; ++i) {
    s.cast("v" + std::to_string(i), {100.0 + i % 3, 120.0 + i % 2}, 10.0 + i * 0.1);
  }
  s.consensus(shown);
  expect_same(shown, s.consensus());
  EXPECT_EQ(shown.regions.size(), 1u);
  ASSERT_TRUE(shown.majority.has_value());
  EXPECT_EQ(shown.region(*shown.majority).votes, 30);
}

TEST(SdvCrowd, RunsPeriodsOneAtATimeAndKeepsScores) {
  Crowd crowd("class", {.session = options()});
  EXPECT_THROW(crowd.cast("ann", {1, 1}, 0.0), VotingClosed);
  crowd.open(0.0, 30.0);
  EXPECT_THROW(crowd.open(1.0, 30.0), std::logic_error);
  crowd.cast("ann", {100, 100}, 3.0);  // early, in the cluster
  crowd.cast("bob", {104, 98}, 27.0);  // late, in the cluster
  crowd.cast("cy", {300, 200}, 1.0);   // early, alone
  const ImageOutcome out = crowd.close(30.0);
  ASSERT_TRUE(out.consensus.majority.has_value());
  EXPECT_FALSE(crowd.voting());
  const auto ranking = crowd.leadership().ranking();
  ASSERT_EQ(ranking.size(), 3u);
  EXPECT_EQ(ranking[0].first, "ann");
  EXPECT_EQ(ranking[1].first, "bob");
  EXPECT_EQ(ranking[2].first, "cy");
  EXPECT_DOUBLE_EQ(ranking[0].second.low_pass, 0.1 * 27.0 / 30.0);
  EXPECT_DOUBLE_EQ(ranking[2].second.low_pass, 0.0);
}

}  // namespace
