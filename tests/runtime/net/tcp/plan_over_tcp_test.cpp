// The plan test of two_proxies_test.cpp over real TcpLinks on loopback and the real clock, each
// proxy with its own link and ReliableTransport, plain and with mutual TLS, without and with 20 %
// of the frames dropped and 10 % duplicated under the reliable transport: the final state is the
// one the same test reaches on the simulated clock and the in-process transport.
#include <memory>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include <rapteam/net/asio_executor.hpp>
#include <rapteam/net/tcp_link.hpp>
#include <rapteam/net/team_keys.hpp>

#include "../plan_over_links.hpp"
#include "tcp_fixture.hpp"

namespace rapteam::net::tcp_test {
namespace {

using plan_over_links::RealTeam;

// (TLS, the fault layer's seed; 0: no faults)
class PlanOverTcp : public ::testing::TestWithParam<std::tuple<bool, std::uint64_t>> {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("plan_over_tcp");
    make_team_keys(dir_->path(), {"brigade-1", "brigade-2"});
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }

  TcpLinkConfig config() {
    TcpLinkConfig c = plain_config(&log_);
    if (std::get<0>(GetParam())) {
      c.security = TcpLinkConfig::Security::MutualTls;
      c.tls = TlsConfig::from_directory(dir_->path());
    }
    return c;
  }

  boost::asio::io_context io_;
  KeptLog log_;
  static TempDir* dir_;
};
TempDir* PlanOverTcp::dir_ = nullptr;

TEST_P(PlanOverTcp, ReachesTheFinalStateOfTheSimulatedRun) {
  const std::uint64_t seed = std::get<1>(GetParam());
  const auto expected = plan_over_links::simulated_final_state("brigade-1", "brigade-2", log_);
  ASSERT_FALSE(expected.empty());

  AsioExecutor executor(io_);
  TcpLink link_1(io_, config());
  TcpLink link_2(io_, config());
  RealTeam team(executor, log_, {&link_1, &link_2}, {"brigade-1", "brigade-2"},
                seed != 0 ? Faults{.drop = 0.2, .duplicate = 0.1, .seed = seed} : Faults{});
  // Both listen now (on ports the system picked): each link learns where the other proxy is.
  link_1.set_peer("brigade-2", *link_2.local_endpoint("brigade-2"));
  link_2.set_peer("brigade-1", *link_1.local_endpoint("brigade-1"));

  EXPECT_TRUE(team.run_the_plan(expected, [&](const std::function<bool()>& done) {
    return run_until(io_, done);
  })) << log_.all();
  if (seed != 0) {
    EXPECT_GT(team.faults_injected(), 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(
    PlainAndTlsWithAndWithoutFaults, PlanOverTcp,
    ::testing::Combine(::testing::Bool(), ::testing::Values(0u, 3u, 4u, 5u)),
    [](const ::testing::TestParamInfo<std::tuple<bool, std::uint64_t>>& param_info) {
      const std::uint64_t seed = std::get<1>(param_info.param);
      return std::string(std::get<0>(param_info.param) ? "Tls" : "Plain") +
             (seed == 0 ? std::string("NoFaults")
                        : "TwentyPercentDroppedTenDuplicatedSeed" + std::to_string(seed));
    });

}  // namespace
}  // namespace rapteam::net::tcp_test
