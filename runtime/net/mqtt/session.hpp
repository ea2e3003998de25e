// One proxy's MQTT client (MqttLink::Session): the libmosquitto client, the network thread that
// connects, runs and reconnects it, and the hand-over of everything it learns to the io_context.
//
// Threads: the network thread reads only the fields fixed before it starts, and `mutex`'s fields;
// everything else belongs to the io_context's thread. libmosquitto's callbacks run on the network
// thread and post() what they learn. The link holds the session until the network thread was
// joined (stop()); handlers posted to the io_context hold it too, and do nothing once it is closed.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <thread>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <mosquitto.h>

#include <rapteam/net/mqtt_link.hpp>

namespace rapteam::net {

struct MqttLink::Session {
  static constexpr int kQos = 1;

  // Fixed before the network thread starts.
  MqttLink* link = nullptr;  // dereferenced on the io_context's thread only, while `open`
  boost::asio::io_context* io = nullptr;
  std::weak_ptr<Session> self;
  RapId local;
  std::string status_topic;
  std::string inbox_filter;
  std::string status_filter;
  std::string host;
  int port = 0;
  int keepalive_seconds = 5;
  std::chrono::milliseconds reconnect_delay{};
  std::chrono::milliseconds reconnect_delay_max{};
  mosquitto* mosq = nullptr;

  // The io_context's thread only.
  bool open = true;
  FrameHandler on_frame;
  PeerHandler on_peer;
  MqttConnection connection{MqttConnection::State::Connecting, {}};
  std::set<RapId> failed;  // teammates reported Failed and not Back since

  // Shared with the network thread, under `mutex`.
  std::mutex mutex;
  std::condition_variable changed;
  bool leaving = false;            // stop() asked for a clean DISCONNECT: sent, then the end
  bool stopping = false;           // the network thread ends at once, whatever it was doing
  bool ended = false;              // the network thread has returned
  bool connected = false;          // between a successful CONNACK and the next disconnection
  bool refused = false;            // the broker refused the client: not retried
  std::uint64_t requested = 0;     // publishes handed to libmosquitto (counted before the call)
  std::uint64_t acknowledged = 0;  // ... and acknowledged by the broker (PUBACK)
  std::string last_error;          // libmosquitto's last error or warning log line

  // The network thread only.
  int subscribe_mid = -1;   // the SUBSCRIBE of the current connection
  std::string last_reason;  // the last reason posted while Connecting (each is said once)
  std::thread network;

  ~Session();

  /// Starts the network thread: connect, run, reconnect with back-off, until stop().
  void start();
  /// Ends the network thread (disconnecting cleanly) and joins it: no callback after this.
  void stop();
  /// Sets the callbacks below on `mosq` (made with this session as its user pointer).
  void install_callbacks();

  /// Publishes with QoS 1, on any thread. Counted before the call, so that unacknowledged()
  /// never reads less than is on its way, whichever thread asks.
  int publish(const std::string& topic, std::string_view payload, bool retain);
  std::uint64_t unacknowledged();

  /// Runs `work(session)` on the io_context's thread with this session kept alive, unless it was
  /// closed by then.
  template <typename Work>
  void post(Work work) {
    auto keep = self.lock();
    if (!keep)
      return;
    boost::asio::post(*io, [keep = std::move(keep), work = std::move(work)]() mutable {
      if (keep->open)
        work(*keep);
    });
  }

 private:
  void run_network();
  void connect_and_run();
  void report(MqttConnection::State state, std::string reason);
  bool wait_before_reconnecting(std::chrono::milliseconds delay);

  // libmosquitto's callbacks, on the network thread; `user` is the Session.
  static void on_connect(mosquitto* mosq, void* user, int rc);
  static void on_disconnect(mosquitto* mosq, void* user, int rc);
  static void on_publish(mosquitto* mosq, void* user, int mid);
  static void on_message(mosquitto* mosq, void* user, const mosquitto_message* message);
  static void on_subscribe(mosquitto* mosq, void* user, int mid, int count, const int* granted);
  static void on_log(mosquitto* mosq, void* user, int level, const char* text);
};

}  // namespace rapteam::net
