// ReliableTransport over MqttLink: two proxies' Transport-level send and receive through the
// broker, on the real-time executor, with the transport's own failure detection off (the broker's
// last will is the failure detector over MQTT).
#include <csignal>
#include <memory>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/net/asio_executor.hpp>
#include <rapteam/net/reliable_transport.hpp>

#include "mqtt_test_support.hpp"

namespace rapteam::net::mqtt_test {
namespace {

using testing::BrokerOptions;
using testing::ChildProcess;
using testing::MosquittoBroker;
using State = MqttConnection::State;

Message progress(const RapId& from, const RapId& to, int i) {
  return Message{
      from, to, msg::RoleProgress{"Fight Fire[location=b3]", "Primary", from, i / 100.0, i == 100}};
}

ReliableParams over_mqtt(std::uint64_t incarnation) {
  ReliableParams params;
  params.incarnation = incarnation;
  params.detect_failures = false;
  return params;
}

class MqttTransportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    BrokerOptions options;
    options.users = team_users();
    broker_ = std::make_unique<MosquittoBroker>(std::move(options));
  }

  boost::asio::io_context io_;
  AsioExecutor executor_{io_};
  RecordingLog log_;
  std::unique_ptr<MosquittoBroker> broker_;
};

TEST_F(MqttTransportTest, TwoProxiesSendAndReceiveMessagesInOrderThroughTheBroker) {
  MqttLink alpha_link(io_, team_config(broker_->port()), log_);
  MqttLink bravo_link(io_, team_config(broker_->port()), log_);
  ReliableTransport alpha(executor_, alpha_link, log_, over_mqtt(1));
  ReliableTransport bravo(executor_, bravo_link, log_, over_mqtt(2));
  std::vector<Message> at_alpha, at_bravo;
  alpha.attach("alpha", [&](Message m) { at_alpha.push_back(std::move(m)); });
  bravo.attach("bravo", [&](Message m) { at_bravo.push_back(std::move(m)); });
  ASSERT_TRUE(run_until(io_, [&] {
    return alpha_link.connection("alpha").state == State::Connected &&
           bravo_link.connection("bravo").state == State::Connected;
  })) << log_.all();

  for (int i = 1; i <= 100; ++i)
    alpha.send(progress("alpha", "bravo", i));
  bravo.send(progress("bravo", "alpha", 1));
  ASSERT_TRUE(run_until(io_, [&] { return at_bravo.size() >= 100 && !at_alpha.empty(); }))
      << at_bravo.size() << " at bravo\n"
      << log_.all();

  ASSERT_EQ(at_bravo.size(), 100u);
  for (int i = 1; i <= 100; ++i)
    EXPECT_EQ(std::get<msg::RoleProgress>(at_bravo[i - 1].body),
              std::get<msg::RoleProgress>(progress("alpha", "bravo", i).body));
  ASSERT_EQ(at_alpha.size(), 1u);
  EXPECT_EQ(at_alpha[0].from, "bravo");
  EXPECT_EQ(alpha.counters().heartbeats + bravo.counters().heartbeats, 0u);
}

TEST_F(MqttTransportTest, ATeammateKilledIsReportedFailedThroughTheTransportByItsLastWill) {
  MqttLink alpha_link(io_, team_config(broker_->port()), log_);
  ReliableTransport alpha(executor_, alpha_link, log_, over_mqtt(1));
  std::vector<std::pair<RapId, PeerStatus>> seen;
  alpha.on_peer_status("alpha",
                       [&](const RapId& peer, PeerStatus s) { seen.emplace_back(peer, s); });
  alpha.attach("alpha", [](Message) {});
  ASSERT_TRUE(run_until(io_, [&] {
    return alpha_link.connection("alpha").state == State::Connected;
  })) << log_.all();

  ChildProcess bravo(
      {RAPTEAM_MQTT_TEST_PEER, std::to_string(broker_->port()), "bravo", "bravo-secret"},
      testing::ChildOutput::Capture);
  ASSERT_EQ(bravo.read_line(kPatience), "connected");
  bravo.kill(SIGKILL);
  ASSERT_TRUE(bravo.wait(kPatience));
  ASSERT_TRUE(run_until(io_, [&] { return !seen.empty(); })) << log_.all();
  EXPECT_EQ(seen, (std::vector<std::pair<RapId, PeerStatus>>{{"bravo", PeerStatus::Failed}}));
}

}  // namespace
}  // namespace rapteam::net::mqtt_test
