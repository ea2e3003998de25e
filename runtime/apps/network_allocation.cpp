// The allocation workload over real loopback sockets (network_allocation.hpp).
#include "network_allocation.hpp"

#include <algorithm>
#include <fstream>
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <fmt/format.h>
#include <sys/resource.h>

#include <rapteam/net/asio_executor.hpp>
#include <rapteam/net/mqtt_link.hpp>
#include <rapteam/net/reliable_transport.hpp>
#include <rapteam/net/tcp_link.hpp>
#include <rapteam/net/testing/mosquitto_broker.hpp>
#include <rapteam/proxy/proxy.hpp>

namespace rapteam::cli {

namespace {

using Clock = std::chrono::steady_clock;

std::uint64_t sum(const std::array<std::uint64_t, kMessageTypeCount>& counts) {
  return std::accumulate(counts.begin(), counts.end(), std::uint64_t{0});
}

std::string password_of(const RapId& id) {
  return id + "-bench";
}

}  // namespace

std::size_t peak_rss_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      return static_cast<std::size_t>(std::stoull(line.substr(6))) * 1024;  // "VmHWM: 1234 kB"
    }
  }
  return 0;
}

/// Raises the soft limit on open descriptors to `needed` if the hard limit allows; throws, saying
/// what the team needs, when it does not.
void ensure_descriptors(std::size_t needed, std::size_t proxies) {
  rlimit limit{};
  if (getrlimit(RLIMIT_NOFILE, &limit) != 0 || limit.rlim_cur >= needed) {
    return;
  }
  if (limit.rlim_max < needed) {
    throw std::runtime_error(fmt::format(
        "{} proxies over TCP in one process need {} file descriptors open at once (two for each "
        "pair's connection), and this process may have {} (ulimit -Hn): raise the hard limit or "
        "run fewer proxies",
        proxies, needed, limit.rlim_max));
  }
  limit.rlim_cur = needed;
  setrlimit(RLIMIT_NOFILE, &limit);
}

double process_cpu_seconds() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) {
    return 0;
  }
  const auto secs = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) / 1e6;
  };
  return secs(usage.ru_utime) + secs(usage.ru_stime);
}

double process_cpu_seconds(int pid) {
  std::ifstream schedstat("/proc/" + std::to_string(pid) + "/schedstat");
  double nanoseconds = 0;
  if (!(schedstat >> nanoseconds)) {
    return -1;
  }
  return nanoseconds / 1e9;
}

NetworkAllocationResult run_allocation_over_network(const testing::AllocationWorkload& w,
                                                    BenchTransport transport,
                                                    std::chrono::milliseconds quiet,
                                                    std::chrono::seconds limit) {
  const auto setup_started = Clock::now();
  auto roster = testing::allocation_roster(w);
  auto team = std::make_shared<const state::TeamContext>(testing::allocation_plans(), roster);

  boost::asio::io_context io;
  auto work = boost::asio::make_work_guard(io);
  net::AsioExecutor executor(io);
  NullLogSink log;

  // The parameters rapteam proxy uses over each link (docs/deployment.md).
  net::ReliableParams params;
  params.incarnation = 1;
  std::optional<net::testing::MosquittoBroker> broker;
  std::unique_ptr<net::TcpLink> tcp;
  std::unique_ptr<net::MqttLink> mqtt;
  net::Link* link = nullptr;
  if (transport == BenchTransport::Tcp) {
    net::TcpLinkConfig config;
    config.security = net::TcpLinkConfig::Security::PlainForLoopbackBenchmarks;
    // Every proxy has a connection from each teammate that dialled it (about half of them).
    config.max_incoming = std::max(config.max_incoming, roster->raps().size());
    ensure_descriptors(roster->raps().size() * (roster->raps().size() - 1) + 256,
                       roster->raps().size());
    tcp = std::make_unique<net::TcpLink>(io, config);
    link = tcp.get();
  } else if (transport == BenchTransport::Mqtt) {
    net::testing::BrokerOptions options;
    net::MqttConfig config;
    for (const auto& rap : roster->raps()) {
      options.users.push_back({rap.id, password_of(rap.id)});
      config.credentials[rap.id] = {rap.id, password_of(rap.id)};
    }
    broker.emplace(options);
    config.port = broker->port();
    mqtt = std::make_unique<net::MqttLink>(io, config, log);
    link = mqtt.get();
    params.detect_failures = false;  // the broker's last will is the failure detector
    params.retry_initial = std::chrono::seconds(2);
  } else {
    throw std::invalid_argument("run_allocation_over_network: tcp or mqtt");
  }
  net::ReliableTransport reliable(executor, *link, log, params);

  std::vector<std::unique_ptr<proxy::Proxy>> proxies;
  proxies.reserve(roster->raps().size());
  std::unordered_map<RapId, proxy::Proxy*> by_id;
  for (const auto& spec : roster->raps()) {
    proxies.push_back(std::make_unique<proxy::Proxy>(proxy::ProxyConfig{spec.id, team, {}, nullptr},
                                                     proxy::ProxyServices{executor, reliable, log},
                                                     nullptr));
    by_id[spec.id] = proxies.back().get();
  }
  for (auto& p : proxies) {
    p->start();
  }
  const auto deadline = Clock::now() + limit;
  if (tcp) {
    // As rapteam proxy does, each proxy watches its teammates: every pair's connection is open
    // and heartbeats flow before the first fire, as on a running team. Each pair is watched from
    // one side; the other hears its Hello and answers on the connection it came over (watched
    // from both at once, both would dial). One connection per pair: two descriptors in here.
    const std::size_t n = proxies.size();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = i + 1; k < n; ++k) {
        reliable.watch(proxies[i]->id(), proxies[k]->id());
      }
    }
    while (reliable.counters().hellos < n * (n - 1)) {  // every side's, the answers included
      if (Clock::now() >= deadline) {
        throw std::runtime_error(
            fmt::format("the proxies' connections did not all open: {} of {} Hellos sent",
                        reliable.counters().hellos, n * (n - 1)));
      }
      io.run_one_for(std::chrono::milliseconds(10));
    }
  }
  if (mqtt) {
    // Connecting a hundred clients is set-up, as binding the TCP ports is.
    const auto connected = [&] {
      for (const auto& p : proxies) {
        if (mqtt->connection(p->id()).state != net::MqttConnection::State::Connected) {
          return false;
        }
      }
      return true;
    };
    while (!connected()) {
      if (Clock::now() >= deadline) {
        throw std::runtime_error("the proxies' MQTT clients did not connect to the broker");
      }
      io.run_one_for(std::chrono::milliseconds(10));
    }
  }
  NetworkAllocationResult out;
  out.setup_seconds = std::chrono::duration<double>(Clock::now() - setup_started).count();

  const auto& counters = reliable.counters().messages;
  const auto held = [&] {
    std::size_t n = 0;
    for (const auto& p : proxies) {
      n += p->roles_held().size();
    }
    return n;
  };
  // Runs until settled: every message sent was delivered (all proxies are here), `done()`, and
  // nothing moved for `quiet`. Returns the time of the last movement after `from`, or nothing
  // if the time limit came first.
  // The process's CPU time at the last movement settle saw (read at most once a millisecond: the
  // CPU clock is a system call, and the harness must not pay one per handler), so that the CPU
  // figure ends where the wall-clock one does, within a millisecond, and leaves out the quiet
  // wait after it.
  double cpu_when_moved = 0;
  const auto settle = [&](Clock::time_point from,
                          const std::function<bool()>& done) -> std::optional<Clock::time_point> {
    std::uint64_t moved = sum(counters.sent) + sum(counters.delivered);
    auto last_moved = from;
    auto cpu_read_at = Clock::time_point{};
    while (Clock::now() < deadline) {
      io.run_one_for(std::chrono::milliseconds(1));
      const std::uint64_t now_moved = sum(counters.sent) + sum(counters.delivered);
      const auto now = Clock::now();
      if (now_moved != moved) {
        moved = now_moved;
        last_moved = now;
        if (now - cpu_read_at >= std::chrono::milliseconds(1)) {
          cpu_when_moved = process_cpu_seconds();
          cpu_read_at = now;
        }
        continue;
      }
      if (now - last_moved >= quiet && sum(counters.sent) == sum(counters.delivered) && done()) {
        return last_moved;
      }
    }
    return std::nullopt;
  };
  const auto sense_all = [&](const std::string& prefix, bool extinguished) {
    for (std::size_t j = 0; j < w.roles; ++j) {
      auto [sensor, fire] = testing::allocation_fire(w, j);
      const std::string location = prefix + fire.id();
      by_id.at(sensor)->inject(
          Belief("Fire", location).set("location", location).set("extinguished", extinguished),
          state::Origin::Rap);
    }
  };

  // The cold round: a team just started (over MQTT, its first messages find the broker's routes
  // cold; over TCP its connections are open, but nothing else has run yet). Its fires are then
  // put out, which ends their plans and hands the roles back.
  const auto cold_started = Clock::now();
  const std::uint64_t sent_before_cold = counters.total_sent();
  sense_all("cold-", false);
  const auto cold_end = settle(cold_started, [&] { return held() >= w.roles; });
  if (cold_end) {
    out.cold_seconds = std::chrono::duration<double>(*cold_end - cold_started).count();
  }
  out.cold_messages = counters.total_sent() - sent_before_cold;
  sense_all("cold-", true);
  settle(Clock::now(), [&] { return held() == 0; });

  // The timed round: the same workload on the running team, its connections open, as
  // `rapteam bench allocate` runs it in process.
  const auto before = counters.sent;
  const auto frames_before = reliable.counters();
  const auto started = Clock::now();
  const double cpu_started = process_cpu_seconds();
  const std::size_t connections_before = tcp ? tcp->counters().connections_opened : 0;
  const std::uint64_t published_before = mqtt ? mqtt->published() : 0;
  const double broker_cpu_started = broker ? process_cpu_seconds(broker->pid()) : -1;
  for (std::size_t j = 0; j < w.roles; ++j) {
    auto [sensor, fire] = testing::allocation_fire(w, j);
    by_id.at(sensor)->inject(std::move(fire), state::Origin::Rap);
  }
  const auto end = settle(started, [&] { return held() >= w.roles; });
  out.cpu_seconds = (end ? cpu_when_moved : process_cpu_seconds()) - cpu_started;
  if (mqtt) {
    out.mqtt_messages = mqtt->published() - published_before;
    const double broker_cpu = process_cpu_seconds(broker->pid());
    if (broker_cpu >= 0 && broker_cpu_started >= 0) {
      out.broker_cpu_seconds = broker_cpu - broker_cpu_started;
    }
  }
  out.settled = end.has_value();
  if (tcp) {
    out.connections_open = connections_before;
    out.connections_opened = tcp->counters().connections_opened - connections_before;
  }
  const auto last_moved = end.value_or(Clock::now());

  testing::AllocationResult& r = out.allocation;
  r.proxies = w.proxies;
  r.roles = w.roles;
  std::unordered_map<std::string, std::size_t> holders;
  for (const auto& p : proxies) {
    for (const RoleRef& role : p->roles_held()) {
      ++holders[role.plan];
    }
  }
  for (const auto& [plan, count] : holders) {
    if (count == 1) {
      ++r.allocated;
    } else {
      ++r.duplicates;
    }
  }
  r.seconds = std::chrono::duration<double>(last_moved - started).count();
  r.simulated_seconds = r.seconds;  // the real clock
  for (std::size_t t = 0; t < kMessageTypeCount; ++t) {
    r.messages_by_type[t] = counters.sent[t] - before[t];
    r.messages += r.messages_by_type[t];
  }
  const auto frames_of = [](const net::ReliableCounters& c) {
    return c.data_frames + c.retransmissions + c.acks + c.heartbeats + c.hellos;
  };
  out.frames = frames_of(reliable.counters()) - frames_of(frames_before);
  out.retransmissions = reliable.counters().retransmissions - frames_before.retransmissions;

  // Proxies before the transport they are attached to, the transport before its link.
  for (auto& p : proxies) {
    p->stop();
  }
  proxies.clear();
  return out;
}

}  // namespace rapteam::cli
