// One voting period on one voting image: votes come in while it is open, the analysis comes out
// when it closes (seed 001 IV: "a series of 30- to 60-s voting images"). Time is a value the
// caller passes in (seconds on any clock it likes); nothing here reads a clock.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <rapteam/sdv/consensus.hpp>
#include <rapteam/sdv/ensemble.hpp>
#include <rapteam/sdv/voting_image.hpp>

namespace rapteam::sdv {

/// Everything that fixes how a voting image is analysed.
struct SessionOptions {
  ImageGrid grid;
  Covariance covariance = Covariance::isotropic(1.0);  ///< voters' default interest function
  KernelOptions kernel;
  ConsensusOptions consensus;
};

/// A vote arrived outside the voting period (before it opened, at or after its end, or after it
/// was closed).
class VotingClosed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A voting period of a set length. Each voter has at most one votel; a later one replaces the
/// earlier (seed 000 III.A.1: the last votel of each voter counts), and every votel is kept with
/// its arrival time. The ensemble is updated incrementally as votels arrive or move, so the live
/// consensus is one O(m) analysis away at any moment.
class VotingSession {
 public:
  /// Opens at time `opens_at` for `duration` seconds (> 0). Throws std::invalid_argument for
  /// unusable options or times.
  VotingSession(const SessionOptions& options, double opens_at, double duration);

  [[nodiscard]] double opens_at() const { return opens_at_; }
  [[nodiscard]] double closes_at() const { return opens_at_ + duration_; }
  [[nodiscard]] double duration() const { return duration_; }
  [[nodiscard]] const SessionOptions& options() const { return options_; }
  /// True while votes are accepted: opens_at <= now < closes_at and not closed.
  [[nodiscard]] bool accepting(double now) const;
  [[nodiscard]] bool closed() const { return closed_; }

  /// Voter `voter` puts (or moves) their votel to `at` at time `now`, optionally with their own
  /// interest function shape. Returns the votel as recorded (t relative to the opening). Throws
  /// VotingClosed outside the period, std::invalid_argument for a point off the image, an
  /// empty voter id, a non-finite time or an unusable covariance.
  const Votel& cast(std::string_view voter, Point at, double now,
                    std::optional<Covariance> covariance = std::nullopt);

  /// The consensus of the votels so far.
  [[nodiscard]] Consensus consensus() const;
  /// The same into `out`, reusing its memory: for a display that refreshes every second.
  /// Whatever `out` held before is replaced entirely. Uses the session's working memory, so two
  /// threads must not call it on one session at the same time (consensus() above may).
  void consensus(Consensus& out) const;
  [[nodiscard]] const Ensemble& ensemble() const { return ensemble_; }
  /// Voters with a votel.
  [[nodiscard]] std::size_t voters() const { return order_.size(); }
  /// Every votel cast so far, in arrival order.
  [[nodiscard]] const std::vector<Votel>& votels() const { return votels_; }

  /// Ends the period at `now` and analyses it. Before closes_at the period ends early and lasts
  /// now - opens_at; later, it lasted `duration`. Throws VotingClosed if already closed and
  /// std::invalid_argument if now < opens_at.
  ImageOutcome close(double now);

 private:
  struct Voter {
    Placement placement;
    std::vector<std::size_t> votels;  // indices into votels_, in arrival order
  };
  SessionOptions options_;
  double opens_at_;
  double duration_;
  bool closed_ = false;
  Ensemble ensemble_;
  mutable ConsensusFinder finder_;  // working memory only
  std::unordered_map<std::string, Voter> by_id_;
  std::vector<std::string> order_;  // voters in the order they first voted
  std::vector<Votel> votels_;
};

}  // namespace rapteam::sdv
