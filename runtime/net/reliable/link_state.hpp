// What a ReliableTransport keeps per local proxy and per peer of it: the two directions of the
// link (numbering and retries out; delivery order and acknowledgement in) and the peer's liveness.
#pragma once

#include <map>

#include <rapteam/net/reliable_transport.hpp>

namespace rapteam::net {

using wire::Frame;
using wire::FrameKind;

struct ReliableTransport::Peer {
  // Outgoing: this local proxy to the peer.
  struct Pending {
    Frame frame;
    Duration backoff;
    Executor::TimerId timer = 0;
  };
  std::uint64_t next_seq = 1;
  std::map<std::uint64_t, Pending> unacked;
  bool hello_sent = false;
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

  std::uint64_t base() const { return unacked.empty() ? next_seq : unacked.begin()->first; }
  std::uint64_t ack() const { return established ? expected - 1 : 0; }
};

struct ReliableTransport::Local {
  Handler handler;
  std::map<RapId, Peer> peers;
  Executor::TimerId heartbeat_timer = 0;
};

}  // namespace rapteam::net
