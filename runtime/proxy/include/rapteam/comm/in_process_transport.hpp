// A deterministic simulated network between proxies of one process: per-link latency and loss,
// FIFO per link, messages held for proxies that have not started, and counters of messages by
// type. With the same seed and the same sends it delivers the same messages at the same times.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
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

  void attach(const RapId& proxy, Handler handler) override;
  void detach(const RapId& proxy) override;
  void send(Message message) override;

  const MessageCounters& counters() const { return counters_; }
  /// Records every message from now on (off by default: large runs need no trace).
  void record_trace(bool on) { tracing_ = on; }
  const std::vector<TraceEntry>& trace() const { return trace_; }
  /// Observes every message as it is delivered (after the handler ran), e.g. for a test's log.
  void on_delivery(std::function<void(const Message&)> observer) {
    observer_ = std::move(observer);
  }

 private:
  struct Endpoint {
    Handler handler;  // empty until attached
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
};

/// The plan and role a message is about ("Fight Fire[location=b3]/Primary"), for traces and logs.
std::string message_subject(const Message& message);

}  // namespace rapteam::comm
