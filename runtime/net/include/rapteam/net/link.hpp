// A link carries frames between the proxies of different processes, best effort: a frame may be
// lost, repeated, or (across a reconnection) arrive out of order. net::ReliableTransport turns a
// link into a Transport (numbering, acknowledgements, retries, duplicate suppression,
// heartbeats). Implementations: TCP (rapteam/net/tcp_link.hpp), MQTT (rapteam/net/mqtt_link.hpp),
// an in-memory link on the simulated clock for deterministic tests, and a fault-injecting link
// that wraps any other (drops, duplicates).
#pragma once

#include <functional>

#include <rapteam/interfaces/transport.hpp>
#include <rapteam/wire/frame.hpp>

namespace rapteam::net {

class Link {
 public:
  using FrameHandler = std::function<void(wire::Frame)>;
  using PeerHandler = Transport::PeerHandler;

  virtual ~Link() = default;

  /// Starts receiving the frames addressed to `local` (a proxy of this process). Handlers run on
  /// the executor the link was built with, one at a time. `on_peer` is told what the link itself
  /// learns of a peer's liveness (the broker's last will over MQTT; a refused or lost connection
  /// is not a failure by itself). A link that learns nothing never calls it.
  virtual void open(const RapId& local, FrameHandler on_frame, PeerHandler on_peer) = 0;

  /// Stops receiving for `local` and releases what open() took (sockets, subscriptions).
  virtual void close(const RapId& local) = 0;

  /// Sends `frame` from `frame.from` (opened here) to `frame.to`, best effort. Never blocks and
  /// never calls a handler itself; a frame that cannot be sent now is dropped or queued.
  virtual void send(const wire::Frame& frame) = 0;
  /// True while frames from `from` to `to` wait in this process to be written (queued, or a
  /// write under way): a frame sent again now would only queue behind its first copy, ahead of
  /// newer frames and the acknowledgements going with them. A link that cannot tell says false.
  virtual bool busy(const RapId& from, const RapId& to) const {
    (void)from;
    (void)to;
    return false;
  }
};

}  // namespace rapteam::net
