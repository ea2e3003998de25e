// ReliableTransport over MemoryLink (and FaultInjectingLink) on the simulated clock: delivery once
// and in order whatever the link does, acknowledgements and back-off, failure detection and
// incarnations. Deterministic: the faults come from seeded generators, time from the simulated
// executor.
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/net/fault_injecting_link.hpp>
#include <rapteam/net/memory_link.hpp>
#include <rapteam/net/reliable_transport.hpp>
#include <rapteam/wire/codec.hpp>

#include "recording_log.hpp"

namespace rapteam::net {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

Message progress(const RapId& from, const RapId& to, int n) {
  return Message{from, to, msg::RoleProgress{"P", "r", from, static_cast<double>(n), false}};
}
int number(const Message& m) {
  const auto* p = std::get_if<msg::RoleProgress>(&m.body);
  return p != nullptr ? static_cast<int>(p->progress) : -1;
}

struct Status {
  RapId peer;
  PeerStatus status;
  TimePoint at;
  friend bool operator==(const Status&, const Status&) = default;
};

// Two processes, "a" and "b", each with its own transport, over one memory link.
struct TwoProcesses {
  explicit TwoProcesses(Faults faults = {}, ReliableParams params = {})
      : memory(executor, log, milliseconds(1)), faulty(memory, faults) {
    ReliableParams pa = params;
    pa.incarnation = 10;
    ReliableParams pb = params;
    pb.incarnation = 20;
    a = std::make_unique<ReliableTransport>(executor, faulty, log, pa);
    b = std::make_unique<ReliableTransport>(executor, faulty, log, pb);
    a->attach("a", [this](Message m) { at_a.push_back(number(m)); });
    b->attach("b", [this](Message m) { at_b.push_back(number(m)); });
    a->on_peer_status("a", [this](const RapId& p, PeerStatus s) {
      status_at_a.push_back({p, s, executor.now()});
    });
  }

  comm::SimulatedExecutor executor;
  testing::RecordingLog log;
  MemoryLink memory;
  FaultInjectingLink faulty;
  std::unique_ptr<ReliableTransport> a;
  std::unique_ptr<ReliableTransport> b;
  std::vector<int> at_a;
  std::vector<int> at_b;
  std::vector<Status> status_at_a;
};

std::vector<int> one_to(int n) {
  std::vector<int> out;
  for (int i = 1; i <= n; ++i) {
    out.push_back(i);
  }
  return out;
}

TEST(ReliableTransport, DeliversEveryMessageInOrderOverAPerfectLink) {
  TwoProcesses net;
  for (int i = 1; i <= 100; ++i) {
    net.a->send(progress("a", "b", i));
  }
  net.executor.run_for(seconds(1));
  EXPECT_EQ(net.at_b, one_to(100));
  EXPECT_EQ(net.a->counters().retransmissions, 0u);
  EXPECT_EQ(
      net.b->counters().messages.delivered[static_cast<std::size_t>(MessageType::RoleProgress)],
      100u);
}

TEST(ReliableTransport, AcknowledgementsRideOnDataGoingBackOrFollowAfterTheAckDelay) {
  TwoProcesses net;
  net.b->watch("b", "a");  // each has heard the other's Hello: no Hello is owed
  net.executor.run_for(milliseconds(100));
  net.a->send(progress("a", "b", 1));
  net.executor.run_for(milliseconds(5));
  EXPECT_EQ(net.b->counters().acks, 0u);  // waiting for a ride
  net.executor.run_for(milliseconds(30));
  EXPECT_EQ(net.b->counters().acks, 1u);  // none came: a standalone Ack
  net.a->send(progress("a", "b", 2));
  net.executor.run_for(milliseconds(2));
  net.b->send(progress("b", "a", 1));  // carries the ack of 2
  net.executor.run_for(seconds(1));
  EXPECT_EQ(net.b->counters().acks, 1u);
  EXPECT_EQ(net.a->counters().retransmissions, 0u);
}

TEST(ReliableTransport, DropsAndDuplicatesNeverLoseReorderOrRepeatAMessage) {
  TwoProcesses net(Faults{.drop = 0.2, .duplicate = 0.1, .seed = 7});
  for (int i = 1; i <= 500; ++i) {
    net.a->send(progress("a", "b", i));
    net.b->send(progress("b", "a", i));
  }
  net.executor.run_for(seconds(60));
  EXPECT_EQ(net.at_b, one_to(500));
  EXPECT_EQ(net.at_a, one_to(500));
  EXPECT_GT(net.faulty.dropped(), 0u);
  EXPECT_GT(net.faulty.duplicated(), 0u);
  EXPECT_GT(net.b->counters().duplicates, 0u);  // they came, and were not delivered
}

TEST(ReliableTransport, FramesReorderedByAReconnectionAreDeliveredInTheOrderSent) {
  TwoProcesses net;
  net.a->send(progress("a", "b", 1));  // opens the link (Hello) before the reconnection
  net.executor.run_for(milliseconds(100));
  net.faulty.disconnect();
  for (int i = 2; i <= 50; ++i) {
    net.a->send(progress("a", "b", i));
  }
  net.faulty.reconnect();
  net.executor.run_for(seconds(10));
  EXPECT_EQ(net.at_b, one_to(50));
  EXPECT_GT(net.b->counters().held, 0u);
}

TEST(ReliableTransport, RetriesBackOffExponentiallyUpToTheMaximum) {
  ReliableParams params;
  params.retry_initial = milliseconds(100);
  params.retry_factor = 2;
  params.retry_max = milliseconds(400);
  params.detect_failures = false;
  TwoProcesses net({}, params);
  net.memory.set_silent("b", true);
  net.a->send(progress("a", "b", 1));
  // Retries at 100, 300 (100 + 200), 700 (+400), 1100 (+400, the maximum), 1500 ms.
  net.executor.run_until(TimePoint(milliseconds(99)));
  EXPECT_EQ(net.a->counters().retransmissions, 0u);
  net.executor.run_until(TimePoint(milliseconds(100)));
  EXPECT_EQ(net.a->counters().retransmissions, 1u);
  net.executor.run_until(TimePoint(milliseconds(299)));
  EXPECT_EQ(net.a->counters().retransmissions, 1u);
  net.executor.run_until(TimePoint(milliseconds(300)));
  EXPECT_EQ(net.a->counters().retransmissions, 2u);
  net.executor.run_until(TimePoint(milliseconds(700)));
  EXPECT_EQ(net.a->counters().retransmissions, 3u);
  net.executor.run_until(TimePoint(milliseconds(1500)));
  EXPECT_EQ(net.a->counters().retransmissions, 5u);
  net.memory.set_silent("b", false);
  net.executor.run_for(seconds(1));
  EXPECT_EQ(net.at_b, one_to(1));
}

TEST(ReliableTransport, APeerThatGoesSilentIsFailedAfterTheFailureTimeAndBackWhenHeardAgain) {
  ReliableParams params;
  params.heartbeat_interval = milliseconds(500);
  params.failure_time = seconds(3);
  TwoProcesses net({}, params);
  net.a->watch("a", "b");
  net.executor.run_for(seconds(10));
  EXPECT_TRUE(net.status_at_a.empty());  // heartbeats keep it alive
  net.memory.set_silent("b", true);
  TimePoint silent_from = net.executor.now();
  net.executor.run_for(seconds(10));
  ASSERT_EQ(net.status_at_a.size(), 1u);
  EXPECT_EQ(net.status_at_a[0].status, PeerStatus::Failed);
  // Last heard: the heartbeat before the silence (at most one interval earlier, plus the link's
  // 1 ms), and failed exactly failure_time after that.
  EXPECT_GE(net.status_at_a[0].at, silent_from + params.failure_time - params.heartbeat_interval);
  EXPECT_LE(net.status_at_a[0].at, silent_from + params.failure_time + milliseconds(1));
  net.memory.set_silent("b", false);
  net.executor.run_for(seconds(2));
  ASSERT_EQ(net.status_at_a.size(), 2u);
  EXPECT_EQ(net.status_at_a[1].status, PeerStatus::Back);
}

TEST(ReliableTransport, ARestartedPeerIsFailedThenBackAndItsNewRunIsDelivered) {
  TwoProcesses net;
  for (int i = 1; i <= 5; ++i) {
    net.b->send(progress("b", "a", i));
  }
  net.executor.run_for(seconds(1));
  EXPECT_EQ(net.at_a, one_to(5));
  // b's process restarts: a new transport, a later incarnation, numbering from 1 again.
  net.b.reset();
  ReliableParams restarted;
  restarted.incarnation = 21;
  net.b = std::make_unique<ReliableTransport>(net.executor, net.faulty, net.log, restarted);
  net.b->attach("b", [](Message) {});
  net.b->send(progress("b", "a", 6));
  net.executor.run_for(seconds(1));
  EXPECT_EQ(net.at_a, one_to(6));  // seq 1 of the new run is not a duplicate of the old seq 1
  ASSERT_EQ(net.status_at_a.size(), 2u);
  EXPECT_EQ(net.status_at_a[0].status, PeerStatus::Failed);
  EXPECT_EQ(net.status_at_a[1].status, PeerStatus::Back);
  EXPECT_TRUE(net.log.contains("b restarted (run 21 after 20): its state is lost"));
}

TEST(ReliableTransport, ARestartedReceiverGetsWhatWasNotYetAcknowledged) {
  TwoProcesses net;
  net.a->send(progress("a", "b", 1));
  net.executor.run_for(seconds(1));
  net.memory.set_silent("b", true);
  net.a->send(progress("a", "b", 2));  // lost while b is down
  net.executor.run_for(milliseconds(50));
  net.b.reset();
  net.memory.set_silent("b", false);
  ReliableParams restarted;
  restarted.incarnation = 21;
  net.b = std::make_unique<ReliableTransport>(net.executor, net.faulty, net.log, restarted);
  std::vector<int> at_new_b;
  net.b->attach("b", [&](Message m) { at_new_b.push_back(number(m)); });
  net.executor.run_for(seconds(5));
  // The new run has no state for a's link: a's Hello tells it the numbering stands at 2.
  EXPECT_EQ(at_new_b, std::vector<int>{2});
}

TEST(ReliableTransport, AFrameFromAPreviousRunIsDropped) {
  TwoProcesses net;
  net.b->send(progress("b", "a", 1));
  net.executor.run_for(seconds(1));
  wire::Frame late{wire::FrameKind::Data, "b", "a", 19, 1, 0, progress("b", "a", 99)};
  net.memory.inject("a", wire::encode(late));
  net.executor.run_for(seconds(1));
  EXPECT_EQ(net.at_a, one_to(1));
  EXPECT_TRUE(net.log.contains("dropped a late frame of b's previous run 19"));
}

TEST(ReliableTransport, AMalformedFrameIsDroppedAndLoggedWithItsReason) {
  TwoProcesses net;
  net.memory.inject("b", "\xa1\x67version\x02");  // {"version": 2}
  net.a->send(progress("a", "b", 1));
  net.executor.run_for(seconds(1));
  EXPECT_EQ(net.at_b, one_to(1));  // the link goes on
  EXPECT_EQ(net.memory.malformed(), 1u);
  EXPECT_TRUE(net.log.contains(
      "b: dropped a malformed frame: unsupported wire version 2 (this build speaks version 1)"));
}

TEST(ReliableTransport, AFrameAddressedToAnotherProxyIsRefusedAndLogged) {
  TwoProcesses net;
  net.b->attach("c", [](Message) {});
  wire::Frame wrong{wire::FrameKind::Heartbeat, "a", "b", 10, 1, 0, std::nullopt};
  // Arrives at c's endpoint but names b: a confused sender, refused.
  net.memory.inject("c", wire::encode(wrong));
  net.executor.run_for(milliseconds(10));
  EXPECT_EQ(net.b->counters().refused, 1u);
  EXPECT_TRUE(net.log.contains("not a frame for c from a peer"));
}

TEST(ReliableTransport, ByeIsNotAFailure) {
  ReliableParams params;
  params.failure_time = seconds(2);
  TwoProcesses net({}, params);
  net.a->watch("a", "b");
  net.executor.run_for(seconds(1));
  net.b->detach("b");
  net.executor.run_for(seconds(10));
  EXPECT_TRUE(net.status_at_a.empty());
  EXPECT_TRUE(net.log.contains("b said bye"));
}

// A link that knows liveness itself (as MQTT's last will does) and reports it.
class ReportingLink final : public Link {
 public:
  void open(const RapId&, FrameHandler, PeerHandler on_peer) override { on_peer_ = on_peer; }
  void close(const RapId&) override {}
  void send(const wire::Frame& frame) override { sent.push_back(frame.kind); }
  void report(const RapId& peer, PeerStatus status) { on_peer_(peer, status); }
  std::vector<wire::FrameKind> sent;

 private:
  PeerHandler on_peer_;
};

TEST(ReliableTransport, WithFailureDetectionOffItSendsNoHeartbeatsAndPassesOnTheLinksReports) {
  comm::SimulatedExecutor executor;
  testing::RecordingLog log;
  ReportingLink link;
  ReliableParams params;
  params.detect_failures = false;
  ReliableTransport t(executor, link, log, params);
  std::vector<PeerStatus> seen;
  t.on_peer_status("a", [&](const RapId&, PeerStatus s) { seen.push_back(s); });
  t.attach("a", [](Message) {});
  t.watch("a", "b");
  executor.run_for(seconds(60));
  EXPECT_EQ(link.sent, std::vector<wire::FrameKind>{wire::FrameKind::Hello});
  EXPECT_TRUE(seen.empty());
  link.report("b", PeerStatus::Failed);
  link.report("b", PeerStatus::Back);
  EXPECT_EQ(seen, (std::vector<PeerStatus>{PeerStatus::Failed, PeerStatus::Back}));
}

TEST(ReliableTransport, CountsMessagesByType) {
  TwoProcesses net;
  net.a->send(progress("a", "b", 1));
  net.a->send(Message{"a", "b", msg::PlanDecision{"P", std::nullopt, "a"}});
  net.executor.run_for(seconds(1));
  const auto& c = net.a->counters().messages;
  EXPECT_EQ(c.sent_of(MessageType::RoleProgress), 1u);
  EXPECT_EQ(c.sent_of(MessageType::PlanDecision), 1u);
  EXPECT_EQ(c.total_sent(), 2u);
}

TEST(ReliableTransport, AMessageFromAProxyNotAttachedIsDroppedAndLogged) {
  TwoProcesses net;
  net.a->send(progress("x", "b", 1));
  EXPECT_TRUE(net.log.contains("x is not attached to this transport"));
  EXPECT_EQ(net.a->counters().messages.lost[static_cast<std::size_t>(MessageType::RoleProgress)],
            1u);
}

// The transport's own timers, counted: what it schedules on its executor, the link's aside.
class CountingExecutor final : public Executor {
 public:
  explicit CountingExecutor(Executor& inner) : inner_(inner) {}
  TimePoint now() const override { return inner_.now(); }
  TimerId schedule_at(TimePoint at, Task task) override {
    ++scheduled;
    return inner_.schedule_at(at, std::move(task));
  }
  bool cancel(TimerId id) override { return inner_.cancel(id); }
  std::size_t scheduled = 0;

 private:
  Executor& inner_;
};

TEST(ReliableTransport, OneRetransmissionTimerServesAPeersWholeWindowNotOnePerMessage) {
  // Before: every message armed (and every acknowledgement cancelled) a timer of its own, the
  // largest cost of the sending path.
  comm::SimulatedExecutor executor;
  testing::RecordingLog log;
  MemoryLink memory(executor, log, milliseconds(1));
  CountingExecutor counted(executor);
  ReliableParams params;
  params.detect_failures = false;
  ReliableTransport a(counted, memory, log, params);
  params.incarnation = 2;
  ReliableTransport b(executor, memory, log, params);
  std::vector<int> at_b;
  a.attach("a", [](Message) {});
  b.attach("b", [&](Message m) { at_b.push_back(number(m)); });
  for (int i = 1; i <= 1000; ++i) {
    a.send(progress("a", "b", i));
  }
  EXPECT_EQ(counted.scheduled, 1u);
  executor.run_for(seconds(5));
  EXPECT_EQ(at_b, one_to(1000));
  EXPECT_EQ(a.counters().retransmissions, 0u);
  EXPECT_LE(counted.scheduled, 3u);  // the retry timer, and an ack timer for the Hello back
}

TEST(ReliableTransport, EachMessageIsSentAgainOnItsOwnDeadlineAndBackOffUnderThePeersOneTimer) {
  ReliableParams params;
  params.retry_initial = milliseconds(100);
  params.retry_factor = 2;
  params.retry_max = milliseconds(400);
  params.detect_failures = false;
  TwoProcesses net({}, params);
  net.memory.set_silent("b", true);
  net.a->send(progress("a", "b", 1));  // again at 100, 300, 700
  net.executor.run_until(TimePoint(milliseconds(50)));
  net.a->send(progress("a", "b", 2));  // again at 150, 350, 750
  const auto retransmissions_at = [&](int ms) {
    net.executor.run_until(TimePoint(milliseconds(ms)));
    return net.a->counters().retransmissions;
  };
  EXPECT_EQ(retransmissions_at(99), 0u);
  EXPECT_EQ(retransmissions_at(100), 1u);
  EXPECT_EQ(retransmissions_at(149), 1u);
  EXPECT_EQ(retransmissions_at(150), 2u);
  EXPECT_EQ(retransmissions_at(300), 3u);
  EXPECT_EQ(retransmissions_at(350), 4u);
  EXPECT_EQ(retransmissions_at(700), 5u);
  EXPECT_EQ(retransmissions_at(750), 6u);
  net.memory.set_silent("b", false);
  net.executor.run_for(seconds(2));
  EXPECT_EQ(net.at_b, one_to(2));
  const auto after = net.a->counters().retransmissions;
  net.executor.run_for(seconds(10));
  EXPECT_EQ(net.a->counters().retransmissions, after);  // acknowledged: the timer stopped
}

TEST(ReliableTransport, AFrameIsNotSentAgainWhileAcknowledgementsOfTheFramesBeforeItKeepComing) {
  // Before: each frame was sent again retry_initial after it was sent, however steadily the peer
  // acknowledged the ones ahead of it, so a queue longer than retry_initial (a burst, a loaded
  // machine, a slow link) was sent twice. Now the wait also counts from the last acknowledgement
  // that took frames off the window (TCP's rule), and only the frames sent before the first one
  // came back (at 320 ms: 150 ms there, the 20 ms ack delay, 150 ms back) are sent again.
  comm::SimulatedExecutor executor;
  testing::RecordingLog log;
  MemoryLink memory(executor, log, milliseconds(150));
  ReliableParams params;
  params.retry_initial = milliseconds(200);
  params.detect_failures = false;
  ReliableTransport a(executor, memory, log, params);
  params.incarnation = 2;
  ReliableTransport b(executor, memory, log, params);
  std::vector<int> at_b;
  a.attach("a", [](Message) {});
  b.attach("b", [&](Message m) { at_b.push_back(number(m)); });
  for (int i = 1; i <= 40; ++i) {  // one every 50 ms for 2 s
    a.send(progress("a", "b", i));
    executor.run_for(milliseconds(50));
  }
  executor.run_for(seconds(5));
  EXPECT_EQ(at_b, one_to(40));
  EXPECT_EQ(a.counters().retransmissions, 3u);  // those sent at 0, 50 and 100 ms
}

// A link whose frames to "b" can be made to wait in this process, as TCP's do behind a write.
class QueueingLink final : public Link {
 public:
  explicit QueueingLink(Link& inner) : inner_(inner) {}
  void open(const RapId& local, FrameHandler on_frame, PeerHandler on_peer) override {
    inner_.open(local, std::move(on_frame), std::move(on_peer));
  }
  void close(const RapId& local) override { inner_.close(local); }
  void send(const wire::Frame& frame) override { inner_.send(frame); }
  bool busy(const RapId&, const RapId& to) const override { return queueing && to == "b"; }
  bool queueing = false;

 private:
  Link& inner_;
};

TEST(ReliableTransport, AFrameIsNotSentAgainWhileTheLinkStillHoldsFramesForItsPeer) {
  // Before: a frame was sent again on its deadline even while the link had not yet written what
  // it already held for that peer (TCP behind a slow reader, a sanitizer build, a loaded
  // machine), so copies queued ahead of newer frames and of the acknowledgements going with
  // them. Now it waits while the link is busy, but no longer than retry_max since its last
  // transmission.
  comm::SimulatedExecutor executor;
  testing::RecordingLog log;
  MemoryLink memory(executor, log, milliseconds(1));
  QueueingLink link(memory);
  ReliableParams params;
  params.retry_initial = milliseconds(100);
  params.retry_max = seconds(1);
  params.detect_failures = false;
  ReliableTransport a(executor, link, log, params);
  params.incarnation = 2;
  ReliableTransport b(executor, link, log, params);
  std::vector<int> at_b;
  a.attach("a", [](Message) {});
  b.attach("b", [&](Message m) { at_b.push_back(number(m)); });
  memory.set_silent("b", true);
  link.queueing = true;
  a.send(progress("a", "b", 1));
  const auto retransmissions_at = [&](int ms) {
    executor.run_until(TimePoint(milliseconds(ms)));
    return a.counters().retransmissions;
  };
  EXPECT_EQ(retransmissions_at(999), 0u);
  EXPECT_EQ(retransmissions_at(1000), 1u);  // retry_max since it was sent: it may have been lost
  link.queueing = false;
  EXPECT_EQ(retransmissions_at(1199), 1u);
  EXPECT_EQ(retransmissions_at(1200), 2u);  // its own back-off again (200 ms) once the link is free
  memory.set_silent("b", false);
  executor.run_for(seconds(3));
  EXPECT_EQ(at_b, one_to(1));
}

TEST(ReliableTransport, OnceRoundTripsLongerThanRetryInitialAreMeasuredABurstIsNotSentTwice) {
  // Before: every frame's first wait was retry_initial, however long the round trip had been
  // measured to be, so over a slow link (here 300 ms each way against a 100 ms retry_initial; a
  // loaded machine or a sanitizer build did the same to TCP) a burst was sent two or three times,
  // each copy queued ahead of the acknowledgements that would have stopped the next. Now the first
  // wait is the smoothed round trip plus four times its variation (RFC 6298).
  comm::SimulatedExecutor executor;
  testing::RecordingLog log;
  MemoryLink memory(executor, log, milliseconds(300));
  ReliableParams params;
  params.retry_initial = milliseconds(100);
  params.detect_failures = false;
  ReliableTransport a(executor, memory, log, params);
  params.incarnation = 2;
  ReliableTransport b(executor, memory, log, params);
  std::vector<int> at_b;
  a.attach("a", [](Message) {});
  b.attach("b", [&](Message m) { at_b.push_back(number(m)); });
  for (int i = 1; i <= 5; ++i) {  // one at a time, each acknowledged before the next
    a.send(progress("a", "b", i));
    executor.run_for(seconds(2));
  }
  const auto learning = a.counters().retransmissions;
  EXPECT_GT(learning, 0u);  // the first ones were sent again before any round trip was known
  for (int i = 6; i <= 105; ++i) {
    a.send(progress("a", "b", i));
  }
  executor.run_for(seconds(5));
  EXPECT_EQ(at_b, one_to(105));
  EXPECT_EQ(a.counters().retransmissions, learning);
}

TEST(ReliableTransport, AWholeWindowDueAtOnceIsSentAgainAtMost64FramesAMillisecond) {
  // Before: every due frame went again in one turn, so a long window kept the acknowledgements
  // that made most of it unnecessary unread behind it, turn after turn (a storm under load).
  ReliableParams params;
  params.retry_initial = milliseconds(100);
  params.detect_failures = false;
  TwoProcesses net({}, params);
  net.memory.set_silent("b", true);
  for (int i = 1; i <= 200; ++i) {
    net.a->send(progress("a", "b", i));
  }
  const auto retransmissions_at = [&](int ms) {
    net.executor.run_until(TimePoint(milliseconds(ms)));
    return net.a->counters().retransmissions;
  };
  EXPECT_EQ(retransmissions_at(100), 64u);
  EXPECT_EQ(retransmissions_at(101), 128u);
  EXPECT_EQ(retransmissions_at(102), 192u);
  EXPECT_EQ(retransmissions_at(103), 200u);
  EXPECT_EQ(retransmissions_at(250), 200u);  // each waits its own back-off again (200 ms)
  net.memory.set_silent("b", false);
  net.executor.run_for(seconds(2));
  EXPECT_EQ(net.at_b, one_to(200));
}

TEST(ReliableTransport, AProxyThatDetachesItselfWhileAMessageIsDeliveredIsNotTouchedAfterwards) {
  // Before: the acknowledgement was scheduled on the peer's state after the delivery, which the
  // handler had destroyed by detaching (a use after free AddressSanitizer reports).
  comm::SimulatedExecutor executor;
  testing::RecordingLog log;
  MemoryLink memory(executor, log, milliseconds(1));
  ReliableTransport a(executor, memory, log, {});
  ReliableParams pb;
  pb.incarnation = 2;
  ReliableTransport b(executor, memory, log, pb);
  int delivered = 0;
  a.attach("a", [](Message) {});
  b.attach("b", [&](Message) {
    ++delivered;
    b.detach("b");
  });
  a.send(progress("a", "b", 1));
  a.send(progress("a", "b", 2));
  executor.run_for(seconds(1));
  EXPECT_EQ(delivered, 1);
}

}  // namespace
}  // namespace rapteam::net
