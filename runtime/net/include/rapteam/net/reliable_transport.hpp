// A Transport over a best-effort Link (issue 12; the protocol is in interfaces/wire-format.md,
// "Reliability"): every message from one proxy to another is numbered on its link, acknowledged
// cumulatively (on the next frame back, or by an Ack after ack_delay), sent again with exponential
// back-off until acknowledged, delivered once and in the order sent (frames that overtake a lost
// one wait for it), whatever the link loses, repeats or reorders. Heartbeats tell the proxies of
// this process when a peer stopped answering (PeerStatus::Failed after failure_time) and when it
// answers again (Back); a peer heard with a new incarnation restarted and lost its state, which
// is reported as Failed (if it was not already) followed by Back.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include <rapteam/comm/in_process_transport.hpp>
#include <rapteam/interfaces/executor.hpp>
#include <rapteam/interfaces/log_sink.hpp>
#include <rapteam/interfaces/transport.hpp>
#include <rapteam/net/delivery_store.hpp>
#include <rapteam/net/link.hpp>

namespace rapteam::net {

/// The protocol's parameters (seed 003 gives none; these suit a LAN and a broker alike).
struct ReliableParams {
  /// This run of the process. Frames carry it, so that a peer can tell a restarted proxy from a
  /// late frame of its previous run: it must grow from one run to the next (rapteam proxy uses the
  /// system clock in microseconds). Every proxy attached here uses it.
  std::uint64_t incarnation = 1;
  /// First retransmission after at least this, counted from the later of the frame's sending and
  /// the last acknowledgement of new frames on its link; once round trips are measured, after
  /// their smoothed value plus four times their variation when that is longer (RFC 6298;
  /// interfaces/wire-format.md, "Reliability").
  Duration retry_initial = std::chrono::milliseconds(200);
  double retry_factor = 2.0;                           ///< each later one waits this much more
  Duration retry_max = std::chrono::seconds(5);        ///< ... at most this
  Duration ack_delay = std::chrono::milliseconds(20);  ///< a standalone Ack waits this for a ride
  Duration heartbeat_interval = std::chrono::seconds(1);  ///< to every known peer
  Duration failure_time = std::chrono::seconds(5);        ///< silent this long: PeerStatus::Failed
  /// Off for links that report liveness themselves (MQTT's last will): no heartbeats, no timers
  /// of silence; only the link's reports reach on_peer_status.
  bool detect_failures = true;
  /// Out-of-order frames held per link, waiting for a gap to fill: a frame numbered this far or
  /// further past the next one expected is dropped (its sender sends it again).
  std::size_t receive_window = 4096;
  /// Unacknowledged messages kept per link; a message sent when it is full is dropped and logged
  /// (counted as lost), so that a peer that never returns cannot take all memory.
  std::size_t send_window = 65536;
};

/// What the protocol did, beyond the messages (counted by type in `messages`).
struct ReliableCounters {
  comm::MessageCounters messages;  ///< sent by attached proxies; delivered to them; lost (full)
  std::uint64_t data_frames = 0;   ///< Data frames sent, first transmissions
  std::uint64_t retransmissions = 0;
  std::uint64_t duplicates = 0;     ///< Data frames received again (dropped, acknowledged)
  std::uint64_t held = 0;           ///< Data frames that arrived before an earlier one
  std::uint64_t beyond_window = 0;  ///< dropped: too far ahead of the next expected
  std::uint64_t acks = 0;           ///< standalone Ack frames sent
  std::uint64_t heartbeats = 0;
  std::uint64_t hellos = 0;
  std::uint64_t refused = 0;  ///< frames dropped as not for here or stale (logged)
};

class ReliableTransport final : public Transport {
 public:
  /// Sends and receives through `link`, on `executor` (the link's handlers must run on it too),
  /// logging what it drops to `log`. All three must outlive it.
  ReliableTransport(Executor& executor, Link& link, LogSink& log, ReliableParams params = {});
  ~ReliableTransport() override;
  ReliableTransport(const ReliableTransport&) = delete;
  ReliableTransport& operator=(const ReliableTransport&) = delete;

  /// Opens `proxy` on the link and starts delivering to it (and heartbeats from it).
  void attach(const RapId& proxy, Handler handler) override;
  /// Says Bye to every peer `proxy` knows and closes it on the link; what it had not yet had
  /// acknowledged is given up.
  void detach(const RapId& proxy) override;
  /// Numbers the message on its link and sends it until acknowledged. A message from a proxy not
  /// attached here is dropped and logged.
  void send(Message message) override;
  void on_peer_status(const RapId& proxy, PeerHandler handler) override;

  /// Keeps `proxy`'s delivery state in `store` (delivery_store.hpp; docs/journal.md): called
  /// before attach(proxy), which restores what the store kept (the unacknowledged messages sent
  /// again at once, what was delivered taken for duplicates when it comes again). The proxy's
  /// messages are then transmitted from a task posted after send() and once the store flushed
  /// them. `store` must outlive the proxy's attachment.
  void keep_delivery_state(const RapId& proxy, DeliveryStore& store);

  /// Makes `peer` known to `proxy` before any message: Hello now, heartbeats and failure
  /// detection from now on (rapteam proxy watches every teammate of its roster).
  void watch(const RapId& proxy, const RapId& peer);

  /// Messages sent and not yet acknowledged, to peers not believed failed (rapteam proxy
  /// --until-idle is not idle while one is in flight): the send windows' sizes, summed when asked
  /// (a pass over the peers, ten times a second in rapteam proxy), so that no count can drift
  /// from the windows.
  std::size_t awaiting_acknowledgement() const;

  const ReliableCounters& counters() const { return counters_; }
  const ReliableParams& params() const { return params_; }

 private:
  struct Local;
  struct Peer;

  Peer& peer_of(Local& local, const RapId& local_id, const RapId& peer_id);
  void on_frame(const RapId& local_id, wire::Frame frame);
  void on_link_peer(const RapId& local_id, const RapId& peer_id, PeerStatus status);
  void hear(const RapId& local_id, const RapId& peer_id, Peer& peer, std::uint64_t incarnation,
            bool& drop);
  void apply_ack(Peer& peer, std::uint64_t ack);
  void sample_round_trip(Peer& peer, Duration sample);
  Duration backed_off(Duration wait) const;
  void establish(Peer& peer, std::uint64_t base);
  void deliver(Local& local, Message message);
  void deliver_ready(Local& local, const RapId& local_id, const RapId& peer_id, Peer& peer);
  void schedule_ack(const RapId& local_id, const RapId& peer_id, Peer& peer);
  void send_control(const RapId& local_id, const RapId& peer_id, Peer& peer, wire::FrameKind kind);
  void transmit(Peer& peer, wire::Frame& frame);
  void arm_retry(const RapId& local_id, const RapId& peer_id, Peer& peer, TimePoint at);
  void retry(const RapId& local_id, const RapId& peer_id);
  void heartbeat(const RapId& local_id);
  void check_silence(const RapId& local_id, const RapId& peer_id);
  void report(const RapId& local_id, const RapId& peer_id, Peer& peer, PeerStatus status);
  void log(LogLevel level, const RapId& proxy, const std::string& text);
  // With a DeliveryStore (delivery_state.cpp).
  void restore(Local& local, const RapId& local_id);
  void hold(Local& local, const RapId& local_id, const RapId& peer_id, Peer& peer);
  void release(const RapId& local_id);
  void note_delivery(Local& local, const Message& message);

  Executor& executor_;
  Link& link_;
  LogSink& log_;
  ReliableParams params_;
  std::map<RapId, std::unique_ptr<Local>> locals_;
  std::map<RapId, PeerHandler> peer_handlers_;  // may be set before attach
  std::map<RapId, DeliveryStore*> stores_;      // set before attach
  ReliableCounters counters_;
};

}  // namespace rapteam::net
