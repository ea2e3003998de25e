// Communication between proxies (seed 003, Figure 3: the Communication component). A transport
// delivers messages between named proxies. The one implementation, comm::InProcessTransport,
// simulates a network deterministically (latency, loss); a transport over a real network would
// implement the same interface, and proxies would not see the difference.
#pragma once

#include <functional>

#include <rapteam/interfaces/message.hpp>

namespace rapteam {

class Transport {
 public:
  using Handler = std::function<void(Message)>;

  virtual ~Transport() = default;

  /// Starts delivering messages addressed to `proxy` to `handler`. Messages that arrived before
  /// the proxy started are delivered first, in order: no message reaches a proxy before it starts.
  virtual void attach(const RapId& proxy, Handler handler) = 0;

  /// Stops delivering to `proxy`; later messages for it are dropped.
  virtual void detach(const RapId& proxy) = 0;

  /// Sends `message` to `message.to`. Messages from one sender to one receiver arrive in the order
  /// sent (or not at all, on a lossy link); send never blocks and never calls a handler itself.
  virtual void send(Message message) = 0;
};

}  // namespace rapteam
