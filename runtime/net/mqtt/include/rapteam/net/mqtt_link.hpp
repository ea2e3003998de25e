// A Link through an MQTT broker (libmosquitto; the Mosquitto broker), for teams spread over
// machines that share a broker. Each proxy opened here is one MQTT client of its own:
//
//   client id  <client_id_prefix><proxy>        (client_id_prefix defaults to "<prefix>/")
//   inbox      <prefix>/<proxy>/inbox/<sender>  the frames <sender> sends <proxy>: one encoded
//                                               frame (wire::encode) per message, or a batch of
//                                               them (rapteam/net/mqtt_batch.hpp)
//   status     <prefix>/<proxy>/status          retained: "online", "failed" (the will), "left"
//
// The frames a proxy sends one teammate in one turn of the io_context (from a handler, and from
// the handlers ready to run after it) go in one message, a batch, published when the turn ends:
// the broker routes one message, and QoS 1 acknowledges it once each way, for all of them. A frame
// sent while the io_context is not running on the calling thread is published at once. Frames go
// with QoS 1 on a persistent session (clean_session false), so a proxy that is briefly away
// receives what was sent meanwhile once it is back. The sender's name is the last level of the
// inbox topic, which the broker's ACL lets a client write only under its own user name
// (examples/deployment/mosquitto/acl): a frame whose `from` is not that name, or whose `to` is not
// the inbox's proxy, is dropped and logged, as is a payload that does not decode.
//
// Liveness comes from the broker: every client sets the will "failed" on its status topic and
// publishes "online" once connected, and every client subscribes to the team's status topics. A
// teammate whose status becomes "failed" (it dropped off without disconnecting: killed, crashed,
// its network gone for 1.5 keep-alive periods) is reported PeerStatus::Failed to each proxy opened
// here; Back when it is "online" again (only after Failed). close() is the clean leave: it
// publishes "left", which is no failure, and waits (bounded) until the broker acknowledged it and
// every frame sent before. A status seen at start-up counts too: a teammate already "failed" is
// reported Failed; one "online" or "left" is reported nothing.
//
// Threads: none of its own. Every client's socket is watched by the io_context's reactor and
// read, written and kept alive from handlers on the io_context (session.hpp), so every handler
// (frames, peers, connection) and every log line runs on the thread that runs the io_context, one
// at a time. open(), close() and send() must be called on that thread too (or while it does not
// run). The io_context must outlive the link, and something must keep it running (a work guard):
// nothing moves while it does not run, except within close(), which runs the leaving client's
// socket itself. A host name (not an address) is resolved on the io_context's thread, blocking it
// while the resolver answers.
//
// Over ReliableTransport, turn its heartbeats off (ReliableParams::detect_failures = false: the
// will is the failure detector) and give it a first retry no sooner than a burst takes to cross
// the broker (QoS 1 already redelivers what the broker took; early retries only add load).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <boost/asio/io_context.hpp>

#include <rapteam/interfaces/log_sink.hpp>
#include <rapteam/net/link.hpp>
#include <rapteam/wire/frame.hpp>

namespace rapteam::net {

/// A proxy's user name and password at the broker (its password_file).
struct MqttCredentials {
  std::string username;
  std::string password;
};

/// TLS to the broker. The broker's certificate must be signed by `ca_file` and name the host
/// connected to (a DNS or IP subject alternative name), unless `insecure` says not to check the
/// name (never outside tests of the check itself).
struct MqttTls {
  std::string ca_file;    ///< PEM: the authority that signed the broker's certificate
  std::string cert_file;  ///< PEM: this client's certificate, when the broker asks for one
  std::string key_file;   ///< PEM: its private key (unencrypted)
  bool insecure = false;
};

/// Where the broker is and how the team's proxies use it. What `rapteam proxy` reads from its
/// configuration; every field has the default of a broker on this machine's loopback port.
struct MqttConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 1883;
  /// The team's topic prefix: one or more topic levels without wildcards, e.g. "rapteam" or
  /// "rapteam/fire-brigade". The shipped ACL is written for "rapteam".
  std::string prefix = "rapteam";
  /// Prepended to a proxy's id to make its MQTT client id; empty: prefix + "/".
  std::string client_id_prefix;
  /// Each proxy's credentials, by proxy id. A proxy not listed connects as user <proxy id> with
  /// no password (what a broker with allow_anonymous false refuses).
  std::map<RapId, MqttCredentials> credentials;
  std::optional<MqttTls> tls;
  /// MQTT keep-alive: the broker believes a silent client gone (and publishes its will) after 1.5
  /// times this. libmosquitto's smallest is 5 s. A killed process's connection closes at once.
  std::chrono::seconds keepalive{5};
  /// Waits between attempts to reach the broker after it was lost (or before it was up): from
  /// the first, doubling, to the last.
  std::chrono::milliseconds reconnect_delay{250};
  std::chrono::milliseconds reconnect_delay_max{8000};
  /// How long close() waits for the broker to take the "left" status before it disconnects.
  std::chrono::milliseconds leave_timeout{2000};
  /// The decoder's limits for frames received; frames sent over them are dropped.
  wire::Limits limits;
};

/// Where a proxy's client stands with the broker.
struct MqttConnection {
  enum class State : std::uint8_t {
    Connecting,  ///< not connected yet, or connection lost and being retried
    Connected,   ///< the broker accepted the client; frames flow
    Refused,     ///< the broker refused it (credentials, the ACL, TLS), or a setting is wrong:
                 ///< not retried
    Closed,      ///< close() was called (or the proxy was never opened)
  };
  State state = State::Closed;
  std::string reason;  ///< Refused, or Connecting after a loss: what went wrong, for people
};

const char* to_string(MqttConnection::State state);

class MqttLink final : public Link {
 public:
  using ConnectionHandler = std::function<void(const RapId& local, const MqttConnection&)>;

  /// Handlers and log lines run on `io`; `log` must outlive the link.
  MqttLink(boost::asio::io_context& io, MqttConfig config, LogSink& log);
  /// Closes every proxy still open (each publishes "left").
  ~MqttLink() override;
  MqttLink(const MqttLink&) = delete;
  MqttLink& operator=(const MqttLink&) = delete;

  /// Connects `local`'s client (in the background: open() does not wait for the broker).
  /// Throws std::invalid_argument for an id that cannot be a topic level (empty, or containing
  /// '/', '+', '#' or NUL) or a proxy already open, and std::runtime_error when libmosquitto
  /// refuses the settings (a TLS file it cannot read, ...), with the reason.
  void open(const RapId& local, FrameHandler on_frame, PeerHandler on_peer) override;
  void close(const RapId& local) override;
  /// Publishes `frame` to frame.to's inbox when this turn of the io_context ends, in one message
  /// with the other frames from frame.from to frame.to of the turn (at once when called while the
  /// io_context does not run on this thread). A frame from a proxy not open
  /// here, to an id that is not a topic level, or over the limits is dropped and logged. While
  /// the broker is away libmosquitto keeps the message and sends it on reconnection.
  void send(const wire::Frame& frame) override;

  /// Told each change of a proxy's connection (e.g. so that a program stops when the broker
  /// refuses its credentials); runs on the io_context.
  void on_connection(ConnectionHandler handler) { on_connection_ = std::move(handler); }
  /// The connection of `local` (Closed if it is not open here).
  MqttConnection connection(const RapId& local) const;

  /// What `local` sent or published (frames, batches of them, statuses) that the broker has not
  /// acknowledged yet: 0 once everything sent so far is safe at the broker (or `local` is not
  /// open).
  std::uint64_t unacknowledged(const RapId& local) const;

  /// Messages received and dropped (malformed, misaddressed, forged sender), for tests and
  /// status lines.
  std::uint64_t dropped() const { return dropped_; }

  /// MQTT messages published carrying frames (a batch counts once), for benchmarks: what the
  /// broker routed for this link.
  std::uint64_t published() const { return published_; }

  const MqttConfig& config() const { return config_; }

  struct Session;  // one proxy's client and what drives it (session.hpp)

 private:
  void deliver(Session& session, const std::string& topic, const std::string& payload);
  void peer_status(Session& session, const RapId& peer, const std::string& status);
  void connection_changed(Session& session, MqttConnection connection);

  boost::asio::io_context& io_;
  MqttConfig config_;
  LogSink& log_;
  ConnectionHandler on_connection_;
  std::map<RapId, std::shared_ptr<Session>> sessions_;
  std::uint64_t dropped_ = 0;
  std::uint64_t published_ = 0;
};

}  // namespace rapteam::net
