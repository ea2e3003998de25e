// MqttLink through a real Mosquitto broker on a free loopback port, running the shipped
// configuration (examples/deployment/mosquitto/). Every wait is bounded (kPatience); nothing
// asserts how long anything took.
#include <csignal>
#include <map>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/asio/post.hpp>
#include <gtest/gtest.h>

#include <rapteam/net/mqtt_batch.hpp>

#include "mqtt_test_support.hpp"

namespace rapteam::net::mqtt_test {
namespace {

using testing::BrokerOptions;
using testing::ChildProcess;
using testing::MosquittoBroker;
using State = MqttConnection::State;

class MqttLinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    BrokerOptions options;
    options.users = team_users();
    broker_ = std::make_unique<MosquittoBroker>(std::move(options));
  }

  MqttConfig config() const { return team_config(broker_->port()); }

  bool connected(const MqttLink& link, const RapId& proxy) {
    return run_until(io_, [&] { return link.connection(proxy).state == State::Connected; });
  }

  boost::asio::io_context io_;
  RecordingLog log_;
  std::unique_ptr<MosquittoBroker> broker_;
};

TEST_F(MqttLinkTest, FramesFlowBetweenTwoProxiesThroughTheBrokerInTheOrderSent) {
  MqttLink alpha_link(io_, config(), log_);
  MqttLink bravo_link(io_, config(), log_);
  std::vector<wire::Frame> at_alpha, at_bravo;
  alpha_link.open("alpha", [&](wire::Frame f) { at_alpha.push_back(std::move(f)); }, {});
  bravo_link.open("bravo", [&](wire::Frame f) { at_bravo.push_back(std::move(f)); }, {});
  ASSERT_TRUE(connected(alpha_link, "alpha")) << log_.all();
  ASSERT_TRUE(connected(bravo_link, "bravo")) << log_.all();

  for (std::uint64_t seq = 1; seq <= 50; ++seq)
    alpha_link.send(data_frame("alpha", "bravo", seq));
  bravo_link.send(data_frame("bravo", "alpha", 1));
  ASSERT_TRUE(run_until(io_, [&] { return at_bravo.size() >= 50 && !at_alpha.empty(); }))
      << at_bravo.size() << " frames at bravo\n"
      << log_.all();

  ASSERT_EQ(at_bravo.size(), 50u);
  for (std::uint64_t seq = 1; seq <= 50; ++seq)
    EXPECT_EQ(summary(at_bravo[seq - 1]), summary(data_frame("alpha", "bravo", seq)));
  ASSERT_EQ(at_alpha.size(), 1u);
  EXPECT_EQ(summary(at_alpha[0]), summary(data_frame("bravo", "alpha", 1)));
  EXPECT_EQ(alpha_link.dropped() + bravo_link.dropped(), 0u);
}

TEST_F(MqttLinkTest, FramesToOneTeammateInOneTurnGoInOneMessageAndArriveInOrder) {
  MqttLink alpha_link(io_, config(), log_);
  MqttLink bravo_link(io_, config(), log_);
  std::vector<wire::Frame> at_bravo, at_charlie;
  alpha_link.open("alpha", {}, {});
  bravo_link.open("bravo", [&](wire::Frame f) { at_bravo.push_back(std::move(f)); }, {});
  bravo_link.open("charlie", [&](wire::Frame f) { at_charlie.push_back(std::move(f)); }, {});
  ASSERT_TRUE(connected(alpha_link, "alpha")) << log_.all();
  ASSERT_TRUE(connected(bravo_link, "bravo")) << log_.all();
  ASSERT_TRUE(connected(bravo_link, "charlie")) << log_.all();

  // One turn (a handler): five frames for bravo, one for charlie. Two messages for the broker.
  std::uint64_t waiting = 0;
  boost::asio::post(io_, [&] {
    for (std::uint64_t seq = 1; seq <= 5; ++seq)
      alpha_link.send(data_frame("alpha", "bravo", seq));
    alpha_link.send(data_frame("alpha", "charlie", 1));
    waiting = alpha_link.unacknowledged("alpha");  // waiting for the turn's end counts
  });
  ASSERT_TRUE(run_until(io_, [&] { return at_bravo.size() >= 5 && !at_charlie.empty(); }))
      << log_.all();
  EXPECT_EQ(waiting, 6u);
  EXPECT_EQ(alpha_link.published(), 2u);
  ASSERT_EQ(at_bravo.size(), 5u);
  for (std::uint64_t seq = 1; seq <= 5; ++seq)
    EXPECT_EQ(summary(at_bravo[seq - 1]), summary(data_frame("alpha", "bravo", seq)));
  EXPECT_EQ(summary(at_charlie.at(0)), summary(data_frame("alpha", "charlie", 1)));

  // A frame of the next turn is a message of its own; so is each frame sent while the io_context
  // does not run (there is no turn to wait for).
  boost::asio::post(io_, [&] { alpha_link.send(data_frame("alpha", "bravo", 6)); });
  ASSERT_TRUE(run_until(io_, [&] { return at_bravo.size() >= 6; })) << log_.all();
  EXPECT_EQ(alpha_link.published(), 3u);
  alpha_link.send(data_frame("alpha", "bravo", 7));
  alpha_link.send(data_frame("alpha", "bravo", 8));
  EXPECT_EQ(alpha_link.published(), 5u);
  ASSERT_TRUE(run_until(io_, [&] { return at_bravo.size() >= 8; })) << log_.all();
  for (std::uint64_t seq = 6; seq <= 8; ++seq)
    EXPECT_EQ(at_bravo.at(seq - 1).seq, seq);
  EXPECT_EQ(alpha_link.dropped() + bravo_link.dropped(), 0u);
}

// Frames wait for the end of the turn; a proxy that leaves in the same turn must not leave them
// behind (they go before its "left", as they would have before batching).
TEST_F(MqttLinkTest, FramesSentJustBeforeCloseStillArrive) {
  MqttLink alpha_link(io_, config(), log_);
  MqttLink bravo_link(io_, config(), log_);
  std::vector<wire::Frame> at_bravo;
  alpha_link.open("alpha", {}, {});
  bravo_link.open("bravo", [&](wire::Frame f) { at_bravo.push_back(std::move(f)); }, {});
  ASSERT_TRUE(connected(alpha_link, "alpha")) << log_.all();
  ASSERT_TRUE(connected(bravo_link, "bravo")) << log_.all();

  boost::asio::post(io_, [&] {
    for (std::uint64_t seq = 1; seq <= 3; ++seq)
      alpha_link.send(data_frame("alpha", "bravo", seq));
    alpha_link.close("alpha");  // in the same turn
  });
  ASSERT_TRUE(run_until(io_, [&] { return at_bravo.size() >= 3; })) << log_.all();
  ASSERT_EQ(at_bravo.size(), 3u);
  for (std::uint64_t seq = 1; seq <= 3; ++seq)
    EXPECT_EQ(at_bravo[seq - 1].seq, seq);
}

TEST_F(MqttLinkTest, ABatchWithAForgedFrameIsDroppedWholeAndAGoodBatchIsTaken) {
  MqttLink bravo_link(io_, config(), log_);
  std::vector<wire::Frame> at_bravo;
  bravo_link.open("bravo", [&](wire::Frame f) { at_bravo.push_back(std::move(f)); }, {});
  ASSERT_TRUE(connected(bravo_link, "bravo")) << log_.all();

  RawClient charlie(broker_->port(), "raw-charlie", "charlie", "charlie-secret");
  ASSERT_EQ(charlie.wait_connected(), 0);
  const auto batch = [](std::vector<wire::Frame> frames) {
    std::vector<std::string> encoded;
    for (const auto& frame : frames)
      encoded.push_back(wire::encode(frame));
    return mqtt::pack(std::move(encoded), wire::Limits{}.max_frame_bytes).at(0);
  };
  ASSERT_TRUE(charlie.publish(
      "rapteam/bravo/inbox/charlie",
      batch({data_frame("charlie", "bravo", 1), data_frame("alpha", "bravo", 2)})));  // forged
  ASSERT_TRUE(charlie.publish(
      "rapteam/bravo/inbox/charlie",
      batch({data_frame("charlie", "bravo", 3), data_frame("charlie", "bravo", 4)})));
  ASSERT_TRUE(run_until(io_, [&] { return at_bravo.size() >= 2; })) << log_.all();
  ASSERT_EQ(at_bravo.size(), 2u);
  EXPECT_EQ(at_bravo[0].seq, 3u);
  EXPECT_EQ(at_bravo[1].seq, 4u);
  EXPECT_EQ(bravo_link.dropped(), 1u);
  EXPECT_NE(log_.find("bravo", "frame 2 of 2 in the batch claims to be from 'alpha'"), nullptr)
      << log_.all();
}

TEST_F(MqttLinkTest, AProxyBrieflyAwayReceivesWhatWasSentMeanwhile) {
  MqttLink alpha_link(io_, config(), log_);
  MqttLink bravo_link(io_, config(), log_);
  std::vector<wire::Frame> at_bravo;
  alpha_link.open("alpha", {}, {});
  bravo_link.open("bravo", [&](wire::Frame f) { at_bravo.push_back(std::move(f)); }, {});
  ASSERT_TRUE(connected(alpha_link, "alpha")) << log_.all();
  ASSERT_TRUE(connected(bravo_link, "bravo")) << log_.all();

  bravo_link.close("bravo");
  for (std::uint64_t seq = 1; seq <= 5; ++seq)
    alpha_link.send(data_frame("alpha", "bravo", seq));
  // Every frame is at the broker, queued on bravo's persistent session, before bravo is back.
  ASSERT_TRUE(run_until(io_, [&] { return alpha_link.unacknowledged("alpha") == 0; }));
  EXPECT_TRUE(at_bravo.empty());

  bravo_link.open("bravo", [&](wire::Frame f) { at_bravo.push_back(std::move(f)); }, {});
  ASSERT_TRUE(run_until(io_, [&] { return at_bravo.size() >= 5; })) << log_.all();
  ASSERT_EQ(at_bravo.size(), 5u);
  for (std::uint64_t seq = 1; seq <= 5; ++seq)
    EXPECT_EQ(at_bravo[seq - 1].seq, seq);
}

TEST_F(MqttLinkTest, ACleanLeaveIsNotAFailureNorIsComingBackAfterIt) {
  MqttLink alpha_link(io_, config(), log_);
  MqttLink bravo_link(io_, config(), log_);
  MqttLink charlie_link(io_, config(), log_);
  std::vector<std::pair<RapId, PeerStatus>> seen;
  std::vector<wire::Frame> at_alpha;
  alpha_link.open(
      "alpha", [&](wire::Frame f) { at_alpha.push_back(std::move(f)); },
      [&](const RapId& peer, PeerStatus s) { seen.emplace_back(peer, s); });
  bravo_link.open("bravo", {}, {});
  charlie_link.open("charlie", {}, {});
  ASSERT_TRUE(connected(alpha_link, "alpha")) << log_.all();
  ASSERT_TRUE(connected(bravo_link, "bravo")) << log_.all();
  ASSERT_TRUE(connected(charlie_link, "charlie")) << log_.all();

  // close() returns once the broker has "left". A frame published after that reaches alpha after
  // "left" does (one client's messages arrive in the order the broker took them): once alpha has
  // the frame, it has seen bravo leave, and reported nothing.
  bravo_link.close("bravo");
  charlie_link.send(data_frame("charlie", "alpha", 1));
  ASSERT_TRUE(run_until(io_, [&] { return at_alpha.size() >= 1; })) << log_.all();
  EXPECT_TRUE(seen.empty()) << seen.size() << " peer reports";

  // Coming back after a clean leave is not "Back" either: bravo was never believed failed.
  bravo_link.open("bravo", {}, {});
  ASSERT_TRUE(connected(bravo_link, "bravo")) << log_.all();
  ASSERT_TRUE(run_until(io_, [&] { return bravo_link.unacknowledged("bravo") == 0; }));
  charlie_link.send(data_frame("charlie", "alpha", 2));
  ASSERT_TRUE(run_until(io_, [&] { return at_alpha.size() >= 2; })) << log_.all();
  EXPECT_TRUE(seen.empty()) << seen.size() << " peer reports";
}

// Regression: stop() raised its stop flag before libmosquitto's network thread had written the
// DISCONNECT, so the thread, woken by the broker's acknowledgement of "left", could return with
// it still queued; the broker saw the socket drop and published the will, and teammates believed
// a proxy failed that had left cleanly (once in a CI run). Many leaves in a row make that race
// all but certain to show.
TEST_F(MqttLinkTest, RepeatedCleanLeavesAreNeverReportedAsFailures) {
  MqttLink alpha_link(io_, config(), log_);
  MqttLink bravo_link(io_, config(), log_);
  MqttLink charlie_link(io_, config(), log_);
  std::vector<std::pair<RapId, PeerStatus>> seen;
  std::size_t at_alpha = 0;
  alpha_link.open(
      "alpha", [&](wire::Frame) { ++at_alpha; },
      [&](const RapId& peer, PeerStatus s) { seen.emplace_back(peer, s); });
  charlie_link.open("charlie", {}, {});
  ASSERT_TRUE(connected(alpha_link, "alpha")) << log_.all();
  ASSERT_TRUE(connected(charlie_link, "charlie")) << log_.all();

  constexpr std::uint64_t kLeaves = 30;
  for (std::uint64_t leave = 1; leave <= kLeaves; ++leave) {
    bravo_link.open("bravo", {}, {});
    ASSERT_TRUE(connected(bravo_link, "bravo")) << log_.all();
    bravo_link.close("bravo");
    // Published after bravo's leave was settled: when alpha has it, a will would have come first.
    charlie_link.send(data_frame("charlie", "alpha", leave));
    ASSERT_TRUE(run_until(io_, [&] { return at_alpha >= leave; })) << log_.all();
  }
  EXPECT_TRUE(seen.empty()) << seen.size() << " peer reports\n" << log_.all();
}

TEST_F(MqttLinkTest, DestroyingALinkLeavesCleanlyForEveryProxyStillOpen) {
  MqttLink alpha_link(io_, config(), log_);
  std::vector<std::pair<RapId, PeerStatus>> seen;
  alpha_link.open("alpha", {},
                  [&](const RapId& peer, PeerStatus s) { seen.emplace_back(peer, s); });
  ASSERT_TRUE(connected(alpha_link, "alpha")) << log_.all();
  {
    MqttLink bravo_link(io_, config(), log_);
    bravo_link.open("bravo", {}, {});
    bravo_link.open("charlie", {}, {});
    ASSERT_TRUE(connected(bravo_link, "bravo")) << log_.all();
    ASSERT_TRUE(connected(bravo_link, "charlie")) << log_.all();
  }  // the destructor closes both
  RawClient watcher(broker_->port(), "watcher", "alpha", "alpha-secret");
  ASSERT_EQ(watcher.wait_connected(), 0);
  ASSERT_TRUE(watcher.subscribe("rapteam/+/status"));
  const auto statuses = watcher.wait_received(3);  // retained: alpha, bravo, charlie
  std::map<std::string, std::string> by_topic(statuses.begin(), statuses.end());
  EXPECT_EQ(by_topic["rapteam/bravo/status"], "left");
  EXPECT_EQ(by_topic["rapteam/charlie/status"], "left");
  EXPECT_EQ(by_topic["rapteam/alpha/status"], "online");
  EXPECT_NE(log_.find("charlie", "mqtt: left"), nullptr) << log_.all();
  EXPECT_TRUE(seen.empty());
}

TEST_F(MqttLinkTest, AProxyKilledWithoutDisconnectingIsReportedFailedByItsLastWill) {
  MqttLink alpha_link(io_, config(), log_);
  std::vector<std::pair<RapId, PeerStatus>> seen;
  alpha_link.open("alpha", {},
                  [&](const RapId& peer, PeerStatus s) { seen.emplace_back(peer, s); });
  ASSERT_TRUE(connected(alpha_link, "alpha")) << log_.all();

  ChildProcess bravo(
      {RAPTEAM_MQTT_TEST_PEER, std::to_string(broker_->port()), "bravo", "bravo-secret"},
      testing::ChildOutput::Capture);
  ASSERT_EQ(bravo.read_line(kPatience), "connected");

  bravo.kill(SIGKILL);  // no DISCONNECT: the broker publishes bravo's will
  ASSERT_TRUE(bravo.wait(kPatience));

  ASSERT_TRUE(run_until(io_, [&] { return !seen.empty(); })) << log_.all();
  EXPECT_EQ(seen, (std::vector<std::pair<RapId, PeerStatus>>{{"bravo", PeerStatus::Failed}}));
  EXPECT_NE(log_.find("alpha", "'bravo' failed"), nullptr) << log_.all();
}

TEST_F(MqttLinkTest, AKilledProxyIsBackWhenItReconnectsAndReceivesWhatWasSentMeanwhile) {
  MqttLink alpha_link(io_, config(), log_);
  std::vector<std::pair<RapId, PeerStatus>> seen;
  alpha_link.open("alpha", {},
                  [&](const RapId& peer, PeerStatus s) { seen.emplace_back(peer, s); });
  ASSERT_TRUE(connected(alpha_link, "alpha")) << log_.all();
  const std::vector<std::string> bravo_command = {
      RAPTEAM_MQTT_TEST_PEER, std::to_string(broker_->port()), "bravo", "bravo-secret"};
  {
    ChildProcess bravo(bravo_command, testing::ChildOutput::Capture);
    ASSERT_EQ(bravo.read_line(kPatience), "connected");
    bravo.kill(SIGKILL);
    ASSERT_TRUE(bravo.wait(kPatience));
  }
  ASSERT_TRUE(run_until(io_, [&] { return seen.size() >= 1; })) << log_.all();
  for (std::uint64_t seq = 1; seq <= 3; ++seq)
    alpha_link.send(data_frame("alpha", "bravo", seq));
  ASSERT_TRUE(run_until(io_, [&] { return alpha_link.unacknowledged("alpha") == 0; }));

  ChildProcess bravo(bravo_command, testing::ChildOutput::Capture);
  std::vector<std::string> lines;
  while (lines.size() < 4) {  // "connected" and three frames, in whichever order they come
    auto line = bravo.read_line(kPatience);
    ASSERT_TRUE(line) << "bravo printed only:\n" << ::testing::PrintToString(lines);
    lines.push_back(*line);
  }
  std::vector<std::string> frames;
  for (const auto& line : lines)
    if (line.starts_with("frame "))
      frames.push_back(line);
  EXPECT_EQ(frames, (std::vector<std::string>{"frame alpha 1", "frame alpha 2", "frame alpha 3"}));

  ASSERT_TRUE(run_until(io_, [&] { return seen.size() >= 2; })) << log_.all();
  EXPECT_EQ(seen, (std::vector<std::pair<RapId, PeerStatus>>{{"bravo", PeerStatus::Failed},
                                                             {"bravo", PeerStatus::Back}}));
}

TEST_F(MqttLinkTest, ATeammateAlreadyFailedWhenAProxyStartsIsReportedFailed) {
  {
    ChildProcess bravo(
        {RAPTEAM_MQTT_TEST_PEER, std::to_string(broker_->port()), "bravo", "bravo-secret"},
        testing::ChildOutput::Capture);
    ASSERT_EQ(bravo.read_line(kPatience), "connected");
    bravo.kill(SIGKILL);
    ASSERT_TRUE(bravo.wait(kPatience));
  }
  // The will is retained: a proxy that starts later learns it at subscription.
  MqttLink alpha_link(io_, config(), log_);
  std::vector<std::pair<RapId, PeerStatus>> seen;
  alpha_link.open("alpha", {},
                  [&](const RapId& peer, PeerStatus s) { seen.emplace_back(peer, s); });
  ASSERT_TRUE(run_until(io_, [&] { return !seen.empty(); })) << log_.all();
  EXPECT_EQ(seen, (std::vector<std::pair<RapId, PeerStatus>>{{"bravo", PeerStatus::Failed}}));
}

TEST_F(MqttLinkTest, WrongCredentialsAreRefusedByTheBrokerAndReportedClearly) {
  MqttConfig wrong = config();
  wrong.credentials["bravo"].password = "not-bravos-password";
  MqttLink link(io_, wrong, log_);
  std::vector<MqttConnection> changes;
  link.on_connection([&](const RapId& proxy, const MqttConnection& c) {
    EXPECT_EQ(proxy, "bravo");
    changes.push_back(c);
  });
  link.open("bravo", {}, {});
  ASSERT_TRUE(run_until(io_, [&] { return link.connection("bravo").state == State::Refused; }))
      << log_.all();
  EXPECT_NE(link.connection("bravo").reason.find("not authorised"), std::string::npos)
      << link.connection("bravo").reason;
  ASSERT_FALSE(changes.empty());
  EXPECT_EQ(changes.back().state, State::Refused);
  const auto* line = log_.find("bravo", "refused the connection");
  ASSERT_NE(line, nullptr) << log_.all();
  EXPECT_EQ(line->level, LogLevel::Error);
  EXPECT_NE(line->text.find("127.0.0.1:" + std::to_string(broker_->port())), std::string::npos);
}

TEST_F(MqttLinkTest, AProxyWithoutCredentialsIsRefused) {
  MqttLink link(io_, config(), log_);
  link.open("delta", {}, {});  // not a user of the broker
  ASSERT_TRUE(run_until(io_, [&] { return link.connection("delta").state == State::Refused; }))
      << log_.all();
}

TEST_F(MqttLinkTest, TheAclStopsAProxyReadingAnotherProxysInbox) {
  MqttLink alpha_link(io_, config(), log_);
  MqttLink charlie_link(io_, config(), log_);
  std::vector<wire::Frame> at_alpha;
  alpha_link.open("alpha", [&](wire::Frame f) { at_alpha.push_back(std::move(f)); }, {});
  charlie_link.open("charlie", {}, {});
  ASSERT_TRUE(connected(alpha_link, "alpha")) << log_.all();
  ASSERT_TRUE(connected(charlie_link, "charlie")) << log_.all();

  // bravo's credentials, subscribing to alpha's inbox as well as its own.
  RawClient spy(broker_->port(), "spy", "bravo", "bravo-secret");
  ASSERT_EQ(spy.wait_connected(), 0);
  ASSERT_TRUE(spy.subscribe("rapteam/alpha/inbox/+"));
  ASSERT_TRUE(spy.subscribe("rapteam/bravo/inbox/+"));

  charlie_link.send(data_frame("charlie", "alpha", 1));
  charlie_link.send(data_frame("charlie", "bravo", 2));
  // The broker delivers one publisher's messages to a subscriber in order: had the first reached
  // the spy, it would have come before the second.
  const auto got = spy.wait_received(1);
  ASSERT_TRUE(run_until(io_, [&] { return !at_alpha.empty(); })) << log_.all();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].first, "rapteam/bravo/inbox/charlie");
  EXPECT_EQ(at_alpha[0].seq, 1u);
}

TEST_F(MqttLinkTest, TheAclStopsAProxyPublishingUnderAnotherProxysName) {
  MqttLink bravo_link(io_, config(), log_);
  std::vector<wire::Frame> at_bravo;
  bravo_link.open("bravo", [&](wire::Frame f) { at_bravo.push_back(std::move(f)); }, {});
  ASSERT_TRUE(connected(bravo_link, "bravo")) << log_.all();

  RawClient charlie(broker_->port(), "raw-charlie", "charlie", "charlie-secret");
  ASSERT_EQ(charlie.wait_connected(), 0);
  ASSERT_TRUE(charlie.publish("rapteam/bravo/inbox/alpha",
                              wire::encode(data_frame("alpha", "bravo", 1))));  // alpha's topic
  ASSERT_TRUE(charlie.publish("rapteam/bravo/inbox/charlie",
                              wire::encode(data_frame("charlie", "bravo", 2))));
  ASSERT_TRUE(run_until(io_, [&] { return !at_bravo.empty(); })) << log_.all();
  ASSERT_EQ(at_bravo.size(), 1u);
  EXPECT_EQ(summary(at_bravo[0]), summary(data_frame("charlie", "bravo", 2)));
}

TEST_F(MqttLinkTest, AFrameWhoseSenderIsNotItsPublisherIsDroppedAndLogged) {
  MqttLink bravo_link(io_, config(), log_);
  std::vector<wire::Frame> at_bravo;
  bravo_link.open("bravo", [&](wire::Frame f) { at_bravo.push_back(std::move(f)); }, {});
  ASSERT_TRUE(connected(bravo_link, "bravo")) << log_.all();

  RawClient charlie(broker_->port(), "raw-charlie", "charlie", "charlie-secret");
  ASSERT_EQ(charlie.wait_connected(), 0);
  ASSERT_TRUE(charlie.publish("rapteam/bravo/inbox/charlie",
                              wire::encode(data_frame("alpha", "bravo", 1))));  // forged
  ASSERT_TRUE(charlie.publish("rapteam/bravo/inbox/charlie",
                              wire::encode(data_frame("charlie", "bravo", 2))));
  ASSERT_TRUE(run_until(io_, [&] { return !at_bravo.empty(); })) << log_.all();
  ASSERT_EQ(at_bravo.size(), 1u);
  EXPECT_EQ(at_bravo[0].seq, 2u);
  EXPECT_EQ(bravo_link.dropped(), 1u);
  EXPECT_NE(log_.find("bravo", "claims to be from 'alpha' but 'charlie' published it"), nullptr)
      << log_.all();
}

TEST_F(MqttLinkTest, AMalformedPayloadInAnInboxIsDroppedAndLoggedAndLaterFramesStillArrive) {
  MqttLink bravo_link(io_, config(), log_);
  std::vector<wire::Frame> at_bravo;
  bravo_link.open("bravo", [&](wire::Frame f) { at_bravo.push_back(std::move(f)); }, {});
  ASSERT_TRUE(connected(bravo_link, "bravo")) << log_.all();

  RawClient charlie(broker_->port(), "raw-charlie", "charlie", "charlie-secret");
  ASSERT_EQ(charlie.wait_connected(), 0);
  ASSERT_TRUE(charlie.publish("rapteam/bravo/inbox/charlie", "this is not a frame"));
  ASSERT_TRUE(charlie.publish("rapteam/bravo/inbox/charlie", std::string("\xff\x00\x01", 3)));
  ASSERT_TRUE(charlie.publish("rapteam/bravo/inbox/charlie",
                              wire::encode(data_frame("charlie", "bravo", 3))));
  ASSERT_TRUE(run_until(io_, [&] { return !at_bravo.empty(); })) << log_.all();
  ASSERT_EQ(at_bravo.size(), 1u);
  EXPECT_EQ(at_bravo[0].seq, 3u);
  EXPECT_EQ(bravo_link.dropped(), 2u);
  const auto* line = log_.find("bravo", "malformed frame");
  ASSERT_NE(line, nullptr) << log_.all();
  EXPECT_NE(line->text.find("19 bytes on rapteam/bravo/inbox/charlie"), std::string::npos)
      << line->text;
}

TEST_F(MqttLinkTest, AProxyIdThatCannotBeATopicLevelIsRefusedAtOpen) {
  MqttLink link(io_, config(), log_);
  for (const RapId& id : std::vector<RapId>{"", "a/b", "a+", "#", std::string("a\0b", 3)})
    EXPECT_THROW(link.open(id, {}, {}), std::invalid_argument) << id;
  link.open("alpha", {}, {});
  EXPECT_THROW(link.open("alpha", {}, {}), std::invalid_argument);
}

TEST_F(MqttLinkTest, APrefixThatIsNotTopicLevelsIsRefused) {
  for (const std::string& prefix :
       std::vector<std::string>{"", "team/#", "a//b", "/a", "a/", "+"}) {
    MqttConfig bad = config();
    bad.prefix = prefix;
    EXPECT_THROW(MqttLink(io_, bad, log_), std::invalid_argument) << prefix;
  }
}

}  // namespace
}  // namespace rapteam::net::mqtt_test
