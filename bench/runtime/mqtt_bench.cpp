// Two proxies through a Mosquitto broker on loopback (ReliableTransport over MqttLink, QoS 1,
// persistent sessions, the shipped broker configuration) beside comm::InProcessTransport in the
// same run: messages per second one way, and round-trip latency percentiles (one message there,
// one back, nothing else in flight). Wall-clock time: the broker and the sockets are real.
// Run: build/release/bench/runtime/net_mqtt_bench [--benchmark_format=json].
#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>

#include <rapteam/comm/in_process_transport.hpp>
#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/net/asio_executor.hpp>
#include <rapteam/net/mqtt_link.hpp>
#include <rapteam/net/reliable_transport.hpp>
#include <rapteam/net/testing/mosquitto_broker.hpp>

namespace {

using namespace rapteam;
using Clock = std::chrono::steady_clock;

Message progress(const RapId& from, const RapId& to, int n) {
  return Message{from, to,
                 msg::RoleProgress{"Fight Fire[location=b3]", "Primary", from,
                                   static_cast<double>(n) / 1000.0, false}};
}

// alpha and bravo, each with its own link and transport, through a broker of their own.
struct MqttPair {
  MqttPair() : broker(options()) {
    net::MqttConfig config;
    config.port = broker.port();
    config.credentials = {{"alpha", {"alpha", "alpha-secret"}},
                          {"bravo", {"bravo", "bravo-secret"}}};
    alpha_link = std::make_unique<net::MqttLink>(io, config, log);
    bravo_link = std::make_unique<net::MqttLink>(io, config, log);
    net::ReliableParams params;
    params.detect_failures = false;  // the broker's last will is the failure detector
    // QoS 1 already delivers what the broker took; a retry sooner than a batch takes to drain
    // only adds load (the default 200 ms suits a direct link).
    params.retry_initial = std::chrono::seconds(2);
    params.incarnation = 1;
    alpha = std::make_unique<net::ReliableTransport>(executor, *alpha_link, log, params);
    params.incarnation = 2;
    bravo = std::make_unique<net::ReliableTransport>(executor, *bravo_link, log, params);
  }
  static net::testing::BrokerOptions options() {
    net::testing::BrokerOptions o;
    o.users = {{"alpha", "alpha-secret"}, {"bravo", "bravo-secret"}};
    return o;
  }
  bool connected() {
    return run_until([&] {
      return alpha_link->connection("alpha").state == net::MqttConnection::State::Connected &&
             bravo_link->connection("bravo").state == net::MqttConnection::State::Connected;
    });
  }
  template <typename Done>
  bool run_until(Done done) {
    const auto deadline = Clock::now() + std::chrono::seconds(30);
    while (!done()) {
      if (Clock::now() >= deadline)
        return false;
      io.run_one_for(std::chrono::milliseconds(100));
    }
    return true;
  }

  boost::asio::io_context io;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work =
      boost::asio::make_work_guard(io);
  net::AsioExecutor executor{io};
  NullLogSink log;
  net::testing::MosquittoBroker broker;
  std::unique_ptr<net::MqttLink> alpha_link, bravo_link;
  std::unique_ptr<net::ReliableTransport> alpha, bravo;
};

void percentiles(benchmark::State& state, std::vector<double> micros) {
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

// alpha sends `batch` messages to bravo; each iteration ends when bravo has them all.
void BM_MqttThroughput(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  MqttPair pair;
  std::int64_t delivered = 0;
  pair.alpha->attach("alpha", [](Message) {});
  pair.bravo->attach("bravo", [&](Message) { ++delivered; });
  if (!pair.connected())
    return state.SkipWithError("the links did not connect");
  std::int64_t expected = 0;
  for (auto _ : state) {
    for (int i = 0; i < batch; ++i)
      pair.alpha->send(progress("alpha", "bravo", i));
    expected += batch;
    if (!pair.run_until([&] { return delivered >= expected; }))
      return state.SkipWithError("messages did not arrive in 30 s");
  }
  state.SetItemsProcessed(delivered);
  state.counters["retransmissions"] = static_cast<double>(pair.alpha->counters().retransmissions);
}

// The same through the bare links (no numbering, acknowledgements or retries): what the broker and
// libmosquitto cost.
void BM_MqttLinkThroughput(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  MqttPair pair;
  std::int64_t delivered = 0;
  pair.alpha_link->open("alpha", {}, {});
  pair.bravo_link->open("bravo", [&](wire::Frame) { ++delivered; }, {});
  if (!pair.connected())
    return state.SkipWithError("the links did not connect");
  std::int64_t expected = 0;
  std::uint64_t seq = 0;
  for (auto _ : state) {
    for (int i = 0; i < batch; ++i) {
      wire::Frame frame;
      frame.from = "alpha";
      frame.to = "bravo";
      frame.incarnation = 1;
      frame.seq = ++seq;
      frame.message = progress("alpha", "bravo", i);
      pair.alpha_link->send(frame);
    }
    expected += batch;
    if (!pair.run_until([&] { return delivered >= expected; }))
      return state.SkipWithError("frames did not arrive in 30 s");
  }
  state.SetItemsProcessed(delivered);
}

// One message alpha -> bravo, which answers at once; an iteration is one round trip.
void BM_MqttRoundTrip(benchmark::State& state) {
  MqttPair pair;
  bool answered = false;
  pair.alpha->attach("alpha", [&](Message) { answered = true; });
  pair.bravo->attach("bravo", [&](Message m) { pair.bravo->send(progress("bravo", m.from, 0)); });
  if (!pair.connected())
    return state.SkipWithError("the links did not connect");
  std::vector<double> micros;
  int n = 0;
  for (auto _ : state) {
    answered = false;
    const auto start = Clock::now();
    pair.alpha->send(progress("alpha", "bravo", ++n));
    if (!pair.run_until([&] { return answered; }))
      return state.SkipWithError("no answer in 30 s");
    micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  percentiles(state, std::move(micros));
}

// The same two workloads on the in-process transport (simulated clock, no latency): what the
// proxies cost without a network.
void BM_InProcessThroughput(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  comm::SimulatedExecutor executor;
  comm::InProcessTransport transport(executor, 1, {std::chrono::milliseconds(0), 0.0});
  std::int64_t delivered = 0;
  transport.attach("alpha", [](Message) {});
  transport.attach("bravo", [&](Message) { ++delivered; });
  for (auto _ : state) {
    for (int i = 0; i < batch; ++i)
      transport.send(progress("alpha", "bravo", i));
    executor.run_until_idle();
  }
  state.SetItemsProcessed(delivered);
}

void BM_InProcessRoundTrip(benchmark::State& state) {
  comm::SimulatedExecutor executor;
  comm::InProcessTransport transport(executor, 1, {std::chrono::milliseconds(0), 0.0});
  bool answered = false;
  transport.attach("alpha", [&](Message) { answered = true; });
  transport.attach("bravo", [&](Message m) { transport.send(progress("bravo", m.from, 0)); });
  std::vector<double> micros;
  int n = 0;
  for (auto _ : state) {
    answered = false;
    const auto start = Clock::now();
    transport.send(progress("alpha", "bravo", ++n));
    executor.run_until_idle();
    micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    if (!answered)
      return state.SkipWithError("no answer");
  }
  percentiles(state, std::move(micros));
}

}  // namespace

// A fixed number of iterations: each run starts a broker of its own, which Google Benchmark's
// search for an iteration count would do again and again.
BENCHMARK(BM_MqttThroughput)
    ->Arg(1000)
    ->Iterations(20)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MqttLinkThroughput)
    ->Arg(1000)
    ->Iterations(20)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MqttRoundTrip)->Iterations(2000)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InProcessThroughput)->Arg(1000)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_InProcessRoundTrip)->Iterations(2000)->UseRealTime()->Unit(benchmark::kMicrosecond);
