// The wire codec per message type, and ReliableTransport over a MemoryLink beside the in-process
// transport, on the simulated clock: messages per second of CPU between two proxies' transports
// (the link's latency is simulated time, so it costs nothing here; what is measured is the
// protocol and the codec). Run: build/release/bench/runtime/net_bench [--benchmark_format=json].
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <rapteam/comm/in_process_transport.hpp>
#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/net/memory_link.hpp>
#include <rapteam/net/reliable_transport.hpp>
#include <rapteam/wire/codec.hpp>

#include "../../tests/runtime/net/random_frames.hpp"

namespace {

using namespace rapteam;

wire::Frame frame_of(MessageType type) {
  wire::testing::RandomFrames random(1000 + static_cast<std::uint64_t>(type));
  return random.frame(wire::FrameKind::Data, type);
}

void BM_Encode(benchmark::State& state) {
  auto type = static_cast<MessageType>(state.range(0));
  wire::Frame frame = frame_of(type);
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::string encoded = wire::encode(frame);
    bytes += encoded.size();
    benchmark::DoNotOptimize(encoded);
  }
  state.SetLabel(std::string(to_string(type)));
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}

void BM_Decode(benchmark::State& state) {
  auto type = static_cast<MessageType>(state.range(0));
  std::string encoded = wire::encode(frame_of(type));
  for (auto _ : state) {
    benchmark::DoNotOptimize(wire::decode(encoded));
  }
  state.SetLabel(std::string(to_string(type)) + ", " + std::to_string(encoded.size()) + " B");
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * encoded.size()));
}

void BM_StreamDecoder(benchmark::State& state) {
  std::string stream;
  for (std::size_t t = 0; t < kMessageTypeCount; ++t) {
    stream += wire::encode_for_stream(frame_of(static_cast<MessageType>(t)));
  }
  for (auto _ : state) {
    wire::StreamDecoder decoder;
    benchmark::DoNotOptimize(decoder.feed(stream));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kMessageTypeCount));
}

Message role_progress(int n) {
  return Message{"a", "b",
                 msg::RoleProgress{"Fight Fire[location=b3]", "Primary", "a",
                                   static_cast<double>(n) / 1000.0, false}};
}

// a sends `batch` messages to b, and the executor runs until all arrived (and were acknowledged).
void BM_InProcessTransport(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  comm::SimulatedExecutor executor;
  comm::InProcessTransport transport(executor, 1, {std::chrono::milliseconds(1), 0.0});
  std::uint64_t delivered = 0;
  transport.attach("a", [](Message) {});
  transport.attach("b", [&](Message) { ++delivered; });
  for (auto _ : state) {
    for (int i = 0; i < batch; ++i) {
      transport.send(role_progress(i));
    }
    executor.run_for(std::chrono::milliseconds(100));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(delivered));
}

void BM_ReliableTransportOverMemoryLink(benchmark::State& state) {
  const int batch = static_cast<int>(state.range(0));
  comm::SimulatedExecutor executor;
  NullLogSink log;
  net::MemoryLink link(executor, log, std::chrono::milliseconds(1));
  net::ReliableParams pa;
  pa.incarnation = 1;
  net::ReliableParams pb;
  pb.incarnation = 2;
  net::ReliableTransport a(executor, link, log, pa);
  net::ReliableTransport b(executor, link, log, pb);
  std::uint64_t delivered = 0;
  a.attach("a", [](Message) {});
  b.attach("b", [&](Message) { ++delivered; });
  for (auto _ : state) {
    for (int i = 0; i < batch; ++i) {
      a.send(role_progress(i));
    }
    executor.run_for(std::chrono::milliseconds(100));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(delivered));
  state.counters["frames_per_message"] = static_cast<double>(link.frames_sent()) /
                                         static_cast<double>(std::max<std::uint64_t>(1, delivered));
}

}  // namespace

BENCHMARK(BM_Encode)->DenseRange(0, static_cast<int>(rapteam::kMessageTypeCount) - 1);
BENCHMARK(BM_Decode)->DenseRange(0, static_cast<int>(rapteam::kMessageTypeCount) - 1);
BENCHMARK(BM_StreamDecoder);
BENCHMARK(BM_InProcessTransport)->Arg(1)->Arg(100);
BENCHMARK(BM_ReliableTransportOverMemoryLink)->Arg(1)->Arg(100);
