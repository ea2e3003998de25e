// One proxy's MQTT client (MqttLink::Session): the libmosquitto client and what drives it on the
// link's io_context, with no thread of its own. libmosquitto's socket is watched by the
// io_context's reactor (through a duplicate of its descriptor, which the session owns, so that
// the reactor never acts on a descriptor libmosquitto closed and the system gave to something
// else); when it is readable or writable the session calls mosquitto_loop_read or
// mosquitto_loop_write, a timer calls mosquitto_loop_misc (keep-alive) every second, and another
// reconnects with back-off after a loss. Publishing writes to the socket at once when it can
// (libmosquitto without threads writes from mosquitto_publish), else the writable socket finishes
// the job. This replaced a network thread per client (mosquitto_loop): a hundred threads, a
// wake-up and a hand-over through the io_context's queue per message, and locks everywhere, cost
// several times what the proxies themselves do.
//
// What libmosquitto's callbacks learn (they run inside its loop calls) is recorded, and acted on
// once the loop call returned: frames and statuses are delivered from there, connection changes
// are posted to the io_context, so that no handler ever runs inside libmosquitto (where a
// handler's close() would destroy a client libmosquitto is still using).
//
// Lifetime: the link holds the session while it is open; the handlers the session gave the
// io_context hold it too, and do nothing once it is closed.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <mosquitto.h>

#include <rapteam/net/mqtt_link.hpp>

namespace rapteam::net {

struct MqttLink::Session : std::enable_shared_from_this<MqttLink::Session> {
  static constexpr int kQos = 1;

  explicit Session(boost::asio::io_context& io);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Fixed at open().
  MqttLink* link = nullptr;  // dereferenced only while `open`
  boost::asio::io_context& io;
  RapId local;
  std::string prefix;
  std::string status_topic;
  std::string inbox_filter;
  std::string status_filter;
  std::string host;
  int port = 0;
  int keepalive_seconds = 5;
  bool tls = false;
  std::chrono::milliseconds reconnect_delay{};
  std::chrono::milliseconds reconnect_delay_max{};
  std::size_t max_payload_bytes = 0;  // of a batch: the frame limit
  mosquitto* mosq = nullptr;

  bool open = true;
  FrameHandler on_frame;
  PeerHandler on_peer;
  MqttConnection connection{MqttConnection::State::Connecting, {}};
  std::set<RapId> failed;  // teammates reported Failed and not Back since

  /// Frames sent in this turn of the io_context, encoded, by receiver, in the order sent: they go
  /// as one message per receiver (a batch) when the link flushes at the end of the turn.
  std::map<RapId, std::vector<std::string>> outbox;
  std::size_t outbox_frames = 0;
  bool flush_posted = false;

  std::uint64_t requested = 0;     // publishes handed to libmosquitto
  std::uint64_t acknowledged = 0;  // ... and acknowledged by the broker (PUBACK)
  std::uint64_t messages = 0;      // messages published carrying frames (batches and lone frames)

  /// Connects (in the background: the TCP and TLS handshakes and the CONNACK come later).
  void start();
  /// The clean leave, for close(): publishes "left", waits (bounded by `timeout`) until the broker
  /// acknowledged it and everything before, then sends the DISCONNECT and waits (bounded) until
  /// it is written, so that the broker drops the will. Runs the socket itself (poll), since the
  /// io_context is the caller's. No handler runs after it.
  void leave(std::chrono::milliseconds timeout);

  /// Publishes with QoS 1.
  int publish(const std::string& topic, std::string_view payload, bool retain);
  /// Publishes what `outbox` holds, one message per receiver (more for a batch over the limit).
  void flush();
  /// Has flush() run once the handlers the io_context has ready now have run: the end of the turn.
  void schedule_flush();
  std::uint64_t unacknowledged() const;

 private:
  void connect(bool first);
  /// Watches the current socket: for reading always, for writing while libmosquitto has bytes
  /// to write.
  void watch();
  void ready(bool writable, unsigned generation, const boost::system::error_code& ec);
  /// After a loop call: delivers what it received, then handles a loss or watches again.
  void settle(int rc, int error);
  void deliver_received();
  void lost(int rc, int error);
  void forget_socket();
  void tick();
  void report(MqttConnection::State state, std::string reason);
  /// Runs the socket with poll() until `done()` or `deadline` (or the connection ends).
  template <typename Done>
  void pump(std::chrono::steady_clock::time_point deadline, Done done);

  // The socket watched: a duplicate of libmosquitto's `watched_fd`. `generation` tells the waits
  // of an earlier socket (cancelled, completing later) from the current ones.
  boost::asio::posix::stream_descriptor socket;
  int watched_fd = -1;
  unsigned generation = 0;
  bool reading = false;
  bool writing = false;
  boost::asio::steady_timer reconnect_timer;
  boost::asio::steady_timer tick_timer;
  std::chrono::milliseconds next_delay{};

  // Learnt inside libmosquitto's calls.
  struct Received {
    std::string topic;
    std::string payload;
  };
  std::vector<Received> received;
  bool connected = false;   // between an accepted CONNACK and the next loss
  bool refused = false;     // the broker refused the client: not retried
  bool leaving = false;     // leave() sent the DISCONNECT: the end is no loss
  int subscribe_mid = -1;   // the SUBSCRIBE of the current connection
  std::string last_error;   // libmosquitto's last error or warning log line
  std::string last_reason;  // the last reason reported while Connecting (each is said once)

  // libmosquitto's callbacks; `user` is the Session.
  static void on_connect(mosquitto* mosq, void* user, int rc);
  static void on_disconnect(mosquitto* mosq, void* user, int rc);
  static void on_publish(mosquitto* mosq, void* user, int mid);
  static void on_message(mosquitto* mosq, void* user, const mosquitto_message* message);
  static void on_subscribe(mosquitto* mosq, void* user, int mid, int count, const int* granted);
  static void on_log(mosquitto* mosq, void* user, int level, const char* text);

 public:
  /// Sets the callbacks above on `mosq` (made with this session as its user pointer).
  void install_callbacks();
};

}  // namespace rapteam::net
