#include "session.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include <boost/asio/post.hpp>
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <rapteam/net/mqtt_batch.hpp>

#include "topics.hpp"

namespace rapteam::net {

namespace {

constexpr int kNoSocket = -1;  // what mosquitto_socket() says without a connection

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

// mosquitto_loop_read calls per wake-up of a readable socket. Each reads packets until the socket
// has no more (or as many as are in flight), so one or two calls drain a burst; the bound keeps
// one busy client from holding up the others (the reactor wakes it again while bytes are left).
constexpr int kReadsPerWakeup = 16;

// How long leave() lets the DISCONNECT be written before it gives up on it.
constexpr std::chrono::seconds kLeaveWait{2};

// How often mosquitto_loop_misc runs: libmosquitto counts its keep-alive in whole seconds.
constexpr std::chrono::seconds kTick{1};

}  // namespace

MqttLink::Session::Session(boost::asio::io_context& io_context)
    : io(io_context), socket(io_context), reconnect_timer(io_context), tick_timer(io_context) {}

MqttLink::Session::~Session() {
  forget_socket();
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
  next_delay = reconnect_delay;
  connect(true);
  tick();
}

int MqttLink::Session::publish(const std::string& topic, std::string_view payload, bool retain) {
  ++requested;
  const int rc = mosquitto_publish(mosq, nullptr, topic.c_str(), static_cast<int>(payload.size()),
                                   payload.data(), kQos, retain);
  if (rc != MOSQ_ERR_SUCCESS)
    --requested;
  return rc;
}

void MqttLink::Session::flush() {
  flush_posted = false;
  if (outbox_frames == 0 || !open)
    return;
  auto box = std::move(outbox);
  outbox.clear();
  outbox_frames = 0;
  for (auto& [to, frames] : box) {
    const std::string topic = mqtt::inbox_topic(prefix, to, local);
    for (const std::string& payload : mqtt::pack(std::move(frames), max_payload_bytes)) {
      const int rc = publish(topic, payload, false);
      if (rc == MOSQ_ERR_SUCCESS) {
        ++link->published_;
      } else {
        link->log_.write(LogLevel::Warning, local,
                         "mqtt: could not publish to " + topic + ": " + mosquitto_strerror(rc));
      }
    }
  }
  watch();  // what the socket did not take at once is written when it is writable
}

void MqttLink::Session::schedule_flush() {
  if (flush_posted)
    return;
  flush_posted = true;
  boost::asio::post(io, [self = shared_from_this()] { self->flush(); });
}

std::uint64_t MqttLink::Session::unacknowledged() const {
  return (requested > acknowledged ? requested - acknowledged : 0) + outbox_frames;
}

// --- driving the client ----------------------------------------------------------------------

void MqttLink::Session::connect(bool first) {
  if (!open)
    return;
  // Connecting does not block on the broker (a host name is resolved here, though: on the
  // io_context's thread); the TCP and TLS handshakes finish as the socket becomes ready.
  errno = 0;
  const int rc = first ? mosquitto_connect_async(mosq, host.c_str(), port, keepalive_seconds)
                       : mosquitto_reconnect_async(mosq);
  const int error = errno;
  if (rc != MOSQ_ERR_SUCCESS || mosquitto_socket(mosq) == kNoSocket) {
    lost(rc, error);
    return;
  }
  watch();
}

void MqttLink::Session::watch() {
  if (!open)
    return;
  const int fd = mosquitto_socket(mosq);
  if (fd == kNoSocket)
    return;  // between a loss and the next attempt
  if (fd != watched_fd) {
    forget_socket();
    // The reactor gets a duplicate, which this session closes: libmosquitto closes its own
    // descriptor when a connection ends, and the number may be reused at once.
    const int copy = ::fcntl(fd, F_DUPFD_CLOEXEC, 0);
    boost::system::error_code ec;
    if (copy >= 0)
      socket.assign(copy, ec);
    if (copy < 0 || ec) {
      const int error = copy < 0 ? errno : ec.value();
      if (copy >= 0)
        ::close(copy);
      // Without a watched socket nothing would ever read it: give it up and try again later.
      last_error = std::string("cannot watch the socket: ") + std::strerror(error);
      mosquitto_disconnect(mosq);
      lost(MOSQ_ERR_ERRNO, error);
      return;
    }
    watched_fd = fd;
  }
  const unsigned current = generation;
  if (!reading) {
    reading = true;
    socket.async_wait(boost::asio::posix::stream_descriptor::wait_read,
                      [self = shared_from_this(), current](const boost::system::error_code& ec) {
                        self->ready(false, current, ec);
                      });
  }
  if (!writing && mosquitto_want_write(mosq)) {
    writing = true;
    socket.async_wait(boost::asio::posix::stream_descriptor::wait_write,
                      [self = shared_from_this(), current](const boost::system::error_code& ec) {
                        self->ready(true, current, ec);
                      });
  }
}

void MqttLink::Session::ready(bool writable, unsigned current,
                              const boost::system::error_code& ec) {
  if (current != generation)
    return;  // a wait on an earlier socket, cancelled
  (writable ? writing : reading) = false;
  if (ec || !open)
    return;
  int rc = MOSQ_ERR_SUCCESS;
  int error = 0;
  // Reading also takes the TLS handshake a step further (mosquitto_loop_read does that while it
  // is under way, whichever way the socket is ready), so a writable socket is read too until
  // the broker accepted the client.
  if (!writable || (tls && !connected)) {
    for (int i = 0; i < kReadsPerWakeup; ++i) {
      errno = 0;
      rc = mosquitto_loop_read(mosq, 1);
      error = errno;
      // libmosquitto reads until a read would block (EAGAIN), unless it stopped at its count.
      if (rc != MOSQ_ERR_SUCCESS || error == EAGAIN || mosquitto_socket(mosq) != watched_fd)
        break;
    }
  }
  // What the packets read queued (acknowledgements, the messages the broker's acknowledgements
  // let out of libmosquitto's queue) is written now, without a wait for the socket.
  if (rc == MOSQ_ERR_SUCCESS && mosquitto_socket(mosq) == watched_fd &&
      (writable || mosquitto_want_write(mosq))) {
    errno = 0;
    rc = mosquitto_loop_write(mosq, 1);
    error = errno;
  }
  settle(rc, error);
}

void MqttLink::Session::settle(int rc, int error) {
  deliver_received();
  if (!open)
    return;  // a handler closed the proxy
  if (rc != MOSQ_ERR_SUCCESS || mosquitto_socket(mosq) == kNoSocket) {
    lost(rc, error);
    return;
  }
  watch();
}

void MqttLink::Session::deliver_received() {
  if (received.empty())
    return;
  std::vector<Received> now;
  now.swap(received);
  for (Received& r : now) {
    if (!open)
      return;
    link->deliver(*this, r.topic, r.payload);
  }
  if (received.empty()) {  // keep the capacity for the next wake-up
    now.clear();
    received.swap(now);
  }
}

void MqttLink::Session::lost(int rc, int error) {
  forget_socket();
  const bool was_connected = connected;
  connected = false;
  if (!open || leaving || refused)
    return;  // closed, leaving, or the refusal was reported where it was learnt
  std::string reason = rc == MOSQ_ERR_ERRNO     ? std::strerror(error)
                       : rc == MOSQ_ERR_SUCCESS ? "the connection closed"
                                                : mosquitto_strerror(rc);
  if (!last_error.empty())
    reason += " (" + last_error + ")";
  last_error.clear();
  if (fatal(rc, error)) {
    refused = true;
    report(MqttConnection::State::Refused, "cannot connect to the broker: " + reason);
    return;
  }
  if (was_connected)
    next_delay = reconnect_delay;  // a new outage: start the back-off again
  report(MqttConnection::State::Connecting,
         (was_connected ? "lost the connection to the broker: " : "cannot reach the broker: ") +
             reason);
  reconnect_timer.expires_after(next_delay);
  reconnect_timer.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
    if (!ec)
      self->connect(false);
  });
  next_delay = std::min(next_delay * 2, reconnect_delay_max);
}

void MqttLink::Session::forget_socket() {
  if (socket.is_open()) {
    boost::system::error_code ignored;
    socket.close(ignored);  // the duplicate; libmosquitto closes its own
  }
  watched_fd = -1;
  ++generation;
  reading = false;
  writing = false;
}

void MqttLink::Session::tick() {
  tick_timer.expires_after(kTick);
  tick_timer.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
    if (ec || !self->open)
      return;
    if (mosquitto_socket(self->mosq) != kNoSocket) {
      // Sends the PINGREQ when the connection was quiet, or ends a connection whose PINGRESP
      // never came.
      errno = 0;
      const int rc = mosquitto_loop_misc(self->mosq);
      self->settle(rc, errno);
    }
    if (self->open)
      self->tick();
  });
}

template <typename Done>
void MqttLink::Session::pump(std::chrono::steady_clock::time_point deadline, Done done) {
  using namespace std::chrono;
  while (!done()) {
    const int fd = mosquitto_socket(mosq);
    const auto now = steady_clock::now();
    if (fd == kNoSocket || now >= deadline)
      return;
    const auto wait =
        std::min<milliseconds::rep>(duration_cast<milliseconds>(deadline - now).count() + 1, 100);
    pollfd p{fd, static_cast<short>(POLLIN | (mosquitto_want_write(mosq) ? POLLOUT : 0)), 0};
    const int n = ::poll(&p, 1, static_cast<int>(wait));
    if (n < 0 && errno != EINTR)
      return;
    if (n <= 0)
      continue;
    int rc = MOSQ_ERR_SUCCESS;
    if ((p.revents & (POLLIN | POLLERR | POLLHUP)) != 0)
      rc = mosquitto_loop_read(mosq, 1);
    if (rc == MOSQ_ERR_SUCCESS && mosquitto_socket(mosq) != kNoSocket && (p.revents & POLLOUT) != 0)
      rc = mosquitto_loop_write(mosq, 1);
    if (rc != MOSQ_ERR_SUCCESS)
      return;  // the connection ended
  }
}

void MqttLink::Session::leave(std::chrono::milliseconds timeout) {
  open = false;
  reconnect_timer.cancel();
  tick_timer.cancel();
  // "left" replaces the retained status; it and every frame published before it are safe at the
  // broker once acknowledged.
  if (publish(status_topic, mqtt::kLeft, true) == MOSQ_ERR_SUCCESS)
    pump(std::chrono::steady_clock::now() + timeout,
         [&] { return !connected || acknowledged >= requested; });
  // The DISCONNECT (written at once if the socket takes it; libmosquitto closes the socket once
  // it is written) makes the broker drop the will: without it the broker would take the
  // closing socket for a failure and tell the teammates so.
  leaving = true;
  if (mosquitto_socket(mosq) != kNoSocket && mosquitto_disconnect(mosq) == MOSQ_ERR_SUCCESS)
    pump(std::chrono::steady_clock::now() + kLeaveWait, [] { return false; });
  forget_socket();
  received.clear();
  outbox.clear();
  outbox_frames = 0;
}

void MqttLink::Session::report(MqttConnection::State state, std::string reason) {
  if (state == MqttConnection::State::Connecting && reason == last_reason)
    return;  // one line per outage, not one per attempt
  last_reason = state == MqttConnection::State::Connected ? std::string() : reason;
  boost::asio::post(io, [self = shared_from_this(), state, reason = std::move(reason)] {
    if (self->open)
      self->link->connection_changed(*self, {state, reason});
  });
}

// --- libmosquitto's callbacks: record, act once the loop call returned -----------------------

void MqttLink::Session::on_connect(mosquitto* mosq, void* user, int rc) {
  auto& s = *static_cast<Session*>(user);
  if (rc != 0) {
    // Credentials, a client id or an ACL on the will do not fix themselves: stop retrying.
    s.refused = true;
    mosquitto_disconnect(mosq);
    s.report(MqttConnection::State::Refused, std::string("the broker refused the connection: ") +
                                                 mosquitto_connack_string(rc) + " (CONNACK " +
                                                 std::to_string(rc) + ")");
    return;
  }
  s.publish(s.status_topic, mqtt::kOnline, true);
  s.connected = true;
  s.next_delay = s.reconnect_delay;
  // Subscribed again on every connection: a broker that lost the persistent session (restarted
  // without persistence) would otherwise deliver nothing. The link is Connected once the broker
  // acknowledged both subscriptions (on_subscribe): from then on frames sent to it arrive.
  char* filters[] = {s.inbox_filter.data(), s.status_filter.data()};
  int mid = 0;
  if (mosquitto_subscribe_multiple(mosq, &mid, 2, filters, kQos, 0, nullptr) == MOSQ_ERR_SUCCESS)
    s.subscribe_mid = mid;
}

void MqttLink::Session::on_disconnect(mosquitto*, void* user, int) {
  static_cast<Session*>(user)->connected = false;
}

void MqttLink::Session::on_publish(mosquitto*, void* user, int) {
  ++static_cast<Session*>(user)->acknowledged;
}

void MqttLink::Session::on_message(mosquitto*, void* user, const mosquitto_message* message) {
  auto& s = *static_cast<Session*>(user);
  s.received.push_back(
      {message->topic, std::string(static_cast<const char*>(message->payload),
                                   static_cast<std::size_t>(message->payloadlen))});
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
  static_cast<Session*>(user)->last_error = text;  // e.g. an OpenSSL error: part of a reason
}

}  // namespace rapteam::net
