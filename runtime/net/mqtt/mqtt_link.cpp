#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <mosquitto.h>

#include <rapteam/net/mqtt_batch.hpp>
#include <rapteam/net/mqtt_link.hpp>
#include <rapteam/wire/codec.hpp>

#include "session.hpp"
#include "topics.hpp"

namespace rapteam::net {

namespace {

// libmosquitto wants mosquitto_lib_init() once per process before any client exists, and it is
// not thread-safe; a function-local static runs it exactly once. It is never cleaned up: clients
// of other links may still exist until the process ends.
void init_library_once() {
  static const bool initialised = [] {
    mosquitto_lib_init();
    return true;
  }();
  (void)initialised;
}

std::string endpoint(const MqttConfig& config) {
  return config.host + ":" + std::to_string(config.port);
}

}  // namespace

const char* to_string(MqttConnection::State state) {
  switch (state) {
    case MqttConnection::State::Connecting:
      return "connecting";
    case MqttConnection::State::Connected:
      return "connected";
    case MqttConnection::State::Refused:
      return "refused";
    case MqttConnection::State::Closed:
      return "closed";
  }
  return "?";
}

// --- the io_context's thread -----------------------------------------------------------------

MqttLink::MqttLink(boost::asio::io_context& io, MqttConfig config, LogSink& log)
    : io_(io), config_(std::move(config)), log_(log) {
  if (!mqtt::is_topic_prefix(config_.prefix))
    throw std::invalid_argument("MQTT topic prefix '" + config_.prefix +
                                "' is not one or more topic levels without wildcards");
  if (config_.client_id_prefix.empty())
    config_.client_id_prefix = config_.prefix + "/";
  init_library_once();
}

MqttLink::~MqttLink() {
  on_connection_ = nullptr;  // whatever it refers to may be gone already
  while (!sessions_.empty())
    close(sessions_.begin()->first);
}

void MqttLink::open(const RapId& local, FrameHandler on_frame, PeerHandler on_peer) {
  if (!mqtt::is_topic_level(local))
    throw std::invalid_argument("proxy id '" + local +
                                "' cannot name an MQTT topic level (empty, or has / + # or NUL)");
  if (sessions_.contains(local))
    throw std::invalid_argument("proxy '" + local + "' is already open on this MQTT link");
  const auto error = [&](const std::string& what) {
    return std::runtime_error("MQTT link for proxy '" + local + "': " + what);
  };
  if (config_.keepalive < std::chrono::seconds(5))
    throw error("a keep-alive under 5 s, which libmosquitto refuses");
  if (config_.tls) {
    for (const std::string* file :
         {&config_.tls->ca_file, &config_.tls->cert_file, &config_.tls->key_file})
      if (!file->empty() && !std::ifstream(*file))
        throw error("cannot read the TLS file '" + *file + "'");
  }

  auto session = std::make_shared<Session>(io_);
  session->link = this;
  session->local = local;
  session->prefix = config_.prefix;
  session->status_topic = mqtt::status_topic(config_.prefix, local);
  session->inbox_filter = mqtt::inbox_filter(config_.prefix, local);
  session->status_filter = mqtt::status_filter(config_.prefix);
  session->host = config_.host;
  session->port = config_.port;
  session->keepalive_seconds = static_cast<int>(config_.keepalive.count());
  session->tls = config_.tls.has_value();
  session->max_payload_bytes = config_.limits.max_frame_bytes;
  session->reconnect_delay = config_.reconnect_delay;
  session->reconnect_delay_max = std::max(config_.reconnect_delay, config_.reconnect_delay_max);
  session->on_frame = std::move(on_frame);
  session->on_peer = std::move(on_peer);

  const std::string client_id = config_.client_id_prefix + local;
  mosquitto* mosq = mosquitto_new(client_id.c_str(), /*clean_session=*/false, session.get());
  if (mosq == nullptr)
    throw error("libmosquitto could not make a client");
  session->mosq = mosq;  // destroyed with the session
  session->install_callbacks();
  mosquitto_int_option(mosq, MOSQ_OPT_PROTOCOL_VERSION, MQTT_PROTOCOL_V311);
  // Frames are small and answered at once: Nagle's algorithm would hold each for the peer's
  // delayed acknowledgement (tens of milliseconds per hop).
  mosquitto_int_option(mosq, MOSQ_OPT_TCP_NODELAY, 1);
  // QoS 1 messages on their way to the broker before libmosquitto waits for acknowledgements
  // (its default is 20): as many as the broker's max_inflight_messages (the shipped 100).
  mosquitto_int_option(mosq, MOSQ_OPT_SEND_MAXIMUM, 100);

  const auto credentials = config_.credentials.find(local);
  const std::string username =
      credentials != config_.credentials.end() ? credentials->second.username : local;
  const std::string password =
      credentials != config_.credentials.end() ? credentials->second.password : std::string();
  if (int rc = mosquitto_username_pw_set(mosq, username.c_str(),
                                         password.empty() ? nullptr : password.c_str()))
    throw error(std::string("user name and password: ") + mosquitto_strerror(rc));
  if (int rc = mosquitto_will_set(mosq, session->status_topic.c_str(),
                                  static_cast<int>(mqtt::kFailed.size()), mqtt::kFailed.data(),
                                  Session::kQos, true))
    throw error(std::string("last will: ") + mosquitto_strerror(rc));
  if (config_.tls) {
    const MqttTls& tls = *config_.tls;
    if (int rc = mosquitto_tls_set(mosq, tls.ca_file.c_str(), nullptr,
                                   tls.cert_file.empty() ? nullptr : tls.cert_file.c_str(),
                                   tls.key_file.empty() ? nullptr : tls.key_file.c_str(), nullptr))
      throw error("TLS files (CA '" + tls.ca_file + "'): " + mosquitto_strerror(rc));
    mosquitto_tls_insecure_set(mosq, tls.insecure);
  }

  // Connecting goes on in the background: open() never waits for the broker. A broker not up yet
  // is retried like a lost one.
  sessions_.emplace(local, session);
  log_.write(LogLevel::Info, local,
             "mqtt: connecting to " + endpoint(config_) + " as user '" + username +
                 "', client id '" + client_id + "'");
  session->start();
}

void MqttLink::close(const RapId& proxy) {
  const auto it = sessions_.find(proxy);
  if (it == sessions_.end())
    return;
  const RapId local = proxy;  // `proxy` may be the key erased below
  std::shared_ptr<Session> session = it->second;
  sessions_.erase(it);
  // Frames sent before close() go before "left" (a Bye among them); leave() waits, bounded, until
  // the broker has them all, and then disconnects cleanly.
  session->flush();
  session->leave(config_.leave_timeout);
  log_.write(LogLevel::Info, local, "mqtt: left " + endpoint(config_));
  if (on_connection_)
    on_connection_(local, {MqttConnection::State::Closed, {}});
}

void MqttLink::send(const wire::Frame& frame) {
  const auto it = sessions_.find(frame.from);
  if (it == sessions_.end()) {
    ++dropped_;
    log_.write(LogLevel::Warning, frame.from,
               "mqtt: dropped a frame from '" + frame.from + "', which is not open on this link");
    return;
  }
  Session& session = *it->second;
  if (!mqtt::is_topic_level(frame.to)) {
    ++dropped_;
    log_.write(
        LogLevel::Warning, frame.from,
        "mqtt: dropped a frame to '" + frame.to + "', which cannot name an MQTT topic level");
    return;
  }
  std::string bytes;
  try {
    bytes = wire::encode(frame, config_.limits);
  } catch (const wire::DecodeError& e) {
    ++dropped_;
    log_.write(LogLevel::Error, frame.from,
               "mqtt: dropped a frame to '" + frame.to + "' that cannot be encoded: " + e.what());
    return;
  }
  session.outbox[frame.to].push_back(std::move(bytes));
  ++session.outbox_frames;
  // In a handler, the turn's other frames may follow: publish when it ends. Outside (the
  // io_context not running on this thread) there is no turn to wait for.
  if (io_.get_executor().running_in_this_thread())
    session.schedule_flush();
  else
    session.flush();
}

std::uint64_t MqttLink::unacknowledged(const RapId& local) const {
  const auto it = sessions_.find(local);
  return it == sessions_.end() ? 0 : it->second->unacknowledged();
}

MqttConnection MqttLink::connection(const RapId& local) const {
  const auto it = sessions_.find(local);
  return it == sessions_.end() ? MqttConnection{} : it->second->connection;
}

void MqttLink::deliver(Session& session, const std::string& topic, const std::string& payload) {
  const RapId& local = session.local;
  const auto parsed = mqtt::parse_topic(config_.prefix, topic);
  if (!parsed) {
    ++dropped_;
    log_.write(LogLevel::Warning, local, "mqtt: dropped a message on unexpected topic " + topic);
    return;
  }
  if (parsed->kind == mqtt::Topic::Kind::Status) {
    peer_status(session, parsed->proxy, payload);
    return;
  }
  const auto drop = [&](const std::string& why) {
    ++dropped_;
    log_.write(LogLevel::Warning, local,
               "mqtt: dropped a message of " + std::to_string(payload.size()) + " bytes on " +
                   topic + ": " + why);
  };
  if (parsed->proxy != local)
    return drop("not this proxy's inbox");
  std::vector<wire::Frame> frames;
  try {
    frames = mqtt::unpack(payload, config_.limits);
  } catch (const wire::DecodeError& e) {
    return drop(std::string("malformed frame: ") + e.what());
  }
  // A message is taken whole or not at all: all its frames came from one publisher, so one that
  // is misaddressed or forged condemns the rest.
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const wire::Frame& frame = frames[i];
    const std::string which = frames.size() == 1
                                  ? "the frame"
                                  : "frame " + std::to_string(i + 1) + " of " +
                                        std::to_string(frames.size()) + " in the batch";
    if (frame.to != local)
      return drop(which + " is addressed to '" + frame.to + "'");
    // The ACL lets a client publish only under its own name: a `from` that differs is forged.
    if (frame.from != parsed->sender)
      return drop(which + " claims to be from '" + frame.from + "' but '" + parsed->sender +
                  "' published it");
  }
  for (wire::Frame& frame : frames) {
    if (!session.open || !session.on_frame)
      return;  // a handler closed the proxy
    session.on_frame(std::move(frame));
  }
}

void MqttLink::peer_status(Session& session, const RapId& peer, const std::string& status) {
  if (peer == session.local || status.empty())
    return;  // our own, or a retained status cleared by an operator
  std::optional<PeerStatus> report;
  if (status == mqtt::kFailed) {
    if (session.failed.insert(peer).second)
      report = PeerStatus::Failed;
  } else if (status == mqtt::kOnline) {
    if (session.failed.erase(peer) > 0)
      report = PeerStatus::Back;
  } else if (status != mqtt::kLeft) {
    log_.write(LogLevel::Warning, session.local,
               "mqtt: ignored status '" + status + "' of '" + peer +
                   "' (expected online, failed or left)");
    return;
  }
  if (!report)
    return;
  log_.write(*report == PeerStatus::Failed ? LogLevel::Warning : LogLevel::Info, session.local,
             "mqtt: the broker says '" + peer + "' " +
                 (*report == PeerStatus::Failed ? "failed (its last will)" : "is back online"));
  if (session.on_peer)
    session.on_peer(peer, *report);
}

void MqttLink::connection_changed(Session& session, MqttConnection connection) {
  session.connection = connection;
  switch (connection.state) {
    case MqttConnection::State::Connected:
      log_.write(LogLevel::Info, session.local, "mqtt: connected to " + endpoint(config_));
      break;
    case MqttConnection::State::Refused:
      log_.write(LogLevel::Error, session.local,
                 "mqtt: " + endpoint(config_) + ": " + connection.reason);
      break;
    case MqttConnection::State::Connecting:
      log_.write(LogLevel::Warning, session.local,
                 "mqtt: " + endpoint(config_) + ": " + connection.reason + "; reconnecting");
      break;
    case MqttConnection::State::Closed:
      break;
  }
  if (on_connection_)
    on_connection_(session.local, connection);
}

}  // namespace rapteam::net
