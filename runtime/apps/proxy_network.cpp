// The network of `rapteam proxy` (proxy_network.hpp): the in-process transport, or a TCP or MQTT
// link under one reliable transport per process, with a fault-injecting link between them when a
// test asks for one.
#include "proxy_network.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>

#include <rapteam/core/secret_file.hpp>
#include <rapteam/net/tls_config.hpp>

namespace rapteam::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// MQTT's limit on a user name and on a password (a two-byte length).
constexpr std::size_t kMaxCredentialBytes = 65535;

/// A proxy's MQTT user name (first line) and password (second line) from its <Credentials File>.
/// A trailing carriage return is not part of either (a file written on Windows).
net::MqttCredentials read_credentials(const top::RapSpec& spec) {
  auto error = [&](const std::string& why) {
    return NetworkError{{{spec.where, fmt::format("RAP '{}': its credentials file '{}' {}", spec.id,
                                                  spec.credentials_file, why)}}};
  };
  std::vector<std::string> lines;
  try {
    lines = read_secret_lines(spec.credentials_file, 2, kMaxCredentialBytes);
  } catch (const SecretFileError& e) {
    switch (e.problem()) {
      case SecretFileError::Problem::Unreadable:
        throw error("cannot be read");
      case SecretFileError::Problem::TooLong:
        throw error(fmt::format("has a line over {} bytes (MQTT's limit)", kMaxCredentialBytes));
      default:
        throw error("must hold the user name on its first line and the password on its second");
    }
  }
  net::MqttCredentials c{std::move(lines[0]), std::move(lines[1])};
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
net::ReliableParams reliable_params(const NetworkOptions& o) {
  net::ReliableParams p;
  p.incarnation =
      static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                     std::chrono::system_clock::now().time_since_epoch())
                                     .count());
  if (o.incarnation != 0) {
    p.incarnation = o.incarnation;  // a proxy started again on its journal (docs/journal.md)
  }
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

[[noreturn]] void bad_usage(std::string message) {
  throw NetworkUsageError{std::move(message)};
}

net::TcpLinkConfig tcp_config(const NetworkOptions& o, const top::Roster& roster, LogSink& log) {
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
    bad_usage(
        "--keys and --plain-tcp-for-loopback-benchmarks: choose one (TLS with the keys, or "
        "no TLS at all)");
  }
  if (o.plain_tcp) {
    config.security = net::TcpLinkConfig::Security::PlainForLoopbackBenchmarks;
  } else {
    if (o.keys.empty()) {
      bad_usage(
          "--transport tcp needs the team's keys: --keys DIR (made by `rapteam keys --out "
          "DIR`), or --plain-tcp-for-loopback-benchmarks for unauthenticated loopback only");
    }
    std::error_code ec;
    if (!fs::is_directory(o.keys, ec)) {
      bad_usage(fmt::format("--keys {}: no such folder (make it with `rapteam keys --out {}`)",
                            o.keys, o.keys));
    }
    config.tls = net::TlsConfig::from_directory(o.keys);
  }
  config.log = &log;
  return config;
}

net::MqttConfig mqtt_config(const NetworkOptions& o, const top::Roster& roster) {
  if (o.plain_tcp || !o.keys.empty()) {
    bad_usage(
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
  return config;
}

}  // namespace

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

Network make_network(const NetworkOptions& o, const top::Roster& roster,
                     boost::asio::io_context& io, Executor& executor, LogSink& log) {
  Network n;
  n.kind = o.transport;
  net::Link* link = nullptr;
  if (o.transport == "memory") {
    if (!o.injects_faults()) {
      // The proxies of this process, on the real clock, through the in-process transport (a
      // millisecond per message, nothing lost).
      n.memory = std::make_unique<comm::InProcessTransport>(
          executor, 1, comm::LinkConfig{std::chrono::milliseconds(1), 0.0});
      return n;
    }
    // Faults need the reliable protocol to repair them: the same millisecond per frame, through
    // the codec, under the reliable transport.
    n.memory_link = std::make_unique<net::MemoryLink>(executor, log, std::chrono::milliseconds(1));
    link = n.memory_link.get();
  } else if (o.transport == "tcp") {
    n.tcp = std::make_unique<net::TcpLink>(io, tcp_config(o, roster, log));
    link = n.tcp.get();
  } else {
    n.mqtt = std::make_unique<net::MqttLink>(io, mqtt_config(o, roster), log);
    link = n.mqtt.get();
  }
  if (o.injects_faults()) {
    n.faulty = std::make_unique<net::FaultInjectingLink>(*link, o.faults);
    link = n.faulty.get();
    log.write(LogLevel::Warning, "",
              fmt::format("injecting faults for a test: {:g} % of the frames sent are dropped and "
                          "{:g} % of the rest sent twice (seed {})",
                          o.faults.drop * 100.0, o.faults.duplicate * 100.0, o.faults.seed));
  }
  n.reliable = std::make_unique<net::ReliableTransport>(executor, *link, log, reliable_params(o));
  return n;
}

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
    out["accepts_failed"] = t.accepts_failed;  // out of descriptors, most often
  }
  if (n.mqtt) {
    out["frames_dropped"] = n.mqtt->dropped();
    json broker = json::object();
    for (const auto& id : proxies) {
      broker[id] = net::to_string(n.mqtt->connection(id).state);
    }
    out["broker"] = broker;
  }
  if (n.memory_link) {
    out["frames_sent"] = n.memory_link->frames_sent();
  }
  if (n.faulty) {
    out["faults_dropped"] = n.faulty->dropped();
    out["faults_duplicated"] = n.faulty->duplicated();
  }
  return out;
}

}  // namespace rapteam::cli
