// Simulated voters for a crowd RAP, for examples, tests and experiments: leaders who vote early
// and well (seed 001 VI.C: "a leader is an individual who anticipates the consensus, by voting
// early"), followers who wait and copy the emerging consensus, and noise voters who click anywhere
// at any time. Deterministic for a seed: every random draw of a period is made when it opens.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/lifetime.hpp>
#include <rapteam/sdv_adapter/crowd_rap.hpp>

namespace rapteam::sdv_adapter {

enum class VoterKind { leader, follower, noise };

/// "leader", "follower", "noise".
[[nodiscard]] std::string_view to_string(VoterKind kind);

struct SimulatedVoter {
  std::string id;
  VoterKind kind = VoterKind::noise;
};

/// A fraction [from, to] of the voting period.
struct PeriodWindow {
  double from = 0.0;
  double to = 1.0;
};

struct SimulatedCrowdOptions {
  std::uint64_t seed = 1;
  int leaders = 3;
  int followers = 12;
  int noise = 5;
  /// Voter ids are prefix + "leader-1", prefix + "follower-3", ... ("red-" for a team).
  std::string prefix;
  /// The chance that a voter votes at all in a period.
  double participation = 0.95;
  /// The chance that a leader aims at the target (otherwise at a random place on the image).
  double leader_accuracy = 0.9;
  /// Standard deviation of a leader's or follower's aim, as a fraction of the larger image side.
  double aim_spread = 0.015;
  /// When each kind votes, as a fraction of the period.
  PeriodWindow leader_time{0.05, 0.3};
  PeriodWindow follower_time{0.4, 0.9};
  PeriodWindow noise_time{0.0, 0.97};
};

/// Where a period's right answer is (what leaders aim at): the door worth walking through, the
/// Twister circle that is good for the team. Called when the period opens.
using TargetFn = std::function<sdv::Point(const OpenPeriod& period)>;

/// Votes in every period of one crowd RAP. A follower copies the centroid of the live majority
/// region when it votes (with its own aim spread); if nobody has voted yet it votes at random.
/// Votes go through CrowdRap::vote on the RAP's executor, so they obey the same rules as a web
/// front end's (late votes are refused).
class SimulatedCrowd final : public CrowdListener {
 public:
  /// Listens to `rap` until either is destroyed. Throws std::invalid_argument for negative
  /// counts or probabilities outside [0, 1].
  SimulatedCrowd(CrowdRap& rap, SimulatedCrowdOptions options, TargetFn target);
  ~SimulatedCrowd() override;
  SimulatedCrowd(const SimulatedCrowd&) = delete;
  SimulatedCrowd& operator=(const SimulatedCrowd&) = delete;

  [[nodiscard]] const std::vector<SimulatedVoter>& voters() const { return voters_; }
  /// The kind of a voter of this crowd (noise for an id it does not know).
  [[nodiscard]] VoterKind kind_of(std::string_view voter) const;
  /// Votes the RAP counted / refused so far.
  [[nodiscard]] std::uint64_t counted() const { return counted_; }
  [[nodiscard]] std::uint64_t refused() const { return refused_; }

  void period_opened(CrowdRap& rap, const OpenPeriod& period) override;
  void detached(CrowdRap& rap) override;

 private:
  struct Plan {
    std::size_t voter;
    double when;          // fraction of the period
    sdv::Point aim;       // leaders and noise: where; followers: their offset from the consensus
    sdv::Point fallback;  // followers: where they click when there is nothing to copy yet
  };
  double uniform();  // [0, 1), from the engine's bits alone (portable across standard libraries)
  double normal();   // standard normal, Box-Muller
  sdv::Point clamp(sdv::Point p, const sdv::ImageGrid& grid) const;
  void cast(PeriodId period, const Plan& plan, const sdv::ImageGrid& grid);

  CrowdRap* rap_;
  SimulatedCrowdOptions options_;
  TargetFn target_;
  std::vector<SimulatedVoter> voters_;
  std::mt19937_64 engine_;
  std::uint64_t counted_ = 0;
  std::uint64_t refused_ = 0;
  Lifetime<SimulatedCrowd> lifetime_{*this};  // scheduled votes run only while it lasts
};

}  // namespace rapteam::sdv_adapter
