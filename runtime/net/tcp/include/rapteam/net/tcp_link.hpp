// A Link over direct TCP connections between proxies (issue 12, item 3: teams without
// infrastructure, as Machinetta did), with mutual TLS against a team certificate authority by
// default.
//
// Each proxy opened on the link listens on its own endpoint. A connection carries both
// directions of a pair: a frame from `a` to `b` travels on the connection a opened to b's
// endpoint, or, if a has none, on the connection b opened to a (accepted and checked by a);
// failing both, a opens one to b. So the pair that talks has one connection (two only when both
// dialled before either was accepted, each side then writing on its own), and the frames from a
// to b go on one connection, in the order sent, for as long as it lives. Every connection starts
// with a Hello frame naming the proxy that opened it (and the proxy it is for); the accepting
// side checks, over TLS, that the peer's certificate was issued by the team CA and names
// (subject CN) the proxy its Hello claims, and refuses the connection otherwise; the dialling
// side checks that the certificate of the proxy it reached names the proxy it dialled. That Hello
// belongs to the connection and is not delivered (Hellos the layer above sends are). The byte
// stream is framed by wire::encode_for_stream / wire::StreamDecoder, both ways; a frame that does
// not decode, is over the limits, or names another sender or receiver than the connection's
// pair closes that connection alone, with the reason logged. Every refusal is logged as a Warning
// on the LogSink; nothing in it is secret (no key, no password, no frame content).
//
// Best effort, as a Link is: frames queued while connecting are bounded (the newest are dropped
// past the bound), frames in flight on a connection that breaks are lost, and a failed
// connection is retried with exponential back-off while frames wait. ReliableTransport over it
// restores what is lost.
//
// Everything runs on one boost::asio::io_context, run on one thread (the one an AsioExecutor
// runs on); handlers are called from it, one at a time. The io_context must outlive the link.
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <rapteam/interfaces/log_sink.hpp>
#include <rapteam/net/endpoint.hpp>
#include <rapteam/net/link.hpp>
#include <rapteam/net/tls_config.hpp>
#include <rapteam/wire/frame.hpp>

namespace boost::asio {
class io_context;
}

namespace rapteam::net {

namespace tcp_detail {
class Impl;
}

struct TcpLinkConfig {
  /// Where each proxy opened on this link listens. A proxy opened without an entry listens on
  /// 127.0.0.1 with a port the system picks (TcpLink::local_endpoint tells which).
  std::map<RapId, Endpoint> listen;
  /// Where each peer listens. A peer opened on this same link needs no entry (its bound
  /// endpoint is used); a frame for a peer with neither is dropped, logged once.
  std::map<RapId, Endpoint> peers;

  enum class Security {
    MutualTls,  ///< the default: `tls` must be set
    /// Unencrypted, unauthenticated TCP: for loopback benchmarks and tests only, never a team.
    /// Logged as a Warning when the link is built.
    PlainForLoopbackBenchmarks,
  };
  Security security = Security::MutualTls;
  std::optional<TlsConfig> tls;

  /// Limits of every frame received (and sent: a frame over them is dropped, logged).
  wire::Limits limits;
  /// Per outgoing connection: frames (and their bytes) waiting to be written, while connecting
  /// or behind a slow socket. Past either bound the frame being sent is dropped.
  std::size_t max_queued_frames = 8192;
  std::size_t max_queued_bytes = std::size_t{16} << 20;
  /// Back-off of reconnection while frames wait: the first retry after `reconnect_initial`,
  /// doubling up to `reconnect_max`; reset when a connection that had lasted a second breaks.
  std::chrono::milliseconds reconnect_initial{50};
  std::chrono::milliseconds reconnect_max{5000};
  /// Time a connection has to connect and complete TLS (outgoing) or to complete TLS and its
  /// Hello (incoming) before it is closed.
  std::chrono::milliseconds handshake_timeout{5000};
  /// Incoming connections open at once per listening proxy; one more is refused (logged).
  std::size_t max_incoming = 256;
  /// After accepting a connection fails (most often for want of file descriptors, which a
  /// waiting connection does not cure), the listener waits this long before it tries again,
  /// instead of trying at once, forever, at full CPU. Logged once per run of failures.
  std::chrono::milliseconds accept_retry{100};

  /// Where refusals and connection trouble are logged (not owned; may be null: nothing logged).
  LogSink* log = nullptr;
};

class TcpLink final : public Link {
 public:
  /// Throws std::invalid_argument when MutualTls is asked without `tls`.
  TcpLink(boost::asio::io_context& io, TcpLinkConfig config);
  ~TcpLink() override;
  TcpLink(const TcpLink&) = delete;
  TcpLink& operator=(const TcpLink&) = delete;

  /// Binds `local`'s endpoint and starts accepting. Throws std::runtime_error (with the endpoint
  /// and the reason) when it cannot listen, or when its TLS certificate or key cannot be loaded,
  /// or `local` is open already. `on_peer` is never called: a lost TCP connection is not a
  /// failure by itself (heartbeats over the link decide).
  void open(const RapId& local, FrameHandler on_frame, PeerHandler on_peer) override;
  /// Stops listening for `local` and closes its connections, the ones it dialled and the ones it
  /// accepted, once what it queued last is written (within handshake_timeout).
  void close(const RapId& local) override;
  void send(const wire::Frame& frame) override;
  /// True while the connection from `from` to `to` has frames queued or a write under way
  /// (including while it connects or waits to reconnect).
  bool busy(const RapId& from, const RapId& to) const override;

  /// Adds or changes where `peer` listens (config.peers); a connection open to it already
  /// keeps its endpoint until it breaks.
  void set_peer(const RapId& peer, Endpoint where);

  /// The endpoint `local` listens on (its bound port when 0 was asked); empty if not open.
  std::optional<Endpoint> local_endpoint(const RapId& local) const;

  /// What the link counted, for tests and status lines.
  struct Counters {
    std::size_t frames_sent = 0;          ///< written to a socket
    std::size_t frames_received = 0;      ///< delivered to a handler
    std::size_t frames_dropped = 0;       ///< refused by send (queue full, unknown peer, too large)
    std::size_t connections_refused = 0;  ///< incoming connections closed for a reason logged
    std::size_t connects_failed = 0;      ///< outgoing connections that failed or broke
    std::size_t connections_opened = 0;   ///< outgoing connections made (connected, TLS done)
    std::size_t accepts_failed = 0;       ///< accepts that failed (each followed by accept_retry)
  };
  const Counters& counters() const;

 private:
  std::unique_ptr<tcp_detail::Impl> impl_;
};

}  // namespace rapteam::net
