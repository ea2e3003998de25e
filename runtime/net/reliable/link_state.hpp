// What a ReliableTransport keeps per local proxy and per peer of it: the two directions of the
// link (numbering and retries out; delivery order and acknowledgement in) and the peer's liveness.
#pragma once

#include <algorithm>
#include <deque>
#include <map>
#include <utility>
#include <vector>

#include <rapteam/net/reliable_transport.hpp>

namespace rapteam::net {

using wire::Frame;
using wire::FrameKind;

struct ReliableTransport::Peer {
  // Outgoing: this local proxy to the peer.
  struct Pending {
    Frame frame;
    Duration backoff;         // the wait before it is sent again
    TimePoint sent;           // its last transmission
    bool sent_again = false;  // its acknowledgement is no round-trip sample (Karn's rule)
  };
  std::uint64_t next_seq = 1;
  // Numbered base() .. next_seq - 1 without a gap (acknowledgements are cumulative, so they only
  // ever remove from the front): a deque indexed by seq - base(), no node per message.
  std::deque<Pending> unacked;
  // One retransmission timer per peer, at the earliest `due` of `unacked` (or later: it re-arms
  // itself when it fires early), instead of one per message on the sending path.
  Executor::TimerId retry_timer = 0;
  // When an acknowledgement last took frames off `unacked`. A frame is sent again when `backoff`
  // has passed both since it was sent and since this (TCP's rule, RFC 6298 5.3): while the peer
  // acknowledges, a long queue ahead of a frame is no reason to send it twice.
  TimePoint progress_at = TimePoint::min();
  TimePoint due(const Pending& p) const { return std::max(p.sent, progress_at) + p.backoff; }
  // The first wait of a new frame (RFC 6298): the smoothed round trip plus four times its
  // variation, measured on frames sent once, within [retry_initial, retry_max]; doubled (by
  // retry_factor) each time the timer finds frames to send again, until a sample resets it. Over a
  // link slower than retry_initial (a loaded machine, a radio, a sanitizer build), frames are not
  // all sent twice or more, each copy queuing ahead of the acknowledgements that would stop it.
  Duration rto{};
  bool measured = false;  // srtt and rttvar hold a sample
  Duration srtt{};
  Duration rttvar{};
  bool hello_sent = false;
  // A Hello owed to a peer heard for the first time (or restarted): it waits, as an Ack would,
  // for ack_delay or the next frame to it, and carries the acknowledgement (one frame, not two).
  bool hello_due = false;
  TimePoint last_hello = TimePoint::min();

  // Incoming: the peer to this local proxy, for the peer's incarnation heard last.
  bool heard = false;  // any frame from it yet
  std::uint64_t incarnation = 0;
  bool established = false;    // the base of its numbering is known
  std::uint64_t expected = 1;  // the next seq to deliver
  std::map<std::uint64_t, Frame> held;
  bool ack_due = false;
  Executor::TimerId ack_timer = 0;

  // Liveness.
  TimePoint last_heard{};
  bool failed = false;
  bool departed = false;  // said Bye: not watched until heard again
  Executor::TimerId silence_timer = 0;
  // The last frame of any kind sent to it: a heartbeat is due only after a heartbeat_interval
  // without one (every frame is a sign of life), so a busy link carries no heartbeats.
  TimePoint last_sent = TimePoint::min();

  DeliveryStore* store = nullptr;  // the local proxy's, if it keeps its delivery state

  std::uint64_t base() const { return next_seq - unacked.size(); }
  std::uint64_t ack() const { return established ? expected - 1 : 0; }
};

struct ReliableTransport::Local {
  Handler handler;
  std::map<RapId, Peer> peers;
  Executor::TimerId heartbeat_timer = 0;
  // With a DeliveryStore: new Data frames (peer, seq) held until the store flushed them.
  DeliveryStore* store = nullptr;
  std::vector<std::pair<RapId, std::uint64_t>> held_out;
};

}  // namespace rapteam::net
