// Simulated voters (leaders, followers, noise) voting through a crowd RAP: deterministic for a
// seed, followers copy the emerging consensus, and leaders come out on top of the scores.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/sdv_adapter/simulated_crowd.hpp>
#include <rapteam/testing/recording_context.hpp>

#include "decision_role.hpp"

namespace rapteam::sdv_adapter {
namespace {

using rapteam::testing::RecordingContext;
using sdv_test::decision_role;

CrowdRapOptions crowd_options() {
  CrowdRapOptions o;
  o.crowd = "visitors";
  o.analysis.session.grid = sdv::ImageGrid{320, 240, 80, 80, 1};
  o.analysis.session.covariance = sdv::Covariance::isotropic(10);
  DecisionSpec d;
  d.capability = "DecideDirection";
  o.decisions.push_back(std::move(d));
  return o;
}

struct CrowdRun {
  std::vector<sdv::Point> centroids;
  std::vector<std::pair<std::string, sdv::LeadershipScore>> ranking;
  std::vector<Decision> decisions;
};

struct Keep final : CrowdListener {
  void period_closed(CrowdRap&, const Decision& d) override { decisions.push_back(d); }
  std::vector<Decision> decisions;
};

// `images` periods of 30 s, the target moving around the image.
CrowdRun run_crowd(std::uint64_t seed, int images) {
  RecordingContext context{"crowd"};
  CrowdRap rap(crowd_options());
  rap.attach(context);
  Keep keep;
  rap.listen(keep);
  SimulatedCrowdOptions o;
  o.seed = seed;
  o.leaders = 3;
  o.followers = 10;
  o.noise = 5;
  SimulatedCrowd voters(rap, o, [](const OpenPeriod& p) {
    const double k = static_cast<double>(p.id);
    return sdv::Point{160 + 110 * std::cos(k), 120 + 80 * std::sin(k)};
  });
  for (int i = 1; i <= images; ++i) {
    rap.assigned(decision_role("DecideDirection", i));
  }
  context.clock().run_until_idle();
  CrowdRun out;
  for (const Decision& d : keep.decisions) {
    out.centroids.push_back(d.centroid);
  }
  out.ranking = rap.leadership().ranking();
  out.decisions = keep.decisions;
  rap.unlisten(keep);
  return out;
}

TEST(SdvSimulatedCrowd, TheSameSeedGivesTheSameRun) {
  const CrowdRun a = run_crowd(7, 4);
  const CrowdRun b = run_crowd(7, 4);
  const CrowdRun c = run_crowd(8, 4);
  ASSERT_EQ(a.centroids.size(), 4u);
  ASSERT_EQ(a.ranking.size(), b.ranking.size());
  for (std::size_t i = 0; i < a.centroids.size(); ++i) {
    EXPECT_EQ(a.centroids[i].x, b.centroids[i].x);
    EXPECT_EQ(a.centroids[i].y, b.centroids[i].y);
  }
  for (std::size_t i = 0; i < a.ranking.size(); ++i) {
    EXPECT_EQ(a.ranking[i].first, b.ranking[i].first);
    EXPECT_EQ(a.ranking[i].second.low_pass, b.ranking[i].second.low_pass);
  }
  bool differs = false;
  for (std::size_t i = 0; i < a.decisions.size(); ++i) {
    differs |= a.decisions[i].outcome.votels.size() != c.decisions[i].outcome.votels.size() ||
               a.centroids[i].x != c.centroids[i].x;
  }
  EXPECT_TRUE(differs) << "another seed, another crowd";
}

TEST(SdvSimulatedCrowd, TheMajorityFindsTheTargetAndFollowersJoinIt) {
  const CrowdRun r = run_crowd(3, 6);
  ASSERT_EQ(r.decisions.size(), 6u);
  for (const Decision& d : r.decisions) {
    const double k = static_cast<double>(d.period);
    const sdv::Point target{160 + 110 * std::cos(k), 120 + 80 * std::sin(k)};
    ASSERT_TRUE(d.decided());
    EXPECT_LT(std::hypot(d.centroid.x - target.x, d.centroid.y - target.y), 20.0)
        << "period " << d.period;
    int followers_in = 0;
    for (const sdv::VoterOutcome& v : d.outcome.voters) {
      followers_in += v.voter.starts_with("follower-") && v.in_majority;
    }
    EXPECT_GE(followers_in, 7) << "most of the 10 followers copy the consensus";
  }
}

TEST(SdvSimulatedCrowd, LeadersEarnTheHighestScores) {
  const CrowdRun r = run_crowd(11, 10);
  ASSERT_GE(r.ranking.size(), 18u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(r.ranking[i].first.starts_with("leader-")) << i << ": " << r.ranking[i].first;
  }
  double noise = 0.0;
  double followers = 0.0;
  for (const auto& [voter, score] : r.ranking) {
    (voter.starts_with("noise-") ? noise : followers) +=
        voter.starts_with("leader-") ? 0.0 : score.low_pass;
  }
  EXPECT_LT(noise / 5, followers / 10) << "noise voters rarely end in the majority";
}

TEST(SdvSimulatedCrowd, BadOptionsAreRefused) {
  RecordingContext context{"crowd"};
  CrowdRap rap(crowd_options());
  SimulatedCrowdOptions o;
  o.participation = 1.5;
  EXPECT_THROW(SimulatedCrowd(rap, o, nullptr), std::invalid_argument);
  o = {};
  o.noise = -1;
  EXPECT_THROW(SimulatedCrowd(rap, o, nullptr), std::invalid_argument);
  o = {};
  o.leader_time = {0.5, 0.2};
  EXPECT_THROW(SimulatedCrowd(rap, o, nullptr), std::invalid_argument);
}

TEST(SdvSimulatedCrowd, VotersOutliveTheirCrowdSafely) {
  RecordingContext context{"crowd"};
  auto rap = std::make_unique<CrowdRap>(crowd_options());
  rap->attach(context);
  SimulatedCrowd voters(*rap, {}, nullptr);
  rap->assigned(decision_role("DecideDirection"));
  rap.reset();                       // the voters' scheduled votes must now do nothing
  context.clock().run_until_idle();  // would use a dangling adapter if they did not
  EXPECT_EQ(voters.counted(), 0u);
}

}  // namespace
}  // namespace rapteam::sdv_adapter
