// The plan test of two_proxies_test.cpp through a Mosquitto broker on loopback and the real
// clock, each proxy with its own MqttLink and ReliableTransport (failure detection off: the
// broker's last will is the detector over MQTT), without and with 20 % of the frames dropped and
// 10 % duplicated under the reliable transport: the final state is the one the same test reaches
// on the simulated clock and the in-process transport.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <rapteam/net/asio_executor.hpp>

#include "../plan_over_links.hpp"
#include "mqtt_test_support.hpp"

namespace rapteam::net::mqtt_test {
namespace {

using plan_over_links::RealTeam;
using State = MqttConnection::State;

// The fault layer's seed; 0: no faults. A fresh broker per test: a proxy's persistent session
// must not carry one run's frames into the next.
class PlanOverMqtt : public ::testing::TestWithParam<std::uint64_t> {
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
  const std::uint64_t seed = GetParam();
  const auto expected = plan_over_links::simulated_final_state("brigade-1", "brigade-2", log_);
  ASSERT_FALSE(expected.empty());

  AsioExecutor executor(io_);
  MqttLink link_1(io_, config(), log_);
  MqttLink link_2(io_, config(), log_);
  ReliableParams params;
  params.detect_failures = false;
  RealTeam team(executor, log_, {&link_1, &link_2}, {"brigade-1", "brigade-2"},
                seed != 0 ? Faults{.drop = 0.2, .duplicate = 0.1, .seed = seed} : Faults{}, params);

  EXPECT_TRUE(team.run_the_plan(expected, [&](const std::function<bool()>& done) {
    return run_until(io_, done);
  })) << log_.all();
  if (seed != 0) {
    EXPECT_GT(team.faults_injected(), 0u);
  }
  EXPECT_EQ(link_1.connection("brigade-1").state, State::Connected);
  EXPECT_EQ(link_2.connection("brigade-2").state, State::Connected);
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutFaults, PlanOverMqtt, ::testing::Values(0u, 3u, 4u, 5u),
                         [](const ::testing::TestParamInfo<std::uint64_t>& param_info) {
                           return param_info.param == 0 ? std::string("NoFaults")
                                                        : "TwentyPercentDroppedTenDuplicatedSeed" +
                                                              std::to_string(param_info.param);
                         });

}  // namespace
}  // namespace rapteam::net::mqtt_test
