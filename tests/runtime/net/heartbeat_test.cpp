// Heartbeats over a link that carries traffic (interfaces/wire-format.md, "Liveness"): every frame
// is a sign of life, so a heartbeat goes only to a peer sent nothing for a heartbeat_interval.
// On the simulated clock over a memory link: deterministic.
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/net/memory_link.hpp>
#include <rapteam/net/reliable_transport.hpp>

#include "recording_log.hpp"

namespace rapteam::net {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

Message progress(const RapId& from, const RapId& to, int n) {
  return Message{from, to, msg::RoleProgress{"P", "r", from, static_cast<double>(n), false}};
}

struct Pair {
  explicit Pair(ReliableParams params) : memory(executor, log, milliseconds(1)) {
    params.incarnation = 10;
    a = std::make_unique<ReliableTransport>(executor, memory, log, params);
    params.incarnation = 20;
    b = std::make_unique<ReliableTransport>(executor, memory, log, params);
    a->attach("a", [this](const Message&) { ++delivered_to_a; });
    b->attach("b", [this](const Message&) { ++delivered_to_b; });
    a->on_peer_status("a", [this](const RapId&, PeerStatus s) { status_at_a.push_back(s); });
    b->on_peer_status("b", [this](const RapId&, PeerStatus s) { status_at_b.push_back(s); });
  }
  comm::SimulatedExecutor executor;
  testing::RecordingLog log;
  MemoryLink memory;
  std::unique_ptr<ReliableTransport> a;
  std::unique_ptr<ReliableTransport> b;
  int delivered_to_a = 0;
  int delivered_to_b = 0;
  std::vector<PeerStatus> status_at_a;
  std::vector<PeerStatus> status_at_b;
};

TEST(ReliableTransport, ALinkThatCarriesTrafficCarriesNoHeartbeatsYetNoPeerIsBelievedFailed) {
  ReliableParams params;
  params.heartbeat_interval = milliseconds(500);
  params.failure_time = seconds(2);
  Pair net(params);
  net.a->watch("a", "b");
  net.b->watch("b", "a");
  // a sends b a message every 100 ms for 6 s; b acknowledges each (after ack_delay).
  for (int i = 1; i <= 60; ++i) {
    net.executor.schedule_after(milliseconds(100) * i,
                                [&net, i] { net.a->send(progress("a", "b", i)); });
  }
  net.executor.run_for(seconds(6) + milliseconds(50));
  EXPECT_EQ(net.delivered_to_b, 60);
  EXPECT_EQ(net.a->counters().heartbeats, 0u);
  EXPECT_EQ(net.b->counters().heartbeats, 0u);
  EXPECT_TRUE(net.status_at_a.empty());
  EXPECT_TRUE(net.status_at_b.empty());

  // Quiet again: the heartbeats come back, one per interval each way, and keep both alive.
  net.executor.run_for(seconds(5));
  EXPECT_GE(net.a->counters().heartbeats, 9u);
  EXPECT_GE(net.b->counters().heartbeats, 9u);
  EXPECT_TRUE(net.status_at_a.empty());
  EXPECT_TRUE(net.status_at_b.empty());
}

TEST(ReliableTransport, AProxyThatOnlyReceivesStillSendsHeartbeatsEveryInterval) {
  // What b receives is no sign of b's life to a: b, sending nothing else, heartbeats as usual.
  ReliableParams params;
  params.heartbeat_interval = milliseconds(500);
  params.failure_time = seconds(2);
  params.ack_delay = seconds(10);  // no standalone acknowledgements: b sends nothing but these
  Pair net(params);
  net.b->watch("b", "a");
  net.a->send(progress("a", "b", 1));
  net.executor.run_for(seconds(3));
  EXPECT_EQ(net.delivered_to_b, 1);
  EXPECT_GE(net.b->counters().heartbeats, 5u);
  EXPECT_TRUE(net.status_at_a.empty());
}

}  // namespace
}  // namespace rapteam::net
