// `rapteam proxy --roster TEAM.xml --plans DIR --proxy ID [--proxy ID]... --transport KIND`: runs
// proxies on the real clock (net::AsioExecutor), each with the RAP its roster entry names
// attached through the adapter registry (scripted RAPs by default, as in plan tests), until
// SIGINT or SIGTERM, --duration or --until-idle. A shutdown is clean: every proxy hands its RAP's
// roles back to the team and tells its teammates (Proxy::leave), the transport gets a moment to
// send that, and the proxies stop. Logs go to stderr as JSON lines; --json prints a status line
// per second on stdout. docs/deployment.md says how a team across machines is run with it.
//
// The transports: memory (the proxies of this process through the in-process transport), tcp
// (net::TcpLink between the roster's <Endpoint>s, mutual TLS with the keys of `rapteam keys`) and
// mqtt (net::MqttLink through the roster's <Broker>, each proxy with its <Credentials>); a network
// link is wrapped in net::ReliableTransport, one per process, which watches every teammate.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/comm/in_process_transport.hpp>
#include <rapteam/net/asio_executor.hpp>
#include <rapteam/net/mqtt_link.hpp>
#include <rapteam/net/reliable_transport.hpp>
#include <rapteam/net/remote_rap.hpp>
#include <rapteam/net/tcp_link.hpp>
#include <rapteam/net/tls_config.hpp>
#include <rapteam/proxy/proxy.hpp>
#include <rapteam/testing/plan_test_model.hpp>
#include <rapteam/testing/scripted_rap.hpp>
#include <rapteam/top/loader.hpp>

#include "commands.hpp"

namespace rapteam::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ProxyCommandOptions {
  std::string roster;
  std::vector<std::string> plans;
  std::vector<std::string> proxies;
  std::string transport = "memory";
  std::vector<std::string> senses;
  bool json = false;
  double duration = 0.0;    // 0: until a signal
  double until_idle = 0.0;  // 0: off
  double grace = 0.5;
  std::string log_level = "info";
  std::string keys;        // --transport tcp: the folder `rapteam keys` wrote
  bool plain_tcp = false;  // --plain-tcp-for-loopback-benchmarks
  double failure_time = to_seconds(net::ReliableParams{}.failure_time);
};

[[noreturn]] void usage(const std::string& message) {
  std::fprintf(stderr, "rapteam proxy: %s\n", message.c_str());
  throw CLI::RuntimeError(command::kExitUsage);
}

/// --sense AT:RAP:CLASS:ID[:FIELD=VALUE,...]: at AT seconds, RAP (run here) senses the belief.
struct Sensing {
  double at = 0.0;
  RapId rap;
  Belief belief;
};

Sensing parse_sense(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (int i = 0; i < 4; ++i) {
    const auto colon = text.find(':', start);
    if (colon == std::string::npos) {
      if (i == 3) {
        parts.push_back(text.substr(start));
        start = text.size() + 1;
        break;
      }
      usage(fmt::format("--sense '{}': expected AT:RAP:CLASS:ID[:FIELD=VALUE,...]", text));
    }
    parts.push_back(text.substr(start, colon - start));
    start = colon + 1;
  }
  Sensing s;
  try {
    std::size_t used = 0;
    s.at = std::stod(parts[0], &used);
    if (used != parts[0].size() || !(s.at >= 0.0 && s.at <= kMaxInputSeconds)) {
      throw std::invalid_argument("not a time");
    }
  } catch (const std::exception&) {
    usage(fmt::format("--sense '{}': '{}' is not a time in seconds from 0", text, parts[0]));
  }
  s.rap = parts[1];
  s.belief = Belief(parts[2], parts[3]);
  if (start <= text.size()) {
    const std::string fields = text.substr(start);
    std::size_t from = 0;
    while (from <= fields.size()) {
      const auto comma = std::min(fields.find(',', from), fields.size());
      const std::string field = fields.substr(from, comma - from);
      const auto eq = field.find('=');
      if (eq == std::string::npos || eq == 0) {
        usage(fmt::format("--sense '{}': '{}' is not FIELD=VALUE", text, field));
      }
      s.belief.set(field.substr(0, eq), *testing::field_value(field.substr(eq + 1), ""));
      from = comma + 1;
    }
  }
  return s;
}

/// Log lines as JSON objects on stderr, one per line: {"time", "level", "proxy", "message"}.
class JsonLog final : public LogSink {
 public:
  JsonLog(const Executor& clock, LogLevel least) : clock_(clock), least_(least) {}
  void write(LogLevel level, std::string_view proxy, std::string_view text) override {
    if (level < least_) {
      return;
    }
    static constexpr const char* names[] = {"debug", "info", "warning", "error"};
    const json line = {{"time", to_seconds(clock_.now())},
                       {"level", names[static_cast<int>(level)]},
                       {"proxy", proxy},
                       {"message", text}};
    std::fprintf(stderr, "%s\n", line.dump().c_str());
    std::fflush(stderr);
  }

 private:
  const Executor& clock_;
  LogLevel least_;
};

/// A transport seen through one proxy's eyes: what it sent and received, counted, and what its
/// transport said of its peers, passed on. Every proxy of the process gets its own.
class CountingTransport final : public Transport {
 public:
  explicit CountingTransport(Transport& inner) : inner_(inner) {}
  void attach(const RapId& proxy, Handler handler) override {
    inner_.attach(proxy, [this, h = std::move(handler)](Message message) {
      ++received_;
      h(std::move(message));
    });
  }
  void detach(const RapId& proxy) override { inner_.detach(proxy); }
  void send(Message message) override {
    ++sent_;
    inner_.send(std::move(message));
  }
  void on_peer_status(const RapId& proxy, PeerHandler handler) override {
    inner_.on_peer_status(proxy, std::move(handler));
  }
  std::uint64_t sent() const { return sent_; }
  std::uint64_t received() const { return received_; }

 private:
  Transport& inner_;
  std::uint64_t sent_ = 0;
  std::uint64_t received_ = 0;
};

struct Running {
  std::unique_ptr<CountingTransport> transport;
  std::unique_ptr<proxy::Proxy> proxy;
};

/// The transport the proxies of this process share and what it is built on: the in-process
/// transport (memory), or a network link (tcp, mqtt) under one net::ReliableTransport. Members are
/// destroyed in reverse order: the reliable transport before the link it sends through.
struct Network {
  std::string kind;
  std::unique_ptr<comm::InProcessTransport> memory;
  std::unique_ptr<net::TcpLink> tcp;
  std::unique_ptr<net::MqttLink> mqtt;
  std::unique_ptr<net::ReliableTransport> reliable;

  Transport& transport() {
    if (reliable) {
      return *reliable;
    }
    return *memory;
  }
};

/// Why the network could not be set up from the roster and the options: printed, exit 1.
struct NetworkError {
  std::vector<Diagnostic> errors;
};

/// The teammates of `id`: every other RAP that shares a team with it, in roster order.
std::vector<RapId> teammates_of(const top::Roster& roster, const RapId& id) {
  std::set<std::size_t> seen;
  std::vector<RapId> out;
  const top::RapSpec& spec = *roster.find_rap(id);
  for (const auto& team : spec.teams) {
    for (const std::size_t i : roster.members(team)) {
      if (roster.raps()[i].id != id && seen.insert(i).second) {
        out.push_back(roster.raps()[i].id);
      }
    }
  }
  std::sort(out.begin(), out.end(), [&](const RapId& a, const RapId& b) {
    return *roster.rap_index(a) < *roster.rap_index(b);
  });
  return out;
}

/// A proxy's MQTT user name (first line) and password (second line) from its <Credentials File>.
/// A trailing carriage return is not part of either (a file written on Windows).
net::MqttCredentials read_credentials(const top::RapSpec& spec) {
  std::ifstream in(spec.credentials_file);
  net::MqttCredentials c;
  auto error = [&](const std::string& why) {
    return NetworkError{{{spec.where, fmt::format("RAP '{}': its credentials file '{}' {}", spec.id,
                                                  spec.credentials_file, why)}}};
  };
  if (!in) {
    throw error("cannot be read");
  }
  if (!std::getline(in, c.username) || !std::getline(in, c.password)) {
    throw error("must hold the user name on its first line and the password on its second");
  }
  for (std::string* s : {&c.username, &c.password}) {
    if (!s->empty() && s->back() == '\r') {
      s->pop_back();
    }
  }
  if (c.username.empty()) {
    throw error("has an empty user name on its first line");
  }
  return c;
}

/// net::ReliableParams for this run: the incarnation from the system clock in microseconds (it
/// grows from one run of a proxy to the next, so that teammates tell a restart from a late frame);
/// over TCP heartbeats detect failures after --failure-time (heartbeats every third of it, at
/// most every second); over MQTT the broker's last will does, and the first retry waits for a
/// burst to cross the broker (QoS 1 redelivers what the broker took already).
net::ReliableParams reliable_params(const ProxyCommandOptions& o) {
  net::ReliableParams p;
  p.incarnation =
      static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                     std::chrono::system_clock::now().time_since_epoch())
                                     .count());
  p.failure_time = seconds(o.failure_time);
  p.heartbeat_interval = std::min<Duration>(p.heartbeat_interval, p.failure_time / 3);
  if (o.transport == "mqtt") {
    p.detect_failures = false;
    p.retry_initial = std::chrono::seconds(2);
  }
  return p;
}

/// The MQTT keep-alive for --failure-time: the broker believes a silent client gone after 1.5
/// keep-alive periods; libmosquitto's smallest is 5 s. (A killed process's connection closes at
/// once, and its will goes out then, whatever the keep-alive.)
std::chrono::seconds mqtt_keepalive(double failure_time) {
  const auto wanted = static_cast<std::int64_t>(std::ceil(failure_time / 1.5));
  return std::chrono::seconds(std::max<std::int64_t>(5, wanted));
}

/// Builds the network of --transport from the roster: throws NetworkError for what the roster or
/// the files lack; usage() for options that do not fit.
Network make_network(const ProxyCommandOptions& o, const top::Roster& roster,
                     boost::asio::io_context& io, Executor& executor, LogSink& log) {
  Network n;
  n.kind = o.transport;
  if (o.transport == "memory") {
    // The proxies of this process, on the real clock, through the in-process transport (a
    // millisecond per message, nothing lost).
    n.memory = std::make_unique<comm::InProcessTransport>(
        executor, 1, comm::LinkConfig{std::chrono::milliseconds(1), 0.0});
    return n;
  }
  if (o.transport == "tcp") {
    net::TcpLinkConfig config;
    for (const auto& rap : roster.raps()) {
      if (!rap.endpoint) {
        continue;
      }
      const net::Endpoint where{rap.endpoint->host, rap.endpoint->port};
      config.peers[rap.id] = where;
      if (std::find(o.proxies.begin(), o.proxies.end(), rap.id) != o.proxies.end()) {
        config.listen[rap.id] = where;
      }
    }
    for (const auto& id : o.proxies) {
      if (!config.listen.contains(id)) {
        log.write(LogLevel::Warning, id,
                  "its RAP has no <Endpoint> in the roster: it listens on loopback on a port "
                  "the system picks, which only the proxies of this process can find");
      }
    }
    if (o.plain_tcp && !o.keys.empty()) {
      usage(
          "--keys and --plain-tcp-for-loopback-benchmarks: choose one (TLS with the keys, or "
          "no TLS at all)");
    }
    if (o.plain_tcp) {
      config.security = net::TcpLinkConfig::Security::PlainForLoopbackBenchmarks;
    } else {
      if (o.keys.empty()) {
        usage(
            "--transport tcp needs the team's keys: --keys DIR (made by `rapteam keys --out "
            "DIR`), or --plain-tcp-for-loopback-benchmarks for unauthenticated loopback only");
      }
      std::error_code ec;
      if (!fs::is_directory(o.keys, ec)) {
        usage(fmt::format("--keys {}: no such folder (make it with `rapteam keys --out {}`)",
                          o.keys, o.keys));
      }
      config.tls = net::TlsConfig::from_directory(o.keys);
    }
    config.log = &log;
    n.tcp = std::make_unique<net::TcpLink>(io, std::move(config));
    n.reliable =
        std::make_unique<net::ReliableTransport>(executor, *n.tcp, log, reliable_params(o));
    return n;
  }
  // mqtt
  if (o.plain_tcp || !o.keys.empty()) {
    usage(
        "--keys and --plain-tcp-for-loopback-benchmarks are for --transport tcp; over MQTT the "
        "roster's <Broker CaFile> and each RAP's <Credentials> say how to reach the broker");
  }
  const auto& broker = roster.broker();
  if (!broker) {
    throw NetworkError{{{SourceLocation{o.roster, 0, 0},
                         "--transport mqtt needs the team's broker: the roster names no <Broker "
                         "Host=\"...\" Port=\"...\"/> (docs/roster.md)"}}};
  }
  net::MqttConfig config;
  config.host = broker->host;
  config.port = broker->port;
  config.prefix = broker->prefix;
  if (!broker->ca_file.empty()) {
    config.tls = net::MqttTls{broker->ca_file, "", "", false};
  }
  config.keepalive = mqtt_keepalive(o.failure_time);
  NetworkError missing;
  for (const auto& id : o.proxies) {
    const top::RapSpec& spec = *roster.find_rap(id);
    if (spec.credentials_file.empty()) {
      missing.errors.push_back(
          {spec.where, fmt::format("RAP '{}' has no <Credentials File=\"...\"/>: --transport "
                                   "mqtt needs its user name and password at the broker",
                                   id)});
      continue;
    }
    try {
      config.credentials[id] = read_credentials(spec);
    } catch (const NetworkError& e) {
      missing.errors.insert(missing.errors.end(), e.errors.begin(), e.errors.end());
    }
  }
  if (!missing.errors.empty()) {
    throw missing;
  }
  n.mqtt = std::make_unique<net::MqttLink>(io, std::move(config), log);
  n.reliable = std::make_unique<net::ReliableTransport>(executor, *n.mqtt, log, reliable_params(o));
  return n;
}

/// What the network did, for the status line: the reliable protocol's counters and the link's.
json network_status(const Network& n, const std::vector<RapId>& proxies) {
  json out = {{"kind", n.kind}};
  if (!n.reliable) {
    return out;
  }
  const net::ReliableCounters& c = n.reliable->counters();
  out["data_frames"] = c.data_frames;
  out["retransmissions"] = c.retransmissions;
  out["duplicates"] = c.duplicates;
  out["held"] = c.held;
  out["acks"] = c.acks;
  out["heartbeats"] = c.heartbeats;
  out["hellos"] = c.hellos;
  out["refused"] = c.refused;
  if (n.tcp) {
    const net::TcpLink::Counters& t = n.tcp->counters();
    out["frames_sent"] = t.frames_sent;
    out["frames_received"] = t.frames_received;
    out["frames_dropped"] = t.frames_dropped;
    out["connections_refused"] = t.connections_refused;
    out["connects_failed"] = t.connects_failed;
  }
  if (n.mqtt) {
    out["frames_dropped"] = n.mqtt->dropped();
    json broker = json::object();
    for (const auto& id : proxies) {
      broker[id] = net::to_string(n.mqtt->connection(id).state);
    }
    out["broker"] = broker;
  }
  return out;
}

json status_of(const Running& r) {
  json plans = json::array();
  for (const auto& [id, plan] : r.proxy->plans()) {
    plans.push_back(
        {{"plan", id},
         {"state", plan.active() ? std::string("active") : std::string(to_string(*plan.ended))}});
  }
  json roles = json::array();
  for (const RoleRef& role : r.proxy->roles_held()) {
    roles.push_back(role.str());
  }
  return {{"id", r.proxy->id()},
          {"plans_active", r.proxy->active_plan_count()},
          {"plans", plans},
          {"roles_held", roles},
          {"messages_sent", r.transport->sent()},
          {"messages_received", r.transport->received()},
          {"peers_failed", r.proxy->peers_believed_failed()}};
}

int run_proxies(const ProxyCommandOptions& o,
                const std::shared_ptr<const proxy::AdapterRegistry>& registry) {
  // Usage first (exit 2), then the files' contents (exit 1).
  if (o.proxies.empty()) {
    usage("name the proxies to run: --proxy ID (repeat it for several)");
  }
  std::vector<std::string> files = {o.roster};
  for (const auto& p : o.plans) {
    if (!fs::is_directory(p)) {
      files.push_back(p);
    }
  }
  command::require_readable_files(files);
  std::vector<Sensing> senses;
  for (const auto& text : o.senses) {
    senses.push_back(parse_sense(text));
  }
  const std::map<std::string, LogLevel> levels = {{"debug", LogLevel::Debug},
                                                  {"info", LogLevel::Info},
                                                  {"warning", LogLevel::Warning},
                                                  {"error", LogLevel::Error}};

  auto roster = top::load_roster(o.roster);
  std::vector<Diagnostic> errors = roster.errors;
  const auto plan_paths = top::plan_files({o.plans.begin(), o.plans.end()});
  Loaded<top::PlanLibrary> library;
  if (plan_paths.empty()) {
    errors.push_back({SourceLocation{o.plans.empty() ? "--plans" : o.plans.front(), 0, 0},
                      "no plan file (<TeamPlanTemplate> or <TeamPlans>) to run"});
  } else {
    library = top::load_plans(plan_paths);
    errors.insert(errors.end(), library.errors.begin(), library.errors.end());
  }
  if (errors.empty()) {
    errors = top::check_plans_against_roster(*library.value, *roster.value);
    const auto adapter_errors = registry->check(*roster.value);
    errors.insert(errors.end(), adapter_errors.begin(), adapter_errors.end());
  }
  if (!errors.empty()) {
    for (const auto& e : errors) {
      std::fprintf(stderr, "%s\n", e.str().c_str());
    }
    std::fprintf(stderr, "rapteam proxy: %zu error%s; nothing ran\n", errors.size(),
                 errors.size() == 1 ? "" : "s");
    return command::kExitFailed;
  }
  auto roster_ptr = std::make_shared<const top::Roster>(std::move(*roster.value));
  auto team = std::make_shared<const state::TeamContext>(
      std::make_shared<const top::PlanLibrary>(std::move(*library.value)), roster_ptr);
  std::vector<std::string> ids;
  for (const auto& rap : roster_ptr->raps()) {
    ids.push_back(rap.id);
  }
  std::set<std::string> mine;
  for (const auto& id : o.proxies) {
    if (roster_ptr->find_rap(id) == nullptr) {
      const auto best = did_you_mean(id, ids);
      usage(fmt::format("--proxy '{}' is not a RAP of {}{}", id, o.roster,
                        best ? fmt::format("; did you mean '{}'?", *best) : std::string()));
    }
    if (!mine.insert(id).second) {
      usage(fmt::format("--proxy '{}' is named twice", id));
    }
  }
  for (const auto& s : senses) {
    if (!mine.contains(s.rap)) {
      usage(fmt::format("--sense: '{}' is not a proxy run here (--proxy)", s.rap));
    }
  }

  boost::asio::io_context io;
  // The io_context stops when it runs out of work; the links' threads (MQTT) post to it, and a
  // moment without a timer must not end the run: kept until the shutdown is done.
  auto work = boost::asio::make_work_guard(io);
  net::AsioExecutor executor(io);
  JsonLog log(executor, levels.at(o.log_level));
  Network network;
  try {
    network = make_network(o, *roster_ptr, io, executor, log);
  } catch (const CLI::RuntimeError&) {
    throw;  // usage(): exit 2
  } catch (const NetworkError& e) {
    for (const auto& d : e.errors) {
      std::fprintf(stderr, "%s\n", d.str().c_str());
    }
    std::fprintf(stderr, "rapteam proxy: %zu error%s; nothing ran\n", e.errors.size(),
                 e.errors.size() == 1 ? "" : "s");
    return command::kExitFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rapteam proxy: error: --transport %s: %s\n", o.transport.c_str(),
                 e.what());
    return command::kExitFailed;
  }

  std::vector<Running> running;
  for (const auto& id : o.proxies) {
    const top::RapSpec& spec = *roster_ptr->find_rap(id);
    Running r;
    r.transport = std::make_unique<CountingTransport>(network.transport());
    std::unique_ptr<RapAdapter> adapter;
    try {
      adapter = spec.remote            ? net::make_remote_rap(spec, io, log)
                : spec.adapter.empty() ? std::make_unique<testing::ScriptedRap>()
                                       : registry->make(spec, roster_ptr);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: error: RAP '%s': %s\n", spec.where.str().c_str(), id.c_str(),
                   e.what());
      return command::kExitFailed;
    }
    proxy::ProxyConfig config;
    config.id = id;
    config.team = team;
    r.proxy = std::make_unique<proxy::Proxy>(
        std::move(config), proxy::ProxyServices{executor, *r.transport, log}, std::move(adapter));
    running.push_back(std::move(r));
  }

  auto print_status = [&](bool final) {
    if (!o.json) {
      return;
    }
    json line = {{"time", to_seconds(executor.now())}, {"proxies", json::array()}};
    if (final) {
      line["final"] = true;
    }
    for (const auto& r : running) {
      line["proxies"].push_back(status_of(r));
    }
    line["transport"] = network_status(network, o.proxies);
    std::printf("%s\n", line.dump().c_str());
    std::fflush(stdout);
  };
  auto messages = [&] {
    std::uint64_t n = 0;
    for (const auto& r : running) {
      n += r.transport->sent() + r.transport->received();
    }
    return n;
  };

  bool shutting_down = false;
  int exit_status = command::kExitOk;
  auto shutdown = [&](const std::string& why) {
    if (shutting_down) {
      return;
    }
    shutting_down = true;
    log.write(LogLevel::Info, "", fmt::format("shutting down ({})", why));
    for (auto& r : running) {
      r.proxy->leave(fmt::format("its proxy is shutting down ({})", why));
    }
    executor.schedule_after(seconds(o.grace), [&] {
      for (auto& r : running) {
        r.proxy->stop();  // over a network: a Bye to every peer, and the link closed
      }
      print_status(true);
      // A moment for the link to write the Byes before the io_context stops (TCP writes what
      // was queued on close; MQTT's close waited for the broker already).
      work.reset();
      executor.schedule_after(network.tcp ? std::chrono::milliseconds(200) : Duration::zero(),
                              [&] { io.stop(); });
    });
  };
  if (network.mqtt) {
    // A broker that refuses a proxy (credentials, the ACL, TLS) will not change its mind: say
    // so and stop, exit 1. A broker not reachable yet is retried by the link.
    network.mqtt->on_connection([&](const RapId& id, const net::MqttConnection& c) {
      if (c.state == net::MqttConnection::State::Refused) {
        log.write(LogLevel::Error, id,
                  fmt::format("the broker {}:{} refused it: {}", network.mqtt->config().host,
                              network.mqtt->config().port, c.reason));
        exit_status = command::kExitFailed;
        shutdown("the broker refused " + id);
      } else if (c.state == net::MqttConnection::State::Connected) {
        log.write(LogLevel::Info, id, "connected to the broker");
      }
    });
  }

  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code& ec, int signal) {
    if (!ec) {
      shutdown(signal == SIGINT ? "SIGINT" : "SIGTERM");
    }
  });

  for (auto& r : running) {
    try {
      r.proxy->start();
    } catch (const std::exception& e) {
      // TcpLink::open: the endpoint cannot be listened on, or a key cannot be loaded.
      std::fprintf(stderr, "%s: error: RAP '%s': its proxy cannot start over %s: %s\n",
                   roster_ptr->find_rap(r.proxy->id())->where.str().c_str(), r.proxy->id().c_str(),
                   o.transport.c_str(), e.what());
      return command::kExitFailed;
    }
    if (network.reliable) {
      // Hello now and heartbeats from now on to every teammate, so that one that never answers
      // (or stops answering) is believed failed after the failure time.
      for (const auto& mate : teammates_of(*roster_ptr, r.proxy->id())) {
        network.reliable->watch(r.proxy->id(), mate);
      }
    }
    log.write(
        LogLevel::Info, r.proxy->id(),
        fmt::format("started (transport {}{})", o.transport,
                    network.tcp ? fmt::format(", listening on {}",
                                              network.tcp->local_endpoint(r.proxy->id())->str())
                                : std::string()));
  }
  double last_sense = 0.0;
  for (auto& s : senses) {
    last_sense = std::max(last_sense, s.at);
    proxy::Proxy* target = nullptr;
    for (auto& r : running) {
      if (r.proxy->id() == s.rap) {
        target = r.proxy.get();
      }
    }
    executor.schedule_at(TimePoint(seconds(s.at)), [target, belief = s.belief] {
      target->inject(belief, state::Origin::Rap);
    });
  }
  // The status line each second, and the bounds.
  std::function<void()> tick;
  std::uint64_t seen = 0;
  TimePoint quiet_since{};
  int ticks = 0;
  tick = [&] {
    if (shutting_down) {
      return;
    }
    ++ticks;
    if (ticks % 10 == 0) {
      print_status(false);
    }
    const TimePoint now = executor.now();
    if (const std::uint64_t n = messages(); n != seen) {
      seen = n;
      quiet_since = now;
    }
    if (o.duration > 0 && now >= TimePoint(seconds(o.duration))) {
      shutdown("--duration");
      return;
    }
    if (o.until_idle > 0 && now >= TimePoint(seconds(last_sense)) &&
        now - quiet_since >= seconds(o.until_idle)) {
      shutdown("--until-idle");
      return;
    }
    executor.schedule_after(std::chrono::milliseconds(100), tick);
  };
  executor.schedule_after(std::chrono::milliseconds(100), tick);
  io.run();
  if (!o.json) {
    for (const auto& r : running) {
      std::printf("%s: %zu plan(s) known, %llu message(s) sent, %llu received\n",
                  r.proxy->id().c_str(), r.proxy->plans().size(),
                  static_cast<unsigned long long>(r.transport->sent()),
                  static_cast<unsigned long long>(r.transport->received()));
    }
  }
  return exit_status;
}

}  // namespace

void add_proxy_command(CLI::App& app, std::shared_ptr<const proxy::AdapterRegistry> adapters) {
  auto options = std::make_shared<ProxyCommandOptions>();
  auto* cmd = app.add_subcommand(
      "proxy",
      "Run one or more proxies on the real clock, each with its RAP attached through the "
      "adapter registry, until SIGINT/SIGTERM, --duration or --until-idle");
  cmd->add_option("--roster", options->roster, "The team's roster (<Roster>)")->required();
  cmd->add_option("--plans", options->plans,
                  "Plan files, or folders whose *.xml plan files are all loaded")
      ->required();
  cmd->add_option("--proxy", options->proxies,
                  "A RAP of the roster whose proxy runs here (repeat for several)")
      ->required();
  cmd->add_option("--transport", options->transport,
                  "memory: the proxies of this process through the in-process transport; tcp: "
                  "direct TCP with mutual TLS between the roster's <Endpoint>s (--keys); mqtt: "
                  "through the roster's <Broker>, each RAP with its <Credentials> "
                  "(docs/deployment.md)")
      ->check(CLI::IsMember({"memory", "tcp", "mqtt"}));
  cmd->add_option("--keys", options->keys,
                  "--transport tcp: the folder `rapteam keys --out DIR` wrote (ca.crt and "
                  "proxies/<id>.crt, .key for the proxies run here)");
  cmd->add_flag("--plain-tcp-for-loopback-benchmarks", options->plain_tcp,
                "--transport tcp without TLS: unencrypted and unauthenticated, for loopback "
                "benchmarks and tests only, never a team");
  cmd->add_option(
         "--failure-time", options->failure_time,
         "Seconds a teammate's proxy may be silent before it is believed failed and its "
         "RAP's roles are reallocated (tcp: heartbeats; mqtt: the broker's keep-alive is "
         "set to two thirds of it, at least 5 s, and a killed proxy's last will goes at once)")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cmd->add_option("--sense", options->senses,
                  "AT:RAP:CLASS:ID[:FIELD=VALUE,...]: at AT seconds the RAP (run here) senses "
                  "the belief, e.g. 0.5:brigade-1:Fire:b3:location=b3,extinguished=false");
  cmd->add_flag("--json", options->json,
                "Print a status line per second on stdout (plans, roles held, messages, peers "
                "believed failed), and a last one with \"final\": true");
  cmd->add_option("--duration", options->duration, "Stop after this many seconds (0: never)")
      ->check(CLI::Range(0.0, kMaxInputSeconds));
  cmd->add_option("--until-idle", options->until_idle,
                  "Stop once the last --sense is done and no message was sent or received for "
                  "this many seconds (0: off)")
      ->check(CLI::Range(0.0, kMaxInputSeconds));
  cmd->add_option("--grace", options->grace,
                  "Seconds a shutdown waits for the proxies' last messages (default 0.5)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--log-level", options->log_level,
                  "Least level logged on stderr (JSON lines): debug, info, warning, error")
      ->check(CLI::IsMember({"debug", "info", "warning", "error"}));
  cmd->footer(
      "A shutdown (SIGINT, SIGTERM, --duration, --until-idle) hands every role back to "
      "the team and tells the teammates before the proxies stop; it exits 0.\nSee "
      "docs/deployment.md.");
  cmd->callback([options, adapters] {
    const int status = run_proxies(*options, adapters);
    if (status != command::kExitOk) {
      throw CLI::RuntimeError(status);
    }
  });
}

}  // namespace rapteam::cli
