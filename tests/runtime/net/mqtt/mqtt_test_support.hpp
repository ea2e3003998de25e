// What the MQTT tests share: a broker with the team's users, the io_context loop bounded by a
// deadline, a log that records, and a raw MQTT client that does what a proxy's link would never
// do (read another's inbox, publish garbage), to show what the broker and the link stop.
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <mosquitto.h>

#include <rapteam/interfaces/log_sink.hpp>
#include <rapteam/net/mqtt_link.hpp>
#include <rapteam/net/testing/mosquitto_broker.hpp>
#include <rapteam/wire/codec.hpp>
#include <rapteam/wire/frame.hpp>

namespace rapteam::net::mqtt_test {

using namespace std::chrono_literals;

/// Every test bounds its waits by this, generously: the machine may be loaded.
inline constexpr auto kPatience = 30s;

inline const std::vector<testing::BrokerUser>& team_users() {
  static const std::vector<testing::BrokerUser> users = {
      {"alpha", "alpha-secret"}, {"bravo", "bravo-secret"}, {"charlie", "charlie-secret"}};
  return users;
}

/// The link's configuration for the team above, on `port`.
inline MqttConfig team_config(std::uint16_t port) {
  MqttConfig config;
  config.port = port;
  for (const auto& user : team_users())
    config.credentials[user.name] = {user.name, user.password};
  return config;
}

/// Runs `io` until `done()` or the deadline; whether `done()` came true. The handlers
/// libmosquitto's threads post wait in `io` between calls (an io_context stops when its work guard
/// goes: restart).
template <typename Done>
bool run_until(boost::asio::io_context& io, Done done,
               std::chrono::milliseconds patience = kPatience) {
  io.restart();
  auto work = boost::asio::make_work_guard(io);
  const auto deadline = std::chrono::steady_clock::now() + patience;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline)
      return false;
    io.run_for(5ms);
  }
  return true;
}

class RecordingLog final : public LogSink {
 public:
  struct Line {
    LogLevel level;
    std::string proxy;
    std::string text;
  };
  void write(LogLevel level, std::string_view proxy, std::string_view text) override {
    lines.push_back({level, std::string(proxy), std::string(text)});
  }
  /// The first line of `proxy` containing `part`, or nullptr.
  const Line* find(std::string_view proxy, std::string_view part) const {
    for (const auto& line : lines)
      if (line.proxy == proxy && line.text.find(part) != std::string::npos)
        return &line;
    return nullptr;
  }
  std::string all() const {
    std::string out;
    for (const auto& line : lines)
      out += line.proxy + ": " + line.text + "\n";
    return out;
  }
  std::vector<Line> lines;
};

/// A Data frame from `from` to `to` numbered `seq`, carrying a RoleProgress.
inline wire::Frame data_frame(const RapId& from, const RapId& to, std::uint64_t seq) {
  wire::Frame frame;
  frame.kind = wire::FrameKind::Data;
  frame.from = from;
  frame.to = to;
  frame.incarnation = 7;
  frame.seq = seq;
  frame.message = Message{from, to,
                          msg::RoleProgress{"Fight Fire[location=b3]", "Primary", from,
                                            static_cast<double>(seq) / 100.0, false}};
  return frame;
}

/// What a test compares of a frame, readable in a failure: its header and, for the RoleProgress
/// data_frame() carries, the progress.
inline std::string summary(const wire::Frame& frame) {
  std::string out = std::to_string(static_cast<int>(frame.kind)) + " " + frame.from + "->" +
                    frame.to + " inc " + std::to_string(frame.incarnation) + " seq " +
                    std::to_string(frame.seq) + " ack " + std::to_string(frame.ack);
  if (frame.message) {
    out += " " + std::string(to_string(frame.message->type()));
    if (const auto* p = std::get_if<msg::RoleProgress>(&frame.message->body))
      out += " " + p->plan + "/" + p->label + " " + p->holder + " " + std::to_string(p->progress);
  }
  return out;
}

/// A bare libmosquitto client on its own network thread, for what the link would never do.
class RawClient {
 public:
  RawClient(std::uint16_t port, const std::string& client_id, const std::string& username,
            const std::string& password) {
    mosquitto_lib_init();
    mosq_ = mosquitto_new(client_id.c_str(), true, this);
    mosquitto_int_option(mosq_, MOSQ_OPT_PROTOCOL_VERSION, MQTT_PROTOCOL_V311);
    mosquitto_username_pw_set(mosq_, username.c_str(), password.c_str());
    mosquitto_connect_callback_set(mosq_, [](mosquitto*, void* self, int rc) {
      static_cast<RawClient*>(self)->note([&](RawClient& c) { c.connack_ = rc; });
    });
    mosquitto_subscribe_callback_set(mosq_, [](mosquitto*, void* self, int, int, const int*) {
      static_cast<RawClient*>(self)->note([](RawClient& c) { ++c.subacks_; });
    });
    mosquitto_publish_callback_set(mosq_, [](mosquitto*, void* self, int) {
      static_cast<RawClient*>(self)->note([](RawClient& c) { ++c.pubacks_; });
    });
    mosquitto_message_callback_set(mosq_, [](mosquitto*, void* self, const mosquitto_message* m) {
      std::string payload(static_cast<const char*>(m->payload),
                          static_cast<std::size_t>(m->payloadlen));
      std::string topic = m->topic;
      static_cast<RawClient*>(self)->note(
          [&](RawClient& c) { c.received_.emplace_back(std::move(topic), std::move(payload)); });
    });
    mosquitto_connect(mosq_, "127.0.0.1", port, 10);
    mosquitto_loop_start(mosq_);
  }
  ~RawClient() {
    mosquitto_disconnect(mosq_);
    mosquitto_loop_stop(mosq_, false);
    mosquitto_destroy(mosq_);
  }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  /// The CONNACK code (0: accepted), or -1 if none came within the patience.
  int wait_connected() {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, kPatience, [&] { return connack_ >= 0; });
    return connack_;
  }
  /// Subscribes with QoS 1 and waits for the SUBACK.
  bool subscribe(const std::string& filter) {
    const int before = count([](const RawClient& c) { return c.subacks_; });
    mosquitto_subscribe(mosq_, nullptr, filter.c_str(), 1);
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, kPatience, [&] { return subacks_ > before; });
  }
  /// Publishes with QoS 1 and waits for the PUBACK (the broker took it, whether or not its ACL
  /// lets anyone have it: MQTT 3.1.1 has no way to say no).
  bool publish(const std::string& topic, std::string_view payload) {
    const int before = count([](const RawClient& c) { return c.pubacks_; });
    mosquitto_publish(mosq_, nullptr, topic.c_str(), static_cast<int>(payload.size()),
                      payload.data(), 1, false);
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, kPatience, [&] { return pubacks_ > before; });
  }
  /// Waits until at least `n` messages arrived; what arrived (topic, payload).
  std::vector<std::pair<std::string, std::string>> wait_received(std::size_t n) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, kPatience, [&] { return received_.size() >= n; });
    return received_;
  }

 private:
  template <typename Change>
  void note(Change change) {
    {
      std::lock_guard lock(mutex_);
      change(*this);
    }
    changed_.notify_all();
  }
  template <typename Read>
  int count(Read read) {
    std::lock_guard lock(mutex_);
    return read(*this);
  }

  mosquitto* mosq_ = nullptr;
  std::mutex mutex_;
  std::condition_variable changed_;
  int connack_ = -1;
  int subacks_ = 0;
  int pubacks_ = 0;
  std::vector<std::pair<std::string, std::string>> received_;
};

}  // namespace rapteam::net::mqtt_test
