// A deterministic simulated network between proxies of one process: per-link latency and loss,
// FIFO per link, messages held for proxies that have not started, and counters of messages by
// type. With the same seed and the same sends it delivers the same messages at the same times.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <rapteam/interfaces/executor.hpp>
#include <rapteam/interfaces/transport.hpp>

namespace rapteam::comm {

struct LinkConfig {
  Duration latency = std::chrono::milliseconds(10);
  double loss = 0.0;  ///< probability in [0, 1] that a message on the link is lost
};

/// Messages counted by type.
struct MessageCounters {
  std::array<std::uint64_t, kMessageTypeCount> sent{};
  std::array<std::uint64_t, kMessageTypeCount> delivered{};
  std::array<std::uint64_t, kMessageTypeCount> lost{};

  std::uint64_t total_sent() const;
  std::uint64_t sent_of(MessageType t) const { return sent[static_cast<std::size_t>(t)]; }
};

/// One delivered or lost message, for traces and assertions.
struct TraceEntry {
  TimePoint at;  ///< when it was delivered (or would have been, if lost)
  RapId from;
  RapId to;
  MessageType type;
  std::string subject;  ///< the plan and role it is about
  bool lost = false;

  /// "0.010s brigade-1 -> chief allocation-pass Fight Fire[location=b3]/Primary"
  std::string str() const;
};

class InProcessTransport final : public Transport {
 public:
  InProcessTransport(Executor& executor, std::uint64_t seed, LinkConfig default_link = {});

  /// Overrides the link from `from` to `to` (one direction).
  void set_link(const RapId& from, const RapId& to, LinkConfig link);

  /// Splits the network in two (a test's partition): every message between a proxy of `side` and
  /// one outside it is lost (counted and traced as lost) until heal(). A new partition replaces
  /// the last one. Messages already on their way are delivered.
  void partition(std::set<RapId> side);
  void heal() { partition_.clear(); }
  /// Whether a message from `from` to `to` crosses the partition.
  bool partitioned(const RapId& from, const RapId& to) const;

  /// When the earliest message now on its way is due to arrive; nullopt when none is in flight.
  /// What a test's "settle" waits for: messages in flight, not timers.
  std::optional<TimePoint> next_delivery() const;

  void attach(const RapId& proxy, Handler handler) override;
  void detach(const RapId& proxy) override;
  void send(Message message) override;
  void on_peer_status(const RapId& proxy, PeerHandler handler) override;

  /// A test's failure detector: `proxy` is told, as its own task on the executor (after what is
  /// already due now), that the transport believes `peer` is `status` - what a network transport
  /// reports after missed heartbeats or a broker's last will. Nothing happens to `peer` itself
  /// (stop it to simulate a crash). A proxy that is not attached, or registered no handler, is
  /// told nothing.
  void report_peer_status(const RapId& proxy, const RapId& peer, PeerStatus status);

  const MessageCounters& counters() const { return counters_; }
  /// Records every message from now on (off by default: large runs need no trace).
  void record_trace(bool on) { tracing_ = on; }
  const std::vector<TraceEntry>& trace() const { return trace_; }
  /// Observes every message as it is delivered (after the handler ran), e.g. for a test's log.
  void on_delivery(std::function<void(const Message&)> observer) {
    observer_ = std::move(observer);
  }
  /// Observes every trace entry as it is recorded (needs record_trace): deliveries when they
  /// happen, losses when the message is sent. For a test's live trace.
  void on_trace(std::function<void(const TraceEntry&)> observer) {
    trace_observer_ = std::move(observer);
  }

 private:
  struct Endpoint {
    Handler handler;  // empty until attached
    PeerHandler peer_handler;
    bool detached = false;
    std::vector<Message> waiting;  // arrived before the proxy started
  };
  struct LinkState {
    LinkConfig config;
    TimePoint last_delivery{};
  };

  /// The state of an overridden link, or nullptr for one on the default configuration.
  LinkState* overridden(const RapId& from, const RapId& to);
  void deliver(Message message);
  bool lose(double probability);
  void record(TraceEntry entry);

  Executor& executor_;
  LinkConfig default_link_;
  std::uint64_t rng_state_;
  std::unordered_map<RapId, Endpoint> endpoints_;
  // Only overridden links have state: on the default link every message takes the same latency,
  // so FIFO holds by itself (the executor keeps scheduling order among equal times).
  std::unordered_map<std::string, LinkState> links_;
  MessageCounters counters_;
  bool tracing_ = false;
  std::vector<TraceEntry> trace_;
  std::function<void(const Message&)> observer_;
  std::function<void(const TraceEntry&)> trace_observer_;
  std::set<RapId> partition_;           // one side of the partition; empty: none
  std::multiset<TimePoint> in_flight_;  // when each message on its way is due
};

/// The plan and role a message is about ("Fight Fire[location=b3]/Primary"), for traces and logs.
std::string message_subject(const Message& message);

}  // namespace rapteam::comm
