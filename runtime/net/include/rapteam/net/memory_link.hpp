// A Link between proxies of one process, on an Executor with a fixed latency: for deterministic
// tests and benchmarks of ReliableTransport on the simulated clock. Frames travel as bytes, through
// the codec (wire::encode, wire::decode), as over a network: a frame that does not decode is
// dropped and logged with the codec's reason. Several transports may share one MemoryLink, each
// opening its own proxies on it; frames arrive in the order sent (fixed latency, FIFO executor).
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>

#include <rapteam/interfaces/executor.hpp>
#include <rapteam/interfaces/log_sink.hpp>
#include <rapteam/net/link.hpp>

namespace rapteam::net {

class MemoryLink final : public Link {
 public:
  MemoryLink(Executor& executor, LogSink& log, Duration latency = std::chrono::milliseconds(1),
             wire::Limits limits = {});

  void open(const RapId& local, FrameHandler on_frame, PeerHandler on_peer) override;
  void close(const RapId& local) override;
  void send(const wire::Frame& frame) override;

  /// Delivers `bytes` to `to` after the latency as if they had arrived from the network (a test's
  /// malformed frame).
  void inject(const RapId& to, std::string bytes);
  /// Cuts `proxy` off (true) or reconnects it (false): frames from or to it are lost meanwhile,
  /// as if its machine had gone silent.
  void set_silent(const RapId& proxy, bool silent);

  std::uint64_t frames_sent() const { return frames_sent_; }
  std::uint64_t bytes_sent() const { return bytes_sent_; }
  std::uint64_t malformed() const { return malformed_; }

 private:
  struct Endpoint {
    FrameHandler on_frame;
    PeerHandler on_peer;
    std::uint64_t generation = 0;  // frames sent to an earlier opening are not delivered
  };

  void arrive(const RapId& to, const std::string& bytes, std::uint64_t generation);

  Executor& executor_;
  LogSink& log_;
  Duration latency_;
  wire::Limits limits_;
  std::map<RapId, Endpoint> endpoints_;
  std::map<RapId, std::uint64_t> generations_;
  std::set<RapId> silent_;
  std::uint64_t frames_sent_ = 0;
  std::uint64_t bytes_sent_ = 0;
  std::uint64_t malformed_ = 0;
};

}  // namespace rapteam::net
