#include "session.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "topics.hpp"

namespace rapteam::net {

namespace {

// libmosquitto's own loop gives up on these (mosquitto_loop_forever): retrying cannot help.
bool fatal(int rc, int error) {
  switch (rc) {
    case MOSQ_ERR_NOMEM:
    case MOSQ_ERR_PROTOCOL:
    case MOSQ_ERR_INVAL:
    case MOSQ_ERR_NOT_FOUND:
    case MOSQ_ERR_TLS:
    case MOSQ_ERR_PAYLOAD_SIZE:
    case MOSQ_ERR_NOT_SUPPORTED:
    case MOSQ_ERR_AUTH:
    case MOSQ_ERR_ACL_DENIED:
    case MOSQ_ERR_UNKNOWN:
    case MOSQ_ERR_EAI:
    case MOSQ_ERR_PROXY:
      return true;
    case MOSQ_ERR_ERRNO:
      return error == EPROTO;  // how a TLS failure shows through the socket layer
    default:
      return false;
  }
}

// How long one mosquitto_loop waits for the socket; a publish or stop() wakes it sooner.
constexpr int kLoopTimeoutMs = 500;

// How long stop() lets the network thread send the DISCONNECT before it ends the thread anyway.
constexpr std::chrono::seconds kLeaveWait{2};

}  // namespace

MqttLink::Session::~Session() {
  if (network.joinable())
    stop();
  if (mosq != nullptr)
    mosquitto_destroy(mosq);
}

void MqttLink::Session::install_callbacks() {
  mosquitto_connect_callback_set(mosq, on_connect);
  mosquitto_disconnect_callback_set(mosq, on_disconnect);
  mosquitto_publish_callback_set(mosq, on_publish);
  mosquitto_message_callback_set(mosq, on_message);
  mosquitto_subscribe_callback_set(mosq, on_subscribe);
  mosquitto_log_callback_set(mosq, on_log);
}

void MqttLink::Session::start() {
  // libmosquitto takes its locks only when told another thread uses the client too.
  mosquitto_threaded_set(mosq, true);
  network = std::thread([this] { run_network(); });
}

void MqttLink::Session::stop() {
  // A clean leave is the network thread's to finish: it writes the queued DISCONNECT, the
  // broker then drops the will, and the loop ends on the closed socket. Raising `stopping`
  // first would let the thread return between two loops with the DISCONNECT still queued; the
  // broker would see the socket close uncleanly and publish the will ("failed") for a proxy
  // that left.
  {
    std::lock_guard lock(mutex);
    leaving = true;
  }
  if (mosquitto_disconnect(mosq) == MOSQ_ERR_SUCCESS) {
    std::unique_lock lock(mutex);
    changed.wait_for(lock, kLeaveWait, [&] { return ended; });
  }
  {
    std::lock_guard lock(mutex);
    stopping = true;
  }
  changed.notify_all();
  if (network.joinable())
    network.join();
}

int MqttLink::Session::publish(const std::string& topic, std::string_view payload, bool retain) {
  {
    std::lock_guard lock(mutex);
    ++requested;
  }
  const int rc = mosquitto_publish(mosq, nullptr, topic.c_str(), static_cast<int>(payload.size()),
                                   payload.data(), kQos, retain);
  if (rc != MOSQ_ERR_SUCCESS) {
    std::lock_guard lock(mutex);
    --requested;
  }
  return rc;
}

std::uint64_t MqttLink::Session::unacknowledged() {
  std::lock_guard lock(mutex);
  return requested > acknowledged ? requested - acknowledged : 0;
}

// --- the network thread ----------------------------------------------------------------------

void MqttLink::Session::run_network() {
  connect_and_run();
  {
    std::lock_guard lock(mutex);
    ended = true;
  }
  changed.notify_all();
}

void MqttLink::Session::connect_and_run() {
  auto delay = reconnect_delay;
  bool first = true;
  while (true) {
    // Connecting does not block (a host name is resolved here, on this thread); the TCP and TLS
    // handshakes finish inside mosquitto_loop, whose result says how the connection ended.
    int rc = first ? mosquitto_connect_async(mosq, host.c_str(), port, keepalive_seconds)
                   : mosquitto_reconnect_async(mosq);
    first = false;
    bool was_connected = false;
    while (rc == MOSQ_ERR_SUCCESS) {
      rc = mosquitto_loop(mosq, kLoopTimeoutMs, 1);
      std::lock_guard lock(mutex);
      was_connected = was_connected || connected;
      if (stopping)
        return;
    }
    const int error = errno;
    std::string reason = rc == MOSQ_ERR_ERRNO ? std::strerror(error) : mosquitto_strerror(rc);
    {
      std::lock_guard lock(mutex);
      if (stopping || leaving || refused)
        return;  // asked to stop or to leave, or the refusal was reported where it was learnt
      if (!last_error.empty())
        reason += " (" + last_error + ")";
      last_error.clear();
    }
    if (fatal(rc, error)) {
      report(MqttConnection::State::Refused, "cannot connect to the broker: " + reason);
      return;
    }
    if (was_connected)
      delay = reconnect_delay;  // a new outage: start the back-off again
    report(MqttConnection::State::Connecting, "cannot reach the broker: " + reason);
    if (!wait_before_reconnecting(delay))
      return;
    delay = std::min(delay * 2, reconnect_delay_max);
  }
}

bool MqttLink::Session::wait_before_reconnecting(std::chrono::milliseconds delay) {
  std::unique_lock lock(mutex);
  return !changed.wait_for(lock, delay, [&] { return stopping; });
}

void MqttLink::Session::report(MqttConnection::State state, std::string reason) {
  if (state == MqttConnection::State::Connecting && reason == last_reason)
    return;  // one line per outage, not one per attempt
  last_reason = state == MqttConnection::State::Connected ? std::string() : reason;
  post([state, reason = std::move(reason)](Session& session) {
    session.link->connection_changed(session, {state, reason});
  });
}

void MqttLink::Session::on_connect(mosquitto* mosq, void* user, int rc) {
  auto& s = *static_cast<Session*>(user);
  if (rc != 0) {
    // Credentials, a client id or an ACL on the will do not fix themselves: stop retrying.
    {
      std::lock_guard lock(s.mutex);
      s.refused = true;
    }
    mosquitto_disconnect(mosq);
    s.report(MqttConnection::State::Refused, std::string("the broker refused the connection: ") +
                                                 mosquitto_connack_string(rc) + " (CONNACK " +
                                                 std::to_string(rc) + ")");
    return;
  }
  s.publish(s.status_topic, mqtt::kOnline, true);
  {
    std::lock_guard lock(s.mutex);
    s.connected = true;
  }
  // Subscribed again on every connection: a broker that lost the persistent session (restarted
  // without persistence) would otherwise deliver nothing. The link is Connected once the broker
  // acknowledged both subscriptions (on_subscribe): from then on frames sent to it arrive.
  char* filters[] = {s.inbox_filter.data(), s.status_filter.data()};
  int mid = 0;
  if (mosquitto_subscribe_multiple(mosq, &mid, 2, filters, kQos, 0, nullptr) == MOSQ_ERR_SUCCESS)
    s.subscribe_mid = mid;
}

void MqttLink::Session::on_disconnect(mosquitto*, void* user, int rc) {
  auto& s = *static_cast<Session*>(user);
  bool was_connected = false;
  {
    std::lock_guard lock(s.mutex);
    was_connected = s.connected;
    s.connected = false;
  }
  s.changed.notify_all();
  if (rc != 0 && was_connected)
    s.report(MqttConnection::State::Connecting, "lost the connection to the broker");
}

void MqttLink::Session::on_publish(mosquitto*, void* user, int) {
  auto& s = *static_cast<Session*>(user);
  {
    std::lock_guard lock(s.mutex);
    ++s.acknowledged;
  }
  s.changed.notify_all();
}

void MqttLink::Session::on_message(mosquitto*, void* user, const mosquitto_message* message) {
  auto& s = *static_cast<Session*>(user);
  std::string topic = message->topic;
  std::string payload(static_cast<const char*>(message->payload),
                      static_cast<std::size_t>(message->payloadlen));
  s.post([topic = std::move(topic), payload = std::move(payload)](Session& session) mutable {
    session.link->deliver(session, std::move(topic), std::move(payload));
  });
}

void MqttLink::Session::on_subscribe(mosquitto*, void* user, int mid, int count,
                                     const int* granted) {
  auto& s = *static_cast<Session*>(user);
  if (mid != s.subscribe_mid)
    return;
  bool refused = false;
  for (int i = 0; i < count; ++i)
    refused = refused || granted[i] > 2;  // 0x80: the broker refused a subscription
  if (refused)
    s.report(MqttConnection::State::Refused, "the broker refused the subscriptions to " +
                                                 s.inbox_filter + " and " + s.status_filter +
                                                 " (its ACL does not let this user read them)");
  else
    s.report(MqttConnection::State::Connected, {});
}

void MqttLink::Session::on_log(mosquitto*, void* user, int level, const char* text) {
  if ((level & (MOSQ_LOG_ERR | MOSQ_LOG_WARNING)) == 0)
    return;
  auto& s = *static_cast<Session*>(user);
  std::lock_guard lock(s.mutex);
  s.last_error = text;  // e.g. an OpenSSL error: part of the reason the connection ended
}

}  // namespace rapteam::net
