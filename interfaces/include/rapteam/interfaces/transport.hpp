// Communication between proxies (seed 003, Figure 3: the Communication component). A transport
// delivers messages between named proxies. comm::InProcessTransport simulates a network
// deterministically (latency, loss); the network transports (runtime/net: TCP, MQTT) implement
// the same interface, so proxies do not see the difference.
#pragma once

#include <cstdint>
#include <functional>

#include <rapteam/interfaces/message.hpp>

namespace rapteam {

/// What a transport believes of a peer proxy's liveness: Failed when it stopped answering
/// (missed heartbeats over TCP, the broker's last will over MQTT), Back when it answers again.
enum class PeerStatus : std::uint8_t { Failed, Back };

class Transport {
 public:
  using Handler = std::function<void(Message)>;
  using PeerHandler = std::function<void(const RapId& peer, PeerStatus status)>;

  virtual ~Transport() = default;

  /// Starts delivering messages addressed to `proxy` to `handler`. Messages that arrived before
  /// the proxy started are delivered first, in order: no message reaches a proxy before it starts.
  virtual void attach(const RapId& proxy, Handler handler) = 0;

  /// Stops delivering to `proxy`; later messages for it are dropped.
  virtual void detach(const RapId& proxy) = 0;

  /// Sends `message` to `message.to`. Messages from one sender to one receiver arrive in the order
  /// sent (or not at all, on a lossy link); send never blocks and never calls a handler itself.
  virtual void send(Message message) = 0;

  /// Tells `proxy` (attached) what the transport learns of its peers' liveness, on the same
  /// executor as its messages. A transport that detects no failures (the in-process one, whose
  /// tests fail a RAP explicitly) never calls it: the default does nothing.
  virtual void on_peer_status(const RapId& proxy, PeerHandler handler) {
    (void)proxy;
    (void)handler;
  }
};

}  // namespace rapteam
