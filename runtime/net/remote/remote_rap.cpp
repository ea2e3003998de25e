// The proxy's side of the RAP protocol (interfaces/rap-protocol.md). The session state (the roles
// the RAP holds, the offers open) lives here, not in a connection, so that a RAP that reconnects
// within the grace period finds it in its welcome.
#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>

#include <boost/asio/ip/tcp.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/core/did_you_mean.hpp>
#include <rapteam/core/secret_compare.hpp>
#include <rapteam/core/secret_file.hpp>
#include <rapteam/net/remote_rap.hpp>

#include "connection.hpp"
#include "line_json.hpp"
#include "rap_json.hpp"
#include "ws_connection.hpp"

namespace rapteam::net {
namespace {

namespace asio = boost::asio;
using asio::ip::tcp;
using nlohmann::json;
using remote::BadMessage;
using remote::Connection;

constexpr int kProtocol = 1;
constexpr std::size_t kMaxKeyBytes = 1024;

std::string read_key(const top::RapSpec& spec) {
  try {
    return read_secret_line(spec.remote->key_file, kMaxKeyBytes);
  } catch (const SecretFileError& e) {
    if (e.problem() == SecretFileError::Problem::Unreadable) {
      throw std::runtime_error(
          fmt::format("its key file '{}' cannot be read", spec.remote->key_file));
    }
    throw std::runtime_error(
        fmt::format("its key file '{}' must hold the key (1 to {} bytes) on its first line",
                    spec.remote->key_file, kMaxKeyBytes));
  }
}

const std::vector<std::string>& request_types() {
  static const std::vector<std::string> types = {
      "hello", "answer",    "observe", "progress", "done", "give_up", "failed", "capability",
      "state", "teammates", "assign",  "drop",     "hold", "decide",  "ping"};
  return types;
}

class RemoteRap final : public RapAdapter, private Connection::Handler {
 public:
  RemoteRap(const top::RapSpec& spec, asio::io_context& io, LogSink& log,
            Executor* connection_clock)
      : id_(spec.id),
        spec_(*spec.remote),
        key_(read_key(spec)),
        io_(io),
        log_(log),
        acceptor_(io),
        ws_acceptor_(io),
        connection_clock_(connection_clock) {}

  ~RemoteRap() override {
    boost::system::error_code ignored;
    acceptor_.close(ignored);
    ws_acceptor_.close(ignored);
    for (const auto& c : connections_) {
      c->detach();
      c->close_now("the proxy stopped");
      if (c->hello_timer != 0 && hello_clock_ != nullptr) {
        hello_clock_->cancel(c->hello_timer);
      }
    }
    // Through the executor kept at attach(): the context may be gone already (the proxy that owns
    // both is being destroyed); the executor outlives every proxy on it.
    if (grace_timer_ != 0 && executor_ != nullptr) {
      executor_->cancel(grace_timer_);
    }
  }

  void attach(RapContext& context) override {
    context_ = &context;
    executor_ = &context.executor();
    hello_clock_ = connection_clock_ != nullptr ? connection_clock_ : executor_;
    listen(acceptor_, spec_.host, spec_.port, "Host", "remote RAP server");
    if (spec_.websocket_port) {
      listen(ws_acceptor_, spec_.websocket_host, *spec_.websocket_port, "WebSocketHost",
             "remote RAP WebSocket server");
    }
    // The RAP has the grace period to connect the first time, as after a disconnection.
    start_grace();
    accept(acceptor_, false);
    if (ws_acceptor_.is_open()) {
      accept(ws_acceptor_, true);
    }
  }

  void offer(OfferId offer, const RoleInfo& role) override {
    if (away_) {
      context_->answer(offer, false);  // the RAP is not there: declined at once
      return;
    }
    offers_[offer] = role;
    send({{"type", "offer"}, {"offer", offer}, {"role", remote::to_json(role)}});
  }

  void withdraw(OfferId offer) override {
    if (offers_.erase(offer) > 0) {
      send({{"type", "withdraw"}, {"offer", offer}});
    }
  }

  void assigned(const RoleInfo& role) override {
    roles_[key(role)] = role;
    send({{"type", "assigned"}, {"role", remote::to_json(role)}});
  }

  void revoked(const RoleInfo& role, RevokeReason reason) override {
    if (reason != RevokeReason::PartnerLost) {
      roles_.erase(key(role));
    }
    send({{"type", "revoked"},
          {"role", remote::to_json(role)},
          {"reason", remote::revoke_reason_name(reason)}});
  }

  void teammate_free(const RapId& teammate, const std::vector<RoleRef>& roles) override {
    json refs = json::array();
    for (const RoleRef& r : roles) {
      refs.push_back(remote::to_json(r));
    }
    send({{"type", "teammate_free"}, {"teammate", teammate}, {"roles", refs}});
  }

 private:
  using RoleKey = std::pair<RoleKind, RoleRef>;
  static RoleKey key(const RoleInfo& role) { return {role.kind, role.role}; }

  void listen(tcp::acceptor& acceptor, const std::string& host, std::uint16_t port,
              const char* attribute, const char* what) {
    boost::system::error_code ec;
    const auto address = asio::ip::make_address(host, ec);
    if (ec) {
      throw std::runtime_error(
          fmt::format("<RemoteRap {}=\"{}\">: not an IP address", attribute, host));
    }
    const tcp::endpoint where(address, port);
    acceptor.open(where.protocol());
    acceptor.set_option(tcp::acceptor::reuse_address(true));
    acceptor.bind(where, ec);
    if (ec) {
      throw std::runtime_error(
          fmt::format("the {} cannot listen on {}:{}: {}", what, host, port, ec.message()));
    }
    acceptor.listen();
    const auto local = acceptor.local_endpoint();
    log_.write(
        LogLevel::Info, id_,
        fmt::format("{} listening on {}:{}", what, local.address().to_string(), local.port()));
  }

  void accept(tcp::acceptor& acceptor, bool websocket) {
    acceptor.async_accept(
        [this, &acceptor, websocket](const boost::system::error_code& ec, tcp::socket socket) {
          if (ec == asio::error::operation_aborted || !acceptor.is_open()) {
            return;
          }
          if (!ec) {
            admit(std::move(socket), websocket);
          }
          accept(acceptor, websocket);
        });
  }

  /// A new connection: closed at once when too many await their hello already (each costs a
  /// socket and a buffer, and none has shown it knows the key), else given the hello deadline.
  void admit(tcp::socket socket, bool websocket) {
    const auto awaiting = static_cast<std::size_t>(
        std::count_if(connections_.begin(), connections_.end(),
                      [](const std::shared_ptr<Connection>& c) { return !c->welcomed; }));
    if (awaiting >= spec_.max_awaiting_hello) {
      log_.write(LogLevel::Warning, id_,
                 fmt::format("remote RAP connection from {} closed at once: {} connection(s) "
                             "await their hello already, the most allowed",
                             remote::peer_of(socket), awaiting));
      boost::system::error_code ignored;
      socket.close(ignored);
      return;
    }
    Connection::Handler& handler = *this;
    auto c = websocket
                 ? remote::make_ws_connection(std::move(socket), limits_.max_line_bytes,
                                              spec_.hello_deadline, handler)
                 : remote::make_tcp_connection(std::move(socket), limits_.max_line_bytes, handler);
    connections_.insert(c);
    c->hello_timer = hello_clock_->schedule_after(
        spec_.hello_deadline, [this, weak = std::weak_ptr<Connection>(c)] {
          const auto late = weak.lock();
          if (!late) {
            return;
          }
          late->hello_timer = 0;
          if (late->welcomed) {
            return;
          }
          const std::string reason =
              fmt::format("no hello within {}", format_duration(spec_.hello_deadline));
          log_.write(LogLevel::Warning, id_,
                     fmt::format("remote RAP connection from {} closed: {}", late->peer(), reason));
          send_to(*late, {{"type", "error"}, {"re", nullptr}, {"reason", reason}});
          late->close_after_sending(reason);
        });
    c->start();
  }

  /// A message to the welcomed RAP, numbered; nothing when none is connected (the session state
  /// keeps what it must learn on reconnecting).
  void send(json message) {
    if (current_ != nullptr) {
      send_to(*current_, std::move(message));
    }
  }
  static void send_to(Connection& c, json message) {
    message["id"] = c.next_id();
    c.send(message.dump(-1, ' ', false, json::error_handler_t::replace));
  }
  static void reply(Connection& c, const json& request, json message) {
    const auto id = request.find("id");
    message["re"] = id != request.end() && id->is_number_unsigned() ? *id : json(nullptr);
    send_to(c, std::move(message));
  }
  static void ok(Connection& c, const json& request) { reply(c, request, {{"type", "ok"}}); }
  static void error(Connection& c, const json& request, const std::string& reason) {
    reply(c, request, {{"type", "error"}, {"reason", reason}});
  }

  void on_line(Connection& c, std::string_view line) override {
    c.last_heard = executor_->now();
    std::string why;
    auto message = remote::parse_line(line, limits_, why);
    if (!message) {
      log_.write(LogLevel::Warning, id_,
                 fmt::format("remote RAP connection from {} closed: a malformed line ({})",
                             c.peer(), why));
      c.close_now("a malformed line");
      return;
    }
    try {
      handle(c, *message);
    } catch (const BadMessage& e) {
      error(c, *message, e.what());
    }
  }

  void handle(Connection& c, const json& m) {
    const auto id = m.find("id");
    if (id == m.end() || !id->is_number_unsigned()) {
      throw BadMessage("the field 'id' must be an integer of 0 or more");
    }
    const std::string& type = remote::string_field(m, "type");
    if (type == "hello") {
      hello(c, m);
      return;
    }
    if (std::find(request_types().begin(), request_types().end(), type) == request_types().end()) {
      const auto best = did_you_mean(type, request_types());
      throw BadMessage(fmt::format("unknown message type '{}'{}", type,
                                   best ? fmt::format("; did you mean '{}'?", *best) : ""));
    }
    if (!c.welcomed) {
      throw BadMessage("say hello first");
    }
    if (type == "ping") {
      reply(c, m, {{"type", "pong"}});
    } else if (type == "answer") {
      const OfferId offer = remote::unsigned_field(m, "offer");
      const bool accept = remote::bool_field(m, "accept");
      if (offers_.erase(offer) == 0) {
        throw BadMessage(
            fmt::format("no offer {} is open (answered already, withdrawn, or never made)", offer));
      }
      context_->answer(offer, accept);
      ok(c, m);
    } else if (type == "observe") {
      context_->observe(remote::belief_field(m, "belief"));
      ok(c, m);
    } else if (type == "progress") {
      const RoleRef role = held_domain_role(m);
      const double fraction = remote::number_field(m, "fraction");
      if (!(fraction >= 0.0 && fraction <= 1.0)) {
        throw BadMessage(fmt::format("the fraction must be from 0 to 1; found {}", fraction));
      }
      context_->progress(role, fraction);
      ok(c, m);
    } else if (type == "done") {
      const RoleRef role = held_domain_role(m);
      roles_.erase({RoleKind::Domain, role});
      context_->done(role);
      ok(c, m);
    } else if (type == "give_up") {
      const RoleRef role = held_domain_role(m);
      std::string reason = m.contains("reason") ? remote::string_field(m, "reason") : "";
      roles_.erase({RoleKind::Domain, role});
      context_->give_up(role, std::move(reason));
      ok(c, m);
    } else if (type == "failed") {
      std::string reason = m.contains("reason") ? remote::string_field(m, "reason") : "";
      roles_.clear();
      offers_.clear();
      context_->failed(reason.empty() ? "its remote RAP said it failed" : std::move(reason));
      ok(c, m);
    } else if (type == "capability") {
      const std::string& name = remote::string_field(m, "capability");
      const double value = remote::number_field(m, "value");
      if (!(value >= 0.0 && value <= 1.0)) {
        throw BadMessage(fmt::format("a capability is from 0 to 1; found {}", value));
      }
      context_->report_capability(name, value);
      ok(c, m);
    } else if (type == "state") {
      context_->report_state(remote::fields_field(m, "fields"));
      ok(c, m);
    } else if (type == "teammates") {
      json mates = json::array();
      for (const TeammateView& v : context_->teammates(remote::role_field(m, "role"))) {
        if (mates.size() < limits_.max_items) {
          mates.push_back(remote::to_json(v));
        }
      }
      reply(c, m, {{"type", "teammates"}, {"teammates", mates}});
    } else if (type == "assign") {
      const RoleRef role = held_allocation_role(m);
      context_->assign(role, remote::string_field(m, "rap"));
      ok(c, m);
    } else if (type == "drop") {
      const RoleRef role = held_allocation_role(m);
      roles_.erase({RoleKind::Allocation, role});
      context_->drop(role);
      ok(c, m);
    } else if (type == "hold") {
      held_allocation_role(m);
      ok(c, m);
    } else if (type == "decide") {
      decide(c, m);
    }
  }

  RoleRef held_domain_role(const json& m) {
    RoleRef role = remote::role_field(m, "role");
    if (!roles_.contains({RoleKind::Domain, role})) {
      throw BadMessage(fmt::format("RAP '{}' does not hold the role {}", id_, role.str()));
    }
    return role;
  }

  RoleRef held_allocation_role(const json& m) {
    RoleRef role = remote::role_field(m, "role");
    if (!roles_.contains({RoleKind::Allocation, role})) {
      throw BadMessage(fmt::format("RAP '{}' holds no allocation role for {}", id_, role.str()));
    }
    return role;
  }

  void decide(Connection& c, const json& m) {
    const std::string& plan = remote::string_field(m, "plan");
    const auto end_field = m.find("end");
    std::optional<Termination> end;
    if (end_field != m.end() && !end_field->is_null()) {
      if (!end_field->is_string() ||
          !(end = parse_termination(end_field->get_ref<const std::string&>()))) {
        throw BadMessage(
            "the field 'end' must be null, \"achieved\", \"unachievable\" or \"irrelevant\"");
      }
    }
    bool holds = false;
    for (auto it = roles_.begin(); it != roles_.end();) {
      if (it->first.first == RoleKind::MetaReasoning && it->first.second.plan == plan) {
        holds = true;
        it = roles_.erase(it);
      } else {
        ++it;
      }
    }
    if (!holds) {
      throw BadMessage(
          fmt::format("RAP '{}' holds no meta-reasoning role of plan '{}'", id_, plan));
    }
    context_->decide(plan, end);
    ok(c, m);
  }

  void hello(Connection& c, const json& m) {
    if (c.welcomed) {
      throw BadMessage("this connection said hello already");
    }
    auto refuse = [&](const std::string& reason) {
      log_.write(LogLevel::Warning, id_,
                 fmt::format("remote RAP connection from {} refused: {}", c.peer(), reason));
      error(c, m, "refused: " + reason);
      c.close_after_sending("refused");
    };
    const auto protocol = m.find("protocol");
    if (protocol == m.end() || !protocol->is_number_integer() || *protocol != kProtocol) {
      refuse(fmt::format("protocol version {} is not spoken here; this proxy speaks {}",
                         protocol == m.end() ? std::string("(none)") : protocol->dump(),
                         kProtocol));
      return;
    }
    const auto rap = m.find("rap");
    const auto key = m.find("key");
    if (rap == m.end() || !rap->is_string() || key == m.end() || !key->is_string()) {
      refuse("a hello needs 'rap' and 'key', both strings");
      return;
    }
    if (rap->get_ref<const std::string&>() != id_) {
      refuse(fmt::format("this proxy serves RAP '{}', not '{}'", id_,
                         rap->get_ref<const std::string&>()));
      return;
    }
    const std::string& given = key->get_ref<const std::string&>();
    if (given.size() > kMaxKeyBytes || !secrets_equal(given, key_)) {
      refuse(fmt::format("wrong key for RAP '{}'", id_));
      return;
    }
    if (current_ != nullptr) {
      // One connection per RAP, but a half-open one (its RAP crashed, its network went, and TCP
      // has not noticed yet) must not keep the RAP out: a silent one gives way to the RAP that
      // proved it holds the key.
      const Duration quiet = executor_->now() - current_->last_heard;
      if (quiet < spec_.silent_after) {
        refuse(
            fmt::format("RAP '{}' is connected already (from {}, heard from {} ago); one "
                        "connection per RAP",
                        id_, current_->peer(), format_duration(quiet)));
        return;
      }
      log_.write(LogLevel::Warning, id_,
                 fmt::format("remote RAP connection from {} replaced by one from {}: silent for "
                             "{} (at least {})",
                             current_->peer(), c.peer(), format_duration(quiet),
                             format_duration(spec_.silent_after)));
      Connection* old = current_;
      current_ = nullptr;  // so that its end starts no grace period
      old->close_now("replaced by a new connection");
    }
    const bool resumed = connected_before_ && !away_;
    if (away_) {
      roles_.clear();  // given back when the grace period ended
    }
    connected_before_ = true;
    away_ = false;
    if (grace_timer_ != 0) {
      executor_->cancel(grace_timer_);
      grace_timer_ = 0;
    }
    c.welcomed = true;
    if (c.hello_timer != 0) {
      hello_clock_->cancel(c.hello_timer);
      c.hello_timer = 0;
    }
    current_ = &c;
    json roles = json::array();
    for (const auto& [k, role] : roles_) {
      roles.push_back(remote::to_json(role));
    }
    json offers = json::array();
    for (const auto& [offer, role] : offers_) {
      offers.push_back({{"offer", offer}, {"role", remote::to_json(role)}});
    }
    log_.write(LogLevel::Info, id_,
               fmt::format("remote RAP connected from {} over {}{}", c.peer(), c.carrier(),
                           resumed ? fmt::format(" (resumed: {} role(s), {} offer(s) open)",
                                                 roles.size(), offers.size())
                                   : ""));
    reply(c, m,
          {{"type", "welcome"},
           {"protocol", kProtocol},
           {"rap", id_},
           {"resumed", resumed},
           {"roles", roles},
           {"offers", offers}});
  }

  void on_closed(Connection& c, const std::string& why) override {
    std::shared_ptr<Connection> keep;
    for (const auto& p : connections_) {
      if (p.get() == &c) {
        keep = p;
      }
    }
    connections_.erase(keep);
    if (c.hello_timer != 0) {
      hello_clock_->cancel(c.hello_timer);
      c.hello_timer = 0;
    }
    if (current_ != &c) {
      return;
    }
    current_ = nullptr;
    log_.write(LogLevel::Warning, id_,
               fmt::format("remote RAP disconnected ({}): its roles are held for {}", why,
                           format_duration(spec_.grace)));
    start_grace();
  }

  void start_grace() {
    grace_timer_ = executor_->schedule_after(spec_.grace, [this] {
      grace_timer_ = 0;
      grace_ended();
    });
  }

  /// The RAP did not come (back) within the grace period: its roles go back to allocation, its
  /// open offers are declined, and so is every offer until it connects.
  void grace_ended() {
    away_ = true;
    std::size_t given_up = 0;
    for (const auto& [k, role] : roles_) {
      if (k.first == RoleKind::Domain) {
        context_->give_up(role.role, "its remote RAP did not come back within the grace period");
        ++given_up;
      } else if (k.first == RoleKind::Allocation) {
        context_->drop(role.role);
      }
    }
    roles_.clear();
    for (const auto& [offer, role] : offers_) {
      context_->answer(offer, false);
    }
    offers_.clear();
    log_.write(LogLevel::Warning, id_,
               fmt::format("remote RAP not connected after the grace period of {}: {} role(s) "
                           "given back to allocation, offers declined until it connects",
                           format_duration(spec_.grace), given_up));
  }

  RapId id_;
  top::RemoteRapSpec spec_;
  std::string key_;
  asio::io_context& io_;
  LogSink& log_;
  tcp::acceptor acceptor_;
  tcp::acceptor ws_acceptor_;  // open when the roster gives WebSocketPort
  remote::LineLimits limits_;
  RapContext* context_ = nullptr;
  Executor* executor_ = nullptr;
  // The hello deadline's clock: a network matter, so the real one where the proxy's runs faster
  // (rapteam proxy --time-scale: 5 s of team time was 8 ms at rapteam run --processes' scale).
  Executor* connection_clock_ = nullptr;
  Executor* hello_clock_ = nullptr;  // connection_clock_, else executor_
  std::set<std::shared_ptr<Connection>> connections_;
  Connection* current_ = nullptr;  // the welcomed one, if any
  std::map<RoleKey, RoleInfo> roles_;
  std::map<OfferId, RoleInfo> offers_;
  bool connected_before_ = false;
  bool away_ = false;  // the grace period ended with no RAP connected
  Executor::TimerId grace_timer_ = 0;
};

}  // namespace

std::unique_ptr<RapAdapter> make_remote_rap(const top::RapSpec& spec, asio::io_context& io,
                                            LogSink& log, Executor* connection_clock) {
  if (!spec.remote) {
    throw std::invalid_argument("RAP '" + spec.id + "' has no <RemoteRap>");
  }
  return std::make_unique<RemoteRap>(spec, io, log, connection_clock);
}

}  // namespace rapteam::net
