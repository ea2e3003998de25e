// A Link that wraps another and misbehaves on purpose, from a seeded generator (the same seed,
// the same faults): it drops frames, sends frames twice, and across a simulated reconnection sends
// what waited in a shuffled order. What ReliableTransport must survive without changing a team's
// outcome (issue 12: 20 % dropped, 10 % duplicated).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <rapteam/net/link.hpp>

namespace rapteam::net {

struct Faults {
  double drop = 0.0;       ///< probability in [0, 1] that a frame is lost
  double duplicate = 0.0;  ///< probability in [0, 1] that a frame that is not lost goes twice
  std::uint64_t seed = 1;
};

class FaultInjectingLink final : public Link {
 public:
  /// `inner` must outlive it. Throws std::invalid_argument for a probability outside [0, 1].
  FaultInjectingLink(Link& inner, Faults faults);

  void open(const RapId& local, FrameHandler on_frame, PeerHandler on_peer) override;
  void close(const RapId& local) override;
  void send(const wire::Frame& frame) override;
  /// The inner link's: frames held here stand for frames in the network, not in this process.
  bool busy(const RapId& from, const RapId& to) const override { return inner_.busy(from, to); }

  /// From now on frames wait, as while a connection is being re-established...
  void disconnect();
  /// ...and go out now, in a random order (each still subject to drop and duplicate).
  void reconnect();

  std::uint64_t dropped() const { return dropped_; }
  std::uint64_t duplicated() const { return duplicated_; }

 private:
  void pass(const wire::Frame& frame);

  Link& inner_;
  Faults faults_;
  std::mt19937_64 rng_;
  bool disconnected_ = false;
  std::vector<wire::Frame> waiting_;
  std::uint64_t dropped_ = 0;
  std::uint64_t duplicated_ = 0;
};

}  // namespace rapteam::net
