// Two proxies on loopback (issue 12): messages per second one way, and round-trip latency
// percentiles (p50, p99), over TcpLink plain and with mutual TLS and over MqttLink through a
// Mosquitto broker of the run's own, beside the in-process transport on the simulated executor in
// the same run. Each proxy's link runs on its own io_context and thread, as two processes would;
// the in-process pair runs on one simulated executor with zero latency (its wall time is the cost
// of the transport itself).
//
//   build/release/bench/runtime/net_tcp_bench --benchmark_out=net.json --benchmark_out_format=json
//
// The rows to compare are transport_throughput/{in_process,tcp_plain,tcp_tls,mqtt} and
// transport_round_trip/{in_process,tcp_plain,tcp_tls,mqtt}: ReliableTransport (numbering, acks,
// retries, heartbeats) over each link on the real-time executor, as proxies use it. The
// throughput/ and round_trip/ rows measure the TCP links alone.
//
// Counters: items_per_second (messages/s), p50_us and p99_us (round trip, microseconds), and
// each proxy thread's CPU per message with the rate the busier would allow on a core of its own
// (cpu_bound_msgs_per_s): on a shared machine the wall-clock figures say more about the load.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <pthread.h>
#include <time.h>
#include <unistd.h>

#include <rapteam/comm/in_process_transport.hpp>
#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/net/asio_executor.hpp>
#include <rapteam/net/mqtt_link.hpp>
#include <rapteam/net/reliable_transport.hpp>
#include <rapteam/net/tcp_link.hpp>
#include <rapteam/net/team_keys.hpp>
#include <rapteam/net/testing/mosquitto_broker.hpp>

namespace {

using namespace rapteam;
using Clock = std::chrono::steady_clock;

Message progress_message(const RapId& from, const RapId& to, std::uint64_t n) {
  msg::RoleProgress progress;
  progress.plan = "Fight Fire[location=b3]";
  progress.label = "Primary";
  progress.holder = from;
  progress.progress = static_cast<double>(n % 100) / 100.0;
  return Message{from, to, progress};
}

wire::Frame data_frame(const RapId& from, const RapId& to, std::uint64_t seq) {
  wire::Frame frame;
  frame.kind = wire::FrameKind::Data;
  frame.from = from;
  frame.to = to;
  frame.incarnation = 1;
  frame.seq = seq;
  frame.message = progress_message(from, to, seq);
  return frame;
}

// The team's keys for the TLS runs, made once per run in a folder of its own.
const net::TlsConfig& bench_keys() {
  static const net::TlsConfig tls = [] {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("rapteam_net_bench_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    net::make_team_keys(dir, {"a", "b"});
    return net::TlsConfig::from_directory(dir);
  }();
  return tls;
}

// The team's broker for the MQTT runs, started once per run, with a user per proxy.
net::testing::BrokerOptions broker_options() {
  net::testing::BrokerOptions options;
  options.users = {{"a", "a-secret"}, {"b", "b-secret"}};
  return options;
}
net::testing::MosquittoBroker& bench_broker() {
  static net::testing::MosquittoBroker broker(broker_options());
  return broker;
}

enum class Kind { Plain, Tls, Mqtt };

// A proxy's link on its own io_context and thread.
struct Side {
  explicit Side(bool tls) : Side(tls ? Kind::Tls : Kind::Plain) {}
  explicit Side(Kind how) : kind(how) {
    if (kind == Kind::Mqtt) {
      net::MqttConfig config;
      config.port = bench_broker().port();
      config.credentials = {{"a", {"a", "a-secret"}}, {"b", {"b", "b-secret"}}};
      mqtt = std::make_unique<net::MqttLink>(io, config, log);
      link = mqtt.get();
      return;
    }
    net::TcpLinkConfig config;
    if (kind == Kind::Tls)
      config.tls = bench_keys();
    else
      config.security = net::TcpLinkConfig::Security::PlainForLoopbackBenchmarks;
    // The throughput run hands the link a whole batch at once.
    config.max_queued_frames = std::size_t{1} << 20;
    config.max_queued_bytes = std::size_t{1} << 30;
    tcp = std::make_unique<net::TcpLink>(io, config);
    link = tcp.get();
  }
  /// ReliableTransport over the link, on the real-time executor (the proxies' Transport), with
  /// the parameters rapteam proxy uses over it.
  net::ReliableTransport& transport(std::uint64_t incarnation) {
    net::ReliableParams params;
    params.incarnation = incarnation;
    if (kind == Kind::Mqtt) {
      params.detect_failures = false;  // the broker's last will is the failure detector
      params.retry_initial = std::chrono::seconds(2);
    }
    reliable = std::make_unique<net::ReliableTransport>(executor, *link, log, params);
    return *reliable;
  }
  ~Side() { stop(); }
  void start() {
    thread = std::thread([this] { io.run(); });
  }
  /// CPU time this side's thread has used: on a shared machine, what the work cost, whatever
  /// the wall clock says.
  double cpu_seconds() {
    clockid_t clock{};
    timespec t{};
    if (pthread_getcpuclockid(thread.native_handle(), &clock) != 0 || clock_gettime(clock, &t) != 0)
      return 0.0;
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
  }
  void stop() {
    if (thread.joinable()) {
      boost::asio::post(io, [this] {
        reliable.reset();
        tcp.reset();
        mqtt.reset();
      });
      work.reset();
      thread.join();
    }
  }
  boost::asio::io_context io;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work{io.get_executor()};
  net::AsioExecutor executor{io};
  NullLogSink log;
  Kind kind;
  std::unique_ptr<net::TcpLink> tcp;
  std::unique_ptr<net::MqttLink> mqtt;
  net::Link* link = nullptr;
  std::unique_ptr<net::ReliableTransport> reliable;
  std::thread thread;
};

// Two proxies, a and b, each on its Side, connected both ways.
struct Pair {
  explicit Pair(bool tls) : a(tls), b(tls) {}
  void open(net::Link::FrameHandler at_a, net::Link::FrameHandler at_b) {
    a.link->open("a", std::move(at_a), nullptr);
    b.link->open("b", std::move(at_b), nullptr);
    a.tcp->set_peer("b", *b.tcp->local_endpoint("b"));
    b.tcp->set_peer("a", *a.tcp->local_endpoint("a"));
    a.start();
    b.start();
  }
  Side a, b;
};

class Latch {
 public:
  void reset(std::uint64_t target) {
    std::lock_guard lock(mutex_);
    target_ = target;
    count_ = 0;
  }
  void add() {
    std::lock_guard lock(mutex_);
    if (++count_ == target_)
      done_.notify_all();
  }
  bool wait(std::chrono::seconds limit) {
    std::unique_lock lock(mutex_);
    return done_.wait_for(lock, limit, [&] { return count_ >= target_; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable done_;
  std::uint64_t target_ = 0, count_ = 0;
};

// Each proxy's thread CPU per message, and the rate the busier one would allow on a core of its
// own: the figure to read when the machine is shared and the wall clock is not ours.
void report_cpu(benchmark::State& state, double messages, double a_seconds, double b_seconds) {
  if (messages <= 0)
    return;
  state.counters["a_cpu_us_per_msg"] = a_seconds * 1e6 / messages;
  state.counters["b_cpu_us_per_msg"] = b_seconds * 1e6 / messages;
  const double busier = std::max(a_seconds, b_seconds);
  if (busier > 0)
    state.counters["cpu_bound_msgs_per_s"] = messages / busier;
}

constexpr std::uint64_t kBatch = 20000;  // messages per throughput iteration
constexpr int kRoundTrips = 2000;        // round trips per latency iteration

void tcp_throughput(benchmark::State& state, bool tls) {
  Latch latch;  // before the threads that use it, so that it outlives them
  Pair pair(tls);
  pair.open([](wire::Frame) {},
            [&](wire::Frame frame) {
              if (frame.kind == wire::FrameKind::Data)
                latch.add();
            });
  std::uint64_t seq = 0;
  const double a_cpu = pair.a.cpu_seconds(), b_cpu = pair.b.cpu_seconds();
  for (auto _ : state) {
    latch.reset(kBatch);
    boost::asio::post(pair.a.io, [&] {
      for (std::uint64_t i = 0; i < kBatch; ++i)
        pair.a.link->send(data_frame("a", "b", ++seq));
    });
    if (!latch.wait(std::chrono::seconds(60))) {
      state.SkipWithError("frames lost on loopback");
      break;
    }
  }
  const auto messages = static_cast<double>(state.iterations() * kBatch);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kBatch));
  report_cpu(state, messages, pair.a.cpu_seconds() - a_cpu, pair.b.cpu_seconds() - b_cpu);
}

void report_percentiles(benchmark::State& state, std::vector<double>& micros) {
  if (micros.empty())
    return;
  std::sort(micros.begin(), micros.end());
  const auto at = [&](double q) {
    return micros[std::min(micros.size() - 1, static_cast<std::size_t>(q * micros.size()))];
  };
  state.counters["p50_us"] = at(0.50);
  state.counters["p99_us"] = at(0.99);
  state.counters["max_us"] = micros.back();
}

void tcp_round_trip(benchmark::State& state, bool tls) {
  // Declared before the threads that use them, so that they outlive them.
  Latch latch;
  std::vector<double> micros;
  micros.reserve(1 << 20);
  Clock::time_point sent_at;
  int left = 0;
  std::uint64_t seq = 0;
  Pair pair(tls);
  pair.open(
      [&](wire::Frame frame) {  // a: the reply came back
        if (frame.kind != wire::FrameKind::Data)
          return;
        micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent_at).count());
        if (--left > 0) {
          sent_at = Clock::now();
          pair.a.link->send(data_frame("a", "b", ++seq));
        } else {
          latch.add();
        }
      },
      [&](wire::Frame frame) {  // b: answers every Data frame at once
        if (frame.kind == wire::FrameKind::Data)
          pair.b.link->send(data_frame("b", "a", frame.seq));
      });
  // One round trip first, so that connecting and the TLS handshakes are not measured.
  const auto one_run = [&](int trips) {
    latch.reset(1);
    boost::asio::post(pair.a.io, [&, trips] {
      left = trips;
      sent_at = Clock::now();
      pair.a.link->send(data_frame("a", "b", ++seq));
    });
    return latch.wait(std::chrono::seconds(60));
  };
  if (!one_run(1)) {
    state.SkipWithError("no round trip on loopback");
    return;
  }
  micros.clear();
  const double a_cpu = pair.a.cpu_seconds(), b_cpu = pair.b.cpu_seconds();
  for (auto _ : state) {
    if (!one_run(kRoundTrips)) {
      state.SkipWithError("frames lost on loopback");
      break;
    }
  }
  state.SetItemsProcessed(state.iterations() * kRoundTrips);
  report_percentiles(state, micros);
  // Two messages per round trip.
  report_cpu(state, 2.0 * static_cast<double>(state.iterations() * kRoundTrips),
             pair.a.cpu_seconds() - a_cpu, pair.b.cpu_seconds() - b_cpu);
}

// The same two proxies one layer up: ReliableTransport over each link (numbering, acks,
// heartbeats), what proxies use.
struct TransportPair {
  explicit TransportPair(Kind kind) : a(kind), b(kind), ta(a.transport(1)), tb(b.transport(2)) {}
  void start() {
    if (a.tcp) {
      a.tcp->set_peer("b", *b.tcp->local_endpoint("b"));
      b.tcp->set_peer("a", *a.tcp->local_endpoint("a"));
    }
    a.start();
    b.start();
  }
  Side a, b;
  net::ReliableTransport& ta;
  net::ReliableTransport& tb;
};

// Messages per throughput iteration, and per handler on the sending side: a proxy sends from
// many handlers, each a few messages, so that what comes back (acknowledgements) is read between
// them; one handler sending a whole batch would keep them unread for as long as it runs.
std::uint64_t batch_of(Kind kind) {
  return kind == Kind::Mqtt ? 2000 : kBatch;
}
constexpr std::uint64_t kChunk = 500;

void transport_throughput(benchmark::State& state, Kind kind) {
  Latch latch;  // before the threads that use it, so that it outlives them
  TransportPair pair(kind);
  pair.ta.attach("a", [](Message) {});
  pair.tb.attach("b", [&](Message) { latch.add(); });
  pair.start();
  std::uint64_t n = 0;
  // Each chunk posts the next, so that the io_context reads what arrived (acknowledgements) in
  // between, as it does between a proxy's handlers.
  std::function<void(std::uint64_t)> chunk = [&](std::uint64_t left) {
    const std::uint64_t k = std::min(kChunk, left);
    for (std::uint64_t i = 0; i < k; ++i)
      pair.ta.send(progress_message("a", "b", ++n));
    if (left > k)
      boost::asio::post(pair.a.io, [&chunk, rest = left - k] { chunk(rest); });
  };
  const auto send = [&](std::uint64_t count) {
    latch.reset(count);
    boost::asio::post(pair.a.io, [&chunk, count] { chunk(count); });
    return latch.wait(std::chrono::seconds(60));
  };
  // One message first, so that connecting (TLS handshakes, the broker's sessions) is not
  // measured.
  if (!send(1)) {
    state.SkipWithError("no message on loopback");
    return;
  }
  const std::uint64_t batch = batch_of(kind);
  const double a_cpu = pair.a.cpu_seconds(), b_cpu = pair.b.cpu_seconds();
  for (auto _ : state) {
    if (!send(batch)) {
      state.SkipWithError("messages lost on loopback");
      break;
    }
  }
  const auto messages = static_cast<double>(state.iterations() * batch);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(batch));
  report_cpu(state, messages, pair.a.cpu_seconds() - a_cpu, pair.b.cpu_seconds() - b_cpu);
  state.counters["retransmissions"] = static_cast<double>(pair.ta.counters().retransmissions);
}

void transport_round_trip(benchmark::State& state, Kind kind) {
  // Declared before the threads that use them, so that they outlive them.
  Latch latch;
  std::vector<double> micros;
  micros.reserve(1 << 20);
  Clock::time_point sent_at;
  int left = 0;
  std::uint64_t n = 0;
  TransportPair pair(kind);
  pair.ta.attach("a", [&](Message) {
    micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent_at).count());
    if (--left > 0) {
      sent_at = Clock::now();
      pair.ta.send(progress_message("a", "b", ++n));
    } else {
      latch.add();
    }
  });
  pair.tb.attach("b", [&](Message) { pair.tb.send(progress_message("b", "a", 0)); });
  pair.start();
  const auto one_run = [&](int trips) {
    latch.reset(1);
    boost::asio::post(pair.a.io, [&, trips] {
      left = trips;
      sent_at = Clock::now();
      pair.ta.send(progress_message("a", "b", ++n));
    });
    return latch.wait(std::chrono::seconds(60));
  };
  if (!one_run(1)) {
    state.SkipWithError("no round trip on loopback");
    return;
  }
  micros.clear();
  const int trips = kind == Kind::Mqtt ? kRoundTrips / 4 : kRoundTrips;
  const double a_cpu = pair.a.cpu_seconds(), b_cpu = pair.b.cpu_seconds();
  for (auto _ : state) {
    if (!one_run(trips)) {
      state.SkipWithError("messages lost on loopback");
      break;
    }
  }
  state.SetItemsProcessed(state.iterations() * trips);
  report_percentiles(state, micros);
  report_cpu(state, 2.0 * static_cast<double>(state.iterations() * trips),
             pair.a.cpu_seconds() - a_cpu, pair.b.cpu_seconds() - b_cpu);
}

// The in-process transport on the simulated executor, zero latency: what the transport itself
// costs, for comparison.
void in_process_throughput(benchmark::State& state) {
  comm::SimulatedExecutor executor;
  comm::InProcessTransport transport(executor, 1, comm::LinkConfig{Duration::zero(), 0.0});
  std::uint64_t received = 0;
  transport.attach("a", [](Message) {});
  transport.attach("b", [&](Message) { ++received; });
  std::uint64_t n = 0;
  for (auto _ : state) {
    for (std::uint64_t i = 0; i < kBatch; ++i)
      transport.send(progress_message("a", "b", ++n));
    executor.run_until_idle();
  }
  if (received != n)
    state.SkipWithError("messages lost in process");
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kBatch));
}

void in_process_round_trip(benchmark::State& state) {
  comm::SimulatedExecutor executor;
  comm::InProcessTransport transport(executor, 1, comm::LinkConfig{Duration::zero(), 0.0});
  std::vector<double> micros;
  Clock::time_point sent_at;
  int left = 0;
  std::uint64_t n = 0;
  transport.attach("a", [&](Message) {
    micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - sent_at).count());
    if (--left > 0) {
      sent_at = Clock::now();
      transport.send(progress_message("a", "b", ++n));
    }
  });
  transport.attach("b", [&](Message m) {
    transport.send(progress_message("b", "a", n));
    (void)m;
  });
  for (auto _ : state) {
    left = kRoundTrips;
    sent_at = Clock::now();
    transport.send(progress_message("a", "b", ++n));
    executor.run_until_idle();
  }
  state.SetItemsProcessed(state.iterations() * kRoundTrips);
  report_percentiles(state, micros);
}

// The four rows of each comparison, in-process first.
BENCHMARK(in_process_throughput)
    ->Name("transport_throughput/in_process")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(transport_throughput, plain, Kind::Plain)
    ->Name("transport_throughput/tcp_plain")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(transport_throughput, tls, Kind::Tls)
    ->Name("transport_throughput/tcp_tls")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(transport_throughput, mqtt, Kind::Mqtt)
    ->Name("transport_throughput/mqtt")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(in_process_round_trip)
    ->Name("transport_round_trip/in_process")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(transport_round_trip, plain, Kind::Plain)
    ->Name("transport_round_trip/tcp_plain")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(transport_round_trip, tls, Kind::Tls)
    ->Name("transport_round_trip/tcp_tls")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(transport_round_trip, mqtt, Kind::Mqtt)
    ->Name("transport_round_trip/mqtt")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
// The TCP links alone, without ReliableTransport.
BENCHMARK_CAPTURE(tcp_throughput, plain, false)
    ->Name("throughput/tcp_plain")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(tcp_throughput, tls, true)
    ->Name("throughput/tcp_tls")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(tcp_round_trip, plain, false)
    ->Name("round_trip/tcp_plain")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(tcp_round_trip, tls, true)
    ->Name("round_trip/tcp_tls")
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
