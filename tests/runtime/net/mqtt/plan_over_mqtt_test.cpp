// The plan test of two_proxies_test.cpp through a Mosquitto broker on loopback and the real
// clock, each proxy with its own MqttLink and ReliableTransport (failure detection off: the
// broker's last will is the detector over MQTT), without and with 20 % of the frames dropped and
// 10 % duplicated under the reliable transport: the final state is the one the same test reaches
// on the simulated clock and the in-process transport.
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/net/asio_executor.hpp>

#include "../plan_over_links.hpp"
#include "mqtt_test_support.hpp"

namespace rapteam::net::mqtt_test {
namespace {

using plan_over_links::RealTeam;
using State = MqttConnection::State;

class PlanOverMqtt : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    testing::BrokerOptions options;
    options.users = {{"brigade-1", "b1-secret"}, {"brigade-2", "b2-secret"}};
    broker_ = std::make_unique<testing::MosquittoBroker>(std::move(options));
  }

  MqttConfig config() {
    MqttConfig c;
    c.port = broker_->port();
    c.credentials["brigade-1"] = {"brigade-1", "b1-secret"};
    c.credentials["brigade-2"] = {"brigade-2", "b2-secret"};
    return c;
  }

  boost::asio::io_context io_;
  RecordingLog log_;
  std::unique_ptr<testing::MosquittoBroker> broker_;
};

TEST_P(PlanOverMqtt, ReachesTheFinalStateOfTheSimulatedRun) {
  const bool faults = GetParam();
  const auto expected = plan_over_links::simulated_final_state("brigade-1", "brigade-2", log_);
  ASSERT_FALSE(expected.empty());

  // Without faults once; with them for three seeds (three different patterns of loss).
  for (const std::uint64_t seed :
       faults ? std::vector<std::uint64_t>{3, 4, 5} : std::vector<std::uint64_t>{1}) {
    AsioExecutor executor(io_);
    MqttLink link_1(io_, config(), log_);
    MqttLink link_2(io_, config(), log_);
    ReliableParams params;
    params.detect_failures = false;
    RealTeam team(executor, log_, {&link_1, &link_2}, {"brigade-1", "brigade-2"},
                  faults ? Faults{.drop = 0.2, .duplicate = 0.1, .seed = seed} : Faults{}, params);

    EXPECT_TRUE(team.run_the_plan(
        expected, [&](const std::function<bool()>& done) { return run_until(io_, done); }))
        << "seed " << seed << "\n"
        << log_.all();
    if (faults) {
      EXPECT_GT(team.faults_injected(), 0u) << "seed " << seed;
    }
    EXPECT_EQ(link_1.connection("brigade-1").state, State::Connected);
    EXPECT_EQ(link_2.connection("brigade-2").state, State::Connected);
  }
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutFaults, PlanOverMqtt, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& param_info) {
                           return std::string(param_info.param ? "TwentyPercentDroppedTenDuplicated"
                                                               : "NoFaults");
                         });

}  // namespace
}  // namespace rapteam::net::mqtt_test
