// The allocation workload over real loopback sockets (network_allocation.hpp).
#include "network_allocation.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <exception>
#include <fstream>
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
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

namespace {

/// Part of the team on a thread of its own: its io_context, clock, link and reliable transport,
/// and its proxies. What the coordinating thread reads while the group runs it publishes in
/// atomics; everything else is touched by the group's thread alone until it has been joined.
struct Group {
  boost::asio::io_context io;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work =
      boost::asio::make_work_guard(io);
  net::AsioExecutor executor{io};
  std::unique_ptr<net::TcpLink> tcp;
  std::unique_ptr<net::MqttLink> mqtt;
  std::unique_ptr<net::ReliableTransport> reliable;
  std::vector<std::unique_ptr<proxy::Proxy>> proxies;
  std::thread thread;
  std::atomic<bool> stop{false};

  // Published by the group's thread after each handler.
  std::atomic<std::uint64_t> sent{0};       // proxy messages sent, every type
  std::atomic<std::uint64_t> delivered{0};  // and delivered to this group's proxies
  std::atomic<std::uint64_t> hellos{0};
  std::atomic<Clock::rep> last_moved{0};  // when sent or delivered last changed
  std::atomic<double> cpu_when_moved{0};  // the process's CPU time then (read at most each ms)
  /// Roles the group's proxies hold, counted once nothing had moved for a millisecond, and the
  /// sent + delivered count it was counted at (the coordinator trusts it only while that holds).
  std::atomic<std::size_t> held{0};
  std::atomic<std::uint64_t> held_at{~std::uint64_t{0}};
  std::atomic<bool> connected{false};  // over MQTT: every client of the group is connected
  std::atomic<bool> failed{false};     // a handler threw: `error` holds it
  std::exception_ptr error;            // written before `failed` is set, read after it is seen

  std::size_t roles_held() const {
    std::size_t n = 0;
    for (const auto& p : proxies) {
      n += p->roles_held().size();
    }
    return n;
  }

  /// Runs one handler of the io_context (or waits up to a millisecond for one), then publishes.
  void step() {
    io.run_one_for(std::chrono::milliseconds(1));
    const auto& counters = reliable->counters();
    const std::uint64_t s = sum(counters.messages.sent);
    const std::uint64_t d = sum(counters.messages.delivered);
    const auto now = Clock::now();
    hellos.store(counters.hellos, std::memory_order_relaxed);
    if (s + d != moved_) {
      moved_ = s + d;
      sent.store(s, std::memory_order_relaxed);
      delivered.store(d, std::memory_order_relaxed);
      last_moved.store(now.time_since_epoch().count(), std::memory_order_release);
      if (now - cpu_read_at_ >= std::chrono::milliseconds(1)) {
        cpu_when_moved.store(process_cpu_seconds(), std::memory_order_relaxed);
        cpu_read_at_ = now;
      }
    } else if (held_at.load(std::memory_order_relaxed) != moved_ &&
               now - Clock::time_point(
                         Clock::duration(last_moved.load(std::memory_order_relaxed))) >=
                   std::chrono::milliseconds(1)) {
      held.store(roles_held(), std::memory_order_relaxed);
      held_at.store(moved_, std::memory_order_release);
    }
    if (mqtt && !connected.load(std::memory_order_relaxed)) {
      bool all = true;
      for (const auto& p : proxies) {
        all = all && mqtt->connection(p->id()).state == net::MqttConnection::State::Connected;
      }
      connected.store(all, std::memory_order_release);
    }
  }

  /// The group's thread: steps until told to stop, or until a handler throws (kept in `error`
  /// for the coordinator to throw again on its own thread).
  void run() {
    try {
      while (!stop.load(std::memory_order_acquire)) {
        step();
      }
    } catch (...) {
      error = std::current_exception();
      failed.store(true, std::memory_order_release);
    }
  }

 private:
  std::uint64_t moved_ = ~std::uint64_t{0};  // sent + delivered when last published
  Clock::time_point cpu_read_at_{};
};

}  // namespace

NetworkAllocationResult run_allocation_over_network(const testing::AllocationWorkload& w,
                                                    BenchTransport transport, std::size_t threads,
                                                    std::chrono::milliseconds quiet,
                                                    std::chrono::seconds limit) {
  if (transport != BenchTransport::Tcp && transport != BenchTransport::Mqtt) {
    throw std::invalid_argument("run_allocation_over_network: tcp or mqtt");
  }
  const auto setup_started = Clock::now();
  auto roster = testing::allocation_roster(w);
  auto team = std::make_shared<const state::TeamContext>(testing::allocation_plans(), roster);
  const std::size_t n = roster->raps().size();
  if (threads == 0) {
    // One per core; over MQTT the broker, on this machine too, keeps one busy.
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    threads = transport == BenchTransport::Mqtt && cores > 1 ? cores - 1 : cores;
  }
  threads = std::clamp<std::size_t>(threads, 1, n);
  NullLogSink log;

  // The parameters rapteam proxy uses over each link (docs/deployment.md).
  net::ReliableParams params;
  params.incarnation = 1;
  std::optional<net::testing::MosquittoBroker> broker;
  net::TcpLinkConfig tcp_config;
  net::MqttConfig mqtt_config;
  if (transport == BenchTransport::Tcp) {
    tcp_config.security = net::TcpLinkConfig::Security::PlainForLoopbackBenchmarks;
    // Every proxy has a connection from each teammate that dialled it (about half of them).
    tcp_config.max_incoming = std::max(tcp_config.max_incoming, n);
    ensure_descriptors(n * (n - 1) + 256, n);
  } else {
    net::testing::BrokerOptions options;
    for (const auto& rap : roster->raps()) {
      options.users.push_back({rap.id, password_of(rap.id)});
      mqtt_config.credentials[rap.id] = {rap.id, password_of(rap.id)};
    }
    broker.emplace(options);
    mqtt_config.port = broker->port();
    params.detect_failures = false;  // the broker's last will is the failure detector
    params.retry_initial = std::chrono::seconds(2);
  }

  // The team, dealt out over the groups in turn; each proxy is opened on its group's link.
  std::vector<std::unique_ptr<Group>> groups;
  for (std::size_t g = 0; g < threads; ++g) {
    auto group = std::make_unique<Group>();
    net::Link* link = nullptr;
    if (transport == BenchTransport::Tcp) {
      group->tcp = std::make_unique<net::TcpLink>(group->io, tcp_config);
      link = group->tcp.get();
    } else {
      group->mqtt = std::make_unique<net::MqttLink>(group->io, mqtt_config, log);
      link = group->mqtt.get();
    }
    group->reliable = std::make_unique<net::ReliableTransport>(group->executor, *link, log, params);
    groups.push_back(std::move(group));
  }
  std::unordered_map<RapId, std::pair<Group*, proxy::Proxy*>> by_id;
  for (std::size_t i = 0; i < n; ++i) {
    Group& group = *groups[i % threads];
    const RapId& id = roster->raps()[i].id;
    group.proxies.push_back(std::make_unique<proxy::Proxy>(
        proxy::ProxyConfig{id, team, {}, nullptr},
        proxy::ProxyServices{group.executor, *group.reliable, log}, nullptr));
    by_id[id] = {&group, group.proxies.back().get()};
  }
  for (auto& group : groups) {
    for (auto& p : group->proxies) {
      p->start();
    }
  }
  if (transport == BenchTransport::Tcp) {
    // Each group's link learns where the other groups' proxies listen (its own it knows).
    for (auto& group : groups) {
      for (auto& other : groups) {
        for (std::size_t k = 0; other != group && k < other->proxies.size(); ++k) {
          const RapId& id = other->proxies[k]->id();
          group->tcp->set_peer(id, *other->tcp->local_endpoint(id));
        }
      }
    }
    // As rapteam proxy does, each proxy watches its teammates: every pair's connection is open
    // and heartbeats flow before the first fire, as on a running team. Each pair is watched from
    // one side; the other hears its Hello and answers on the connection it came over (watched
    // from both at once, both would dial). One connection per pair: two descriptors in here.
    for (std::size_t i = 0; i < n; ++i) {
      const RapId& id = roster->raps()[i].id;
      net::ReliableTransport& reliable = *by_id.at(id).first->reliable;
      for (std::size_t k = i + 1; k < n; ++k) {
        reliable.watch(id, roster->raps()[k].id);
      }
    }
  }
  // The groups run on threads of their own, the coordinator (this thread) polling what they
  // publish; a team of one group runs on this thread instead, a handler between two looks.
  const bool on_threads = groups.size() > 1;
  const auto start_threads = [&] {
    for (auto& group : groups) {
      group->stop.store(false, std::memory_order_release);
      if (on_threads) {
        group->thread = std::thread([g = group.get()] { g->run(); });
      }
    }
  };
  const auto stop_threads = [&] {
    for (auto& group : groups) {
      group->stop.store(true, std::memory_order_release);
    }
    for (auto& group : groups) {
      if (group->thread.joinable()) {
        group->thread.join();
      }
    }
  };
  // Stops and joins every group's thread, whatever ends this function.
  struct Joiner {
    const std::function<void()> stop;
    ~Joiner() { stop(); }
  } joiner{stop_threads};
  start_threads();
  const auto pause = [&] {
    if (on_threads) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      for (const auto& group : groups) {
        if (group->failed.load(std::memory_order_acquire)) {
          stop_threads();
          std::rethrow_exception(group->error);
        }
      }
    } else {
      groups.front()->step();
    }
  };

  const auto deadline = Clock::now() + limit;
  const auto total = [&](auto member) {
    std::uint64_t t = 0;
    for (const auto& group : groups) {
      t += ((*group).*member).load(std::memory_order_acquire);
    }
    return t;
  };
  if (transport == BenchTransport::Tcp) {
    while (total(&Group::hellos) < n * (n - 1)) {  // every side's, the answers included
      if (Clock::now() >= deadline) {
        throw std::runtime_error(
            fmt::format("the proxies' connections did not all open: {} of {} Hellos sent",
                        total(&Group::hellos), n * (n - 1)));
      }
      pause();
    }
  } else {
    // Connecting a hundred clients is set-up, as binding the TCP ports is.
    const auto connected = [&] {
      return std::all_of(groups.begin(), groups.end(), [](const auto& g) {
        return g->connected.load(std::memory_order_acquire);
      });
    };
    while (!connected()) {
      if (Clock::now() >= deadline) {
        throw std::runtime_error("the proxies' MQTT clients did not connect to the broker");
      }
      pause();
    }
  }
  NetworkAllocationResult out;
  out.threads = threads;
  out.setup_seconds = std::chrono::duration<double>(Clock::now() - setup_started).count();

  // Roles held, from every group's count taken since its last movement; nothing if one is stale.
  const auto held = [&]() -> std::optional<std::size_t> {
    std::size_t h = 0;
    for (const auto& group : groups) {
      const std::uint64_t at = group->held_at.load(std::memory_order_acquire);
      if (at != group->sent.load(std::memory_order_relaxed) +
                    group->delivered.load(std::memory_order_relaxed)) {
        return std::nullopt;
      }
      h += group->held.load(std::memory_order_relaxed);
    }
    return h;
  };
  // Runs until settled: every message sent was delivered (all proxies are here), `done()`, and
  // nothing moved for `quiet`. Returns the time of the last movement after `from`, or nothing if
  // the time limit came first.
  const auto settle =
      [&](Clock::time_point from,
          const std::function<bool(std::size_t)>& done) -> std::optional<Clock::time_point> {
    while (Clock::now() < deadline) {
      pause();
      auto last_moved = from;
      for (const auto& group : groups) {
        last_moved = std::max(
            last_moved,
            Clock::time_point(Clock::duration(group->last_moved.load(std::memory_order_acquire))));
      }
      if (Clock::now() - last_moved < quiet || total(&Group::sent) != total(&Group::delivered)) {
        continue;
      }
      if (const auto h = held(); h && done(*h)) {
        return last_moved;
      }
    }
    return std::nullopt;
  };
  // Tells the sensors their RAPs sensed these fires, each on its proxy's own thread: one handler
  // per group, in the order given (a handler posted per fire would wake a thread per fire).
  const auto sense = [&](std::vector<std::pair<RapId, Belief>> fires) {
    std::unordered_map<Group*, std::vector<std::pair<proxy::Proxy*, Belief>>> by_group;
    for (auto& [sensor, fire] : fires) {
      const auto [group, p] = by_id.at(sensor);
      by_group[group].emplace_back(p, std::move(fire));
    }
    for (auto& [group, batch] : by_group) {
      boost::asio::post(group->io, [batch = std::move(batch)]() mutable {
        for (auto& [p, fire] : batch) {
          p->inject(std::move(fire), state::Origin::Rap);
        }
      });
    }
  };
  const auto sense_all = [&](const std::string& prefix, bool extinguished) {
    std::vector<std::pair<RapId, Belief>> fires;
    for (std::size_t j = 0; j < w.roles; ++j) {
      auto [sensor, fire] = testing::allocation_fire(w, j);
      const std::string location = prefix + fire.id();
      fires.emplace_back(
          sensor,
          Belief("Fire", location).set("location", location).set("extinguished", extinguished));
    }
    sense(std::move(fires));
  };
  // Totals of every group, read once its thread has been joined (or before it started).
  const auto messages_sent = [&] {
    std::array<std::uint64_t, kMessageTypeCount> by_type{};
    for (const auto& group : groups) {
      for (std::size_t t = 0; t < kMessageTypeCount; ++t) {
        by_type[t] += group->reliable->counters().messages.sent[t];
      }
    }
    return by_type;
  };

  // The cold round: a team just started (over MQTT, its first messages find the broker's routes
  // cold; over TCP its connections are open, but nothing else has run yet). Its fires are then
  // put out, which ends their plans and hands the roles back.
  const auto cold_started = Clock::now();
  const std::uint64_t sent_before_cold = total(&Group::sent);
  sense_all("cold-", false);
  const auto cold_end = settle(cold_started, [&](std::size_t h) { return h >= w.roles; });
  if (cold_end) {
    out.cold_seconds = std::chrono::duration<double>(*cold_end - cold_started).count();
  }
  out.cold_messages = total(&Group::sent) - sent_before_cold;
  sense_all("cold-", true);
  settle(Clock::now(), [&](std::size_t h) { return h == 0; });

  // The timed round: the same workload on the running team, its connections open, as
  // `rapteam bench allocate` runs it in process. The groups' threads are paused for the
  // counters read before it (each group's are its thread's), then go on.
  stop_threads();
  const auto before = messages_sent();
  std::vector<net::ReliableCounters> frames_before;
  std::size_t connections_before = 0;
  std::uint64_t published_before = 0;
  for (const auto& group : groups) {
    frames_before.push_back(group->reliable->counters());
    connections_before += group->tcp ? group->tcp->counters().connections_opened : 0;
    published_before += group->mqtt ? group->mqtt->published() : 0;
  }
  const double broker_cpu_started = broker ? process_cpu_seconds(broker->pid()) : -1;
  const auto started = Clock::now();
  const double cpu_started = process_cpu_seconds();
  start_threads();
  std::vector<std::pair<RapId, Belief>> fires;
  for (std::size_t j = 0; j < w.roles; ++j) {
    auto [sensor, fire] = testing::allocation_fire(w, j);
    fires.emplace_back(sensor, std::move(fire));
  }
  sense(std::move(fires));
  const auto end = settle(started, [&](std::size_t h) { return h >= w.roles; });
  double cpu_when_moved = 0;
  for (const auto& group : groups) {
    cpu_when_moved = std::max(cpu_when_moved, group->cpu_when_moved.load());
  }
  out.cpu_seconds = (end ? cpu_when_moved : process_cpu_seconds()) - cpu_started;
  const double broker_cpu = broker ? process_cpu_seconds(broker->pid()) : -1;
  stop_threads();
  if (broker) {
    for (const auto& group : groups) {
      out.mqtt_messages += group->mqtt->published();
    }
    out.mqtt_messages -= published_before;
    if (broker_cpu >= 0 && broker_cpu_started >= 0) {
      out.broker_cpu_seconds = broker_cpu - broker_cpu_started;
    }
  }
  out.settled = end.has_value();
  if (transport == BenchTransport::Tcp) {
    out.connections_open = connections_before;
    for (const auto& group : groups) {
      out.connections_opened += group->tcp->counters().connections_opened;
    }
    out.connections_opened -= connections_before;
  }
  const auto last_moved = end.value_or(Clock::now());

  testing::AllocationResult& r = out.allocation;
  r.proxies = w.proxies;
  r.roles = w.roles;
  std::unordered_map<std::string, std::size_t> holders;
  for (const auto& group : groups) {
    for (const auto& p : group->proxies) {
      for (const RoleRef& role : p->roles_held()) {
        ++holders[role.plan];
      }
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
  const auto after = messages_sent();
  for (std::size_t t = 0; t < kMessageTypeCount; ++t) {
    r.messages_by_type[t] = after[t] - before[t];
    r.messages += r.messages_by_type[t];
  }
  const auto frames_of = [](const net::ReliableCounters& c) {
    return c.data_frames + c.retransmissions + c.acks + c.heartbeats + c.hellos;
  };
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& now = groups[g]->reliable->counters();
    out.frames += frames_of(now) - frames_of(frames_before[g]);
    out.retransmissions += now.retransmissions - frames_before[g].retransmissions;
  }

  // Proxies before the transport they are attached to, the transport before its link.
  for (auto& group : groups) {
    for (auto& p : group->proxies) {
      p->stop();
    }
    group->proxies.clear();
    group->reliable.reset();
  }
  return out;
}

}  // namespace rapteam::cli
