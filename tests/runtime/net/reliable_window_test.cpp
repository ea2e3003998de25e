// ReliableTransport's view of its send windows (awaiting_acknowledgement, which rapteam proxy
// --until-idle asks on every check) and its heartbeats, on a memory link and the simulated clock.
#include <cstddef>
#include <memory>
#include <utility>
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

// Process "a" (proxies a and a2) and process "b" (proxies b and c) on one memory link.
struct TwoProcesses {
  explicit TwoProcesses(ReliableParams params = {}) : memory(executor, log, milliseconds(1)) {
    ReliableParams pa = params;
    pa.incarnation = 10;
    ReliableParams pb = params;
    pb.incarnation = 20;
    a = std::make_unique<ReliableTransport>(executor, memory, log, pa);
    b = std::make_unique<ReliableTransport>(executor, memory, log, pb);
    a->attach("a", [](Message) {});
    a->attach("a2", [](Message) {});
    b->attach("b", [](Message) {});
    b->attach("c", [](Message) {});
  }

  comm::SimulatedExecutor executor;
  testing::RecordingLog log;
  MemoryLink memory;
  std::unique_ptr<ReliableTransport> a;
  std::unique_ptr<ReliableTransport> b;
};

TEST(ReliableTransport, AwaitingAcknowledgementCountsEveryLinksWindowUntilItIsAcknowledged) {
  TwoProcesses net;
  EXPECT_EQ(net.a->awaiting_acknowledgement(), 0u);
  for (int i = 1; i <= 3; ++i) {
    net.a->send(progress("a", "b", i));
  }
  net.a->send(progress("a", "c", 1));
  net.a->send(progress("a2", "b", 1));
  EXPECT_EQ(net.a->awaiting_acknowledgement(), 5u);
  net.executor.run_for(seconds(1));  // delivered, and acknowledged after the ack delay
  EXPECT_EQ(net.a->awaiting_acknowledgement(), 0u);
  EXPECT_EQ(net.b->awaiting_acknowledgement(), 0u);
}

TEST(ReliableTransport, AwaitingAcknowledgementLeavesOutAFailedPeerUntilItIsBack) {
  ReliableParams params;
  params.heartbeat_interval = milliseconds(500);
  params.failure_time = seconds(3);
  TwoProcesses net(params);
  // What a's proxy would read when it hears of b, on each report.
  std::vector<std::pair<PeerStatus, std::size_t>> seen;
  net.a->on_peer_status("a", [&](const RapId& peer, PeerStatus status) {
    if (peer == "b") {
      seen.emplace_back(status, net.a->awaiting_acknowledgement());
    }
  });
  net.a->watch("a", "c");
  net.b->watch("b", "a");
  net.executor.run_for(seconds(1));
  net.memory.set_silent("b", true);
  net.a->send(progress("a", "b", 1));
  net.a->send(progress("a", "b", 2));
  net.a->send(progress("a", "c", 1));
  EXPECT_EQ(net.a->awaiting_acknowledgement(), 3u);
  // b is silent: believed failed after the failure time, its two messages no longer awaited;
  // c answered, and acknowledged its one long before.
  net.executor.run_for(seconds(5));
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0], std::make_pair(PeerStatus::Failed, std::size_t{0}));
  EXPECT_EQ(net.a->awaiting_acknowledgement(), 0u);
  net.a->send(progress("a", "b", 3));  // to a failed peer: not awaited either
  EXPECT_EQ(net.a->awaiting_acknowledgement(), 0u);
  // Heard again (its heartbeat): back, its three awaited again until they are acknowledged.
  net.memory.set_silent("b", false);
  net.executor.run_for(seconds(20));
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[1], std::make_pair(PeerStatus::Back, std::size_t{3}));
  EXPECT_EQ(net.a->awaiting_acknowledgement(), 0u);
}

TEST(ReliableTransport, AwaitingAcknowledgementForgetsTheWindowsOfAProxyThatDetached) {
  TwoProcesses net;
  net.memory.set_silent("b", true);
  net.a->send(progress("a", "b", 1));
  net.a->send(progress("a2", "b", 1));
  net.a->send(progress("a2", "b", 2));
  EXPECT_EQ(net.a->awaiting_acknowledgement(), 3u);
  net.a->detach("a2");  // what it had not had acknowledged is given up
  EXPECT_EQ(net.a->awaiting_acknowledgement(), 1u);
}

TEST(ReliableTransport, TheHelloAnsweringANewPeerCarriesTheAcknowledgementOfItsFirstMessages) {
  TwoProcesses net;
  net.a->send(progress("a", "b", 1));  // a Hello, then the message
  net.a->send(progress("a", "b", 2));
  net.executor.run_for(milliseconds(5));
  EXPECT_EQ(net.b->counters().hellos, 0u);  // b's answer waits the ack delay for a ride
  net.executor.run_for(milliseconds(500));  // before the first heartbeats
  // b's one frame back, its Hello, acknowledged both: no standalone Ack, nothing sent again.
  EXPECT_EQ(net.b->counters().hellos, 1u);
  EXPECT_EQ(net.b->counters().acks, 0u);
  EXPECT_EQ(net.memory.frames_sent(), 4u);
  EXPECT_EQ(net.a->awaiting_acknowledgement(), 0u);
  EXPECT_EQ(net.a->counters().retransmissions, 0u);
}

TEST(ReliableTransport, AMessageToANewPeerSentBeforeTheHelloOwedToItGoesAfterThatHello) {
  TwoProcesses net;
  net.a->send(progress("a", "b", 1));
  net.executor.run_for(milliseconds(5));
  net.b->send(progress("b", "a", 1));  // the Hello owed goes first, with the acknowledgement
  EXPECT_EQ(net.b->counters().hellos, 1u);
  net.executor.run_for(seconds(1));
  EXPECT_EQ(net.b->counters().hellos, 1u);
  EXPECT_EQ(net.b->counters().acks, 0u);
  EXPECT_EQ(net.a->awaiting_acknowledgement(), 0u);
  EXPECT_EQ(net.b->awaiting_acknowledgement(), 0u);
  EXPECT_EQ(
      net.a->counters().messages.delivered[static_cast<std::size_t>(MessageType::RoleProgress)],
      1u);
}

}  // namespace
}  // namespace rapteam::net
