// Two proxies' Transports over TCP, plain and with mutual TLS: ReliableTransport over a TcpLink
// each, on one io_context with the real-time executor, as `rapteam proxy` runs them. Messages
// arrive once, in the order sent, both ways, including those sent before the peer listened.
#include <boost/asio/ip/tcp.hpp>
#include <gtest/gtest.h>

#include <rapteam/net/asio_executor.hpp>
#include <rapteam/net/reliable_transport.hpp>
#include <rapteam/net/tcp_link.hpp>
#include <rapteam/net/team_keys.hpp>

#include "tcp_fixture.hpp"

namespace rapteam::net::tcp_test {
namespace {

Message progress(const RapId& from, const RapId& to, int n) {
  msg::RoleProgress body;
  body.plan = "Fight Fire[location=b3]";
  body.label = "Primary";
  body.holder = from;
  body.progress = n / 1000.0;
  return Message{from, to, body};
}

std::vector<int> numbers(const std::vector<Message>& messages) {
  std::vector<int> out;
  for (const auto& m : messages)
    out.push_back(static_cast<int>(std::get<msg::RoleProgress>(m.body).progress * 1000.0 + 0.5));
  return out;
}

std::vector<int> one_to(int n) {
  std::vector<int> out;
  for (int i = 1; i <= n; ++i)
    out.push_back(i);
  return out;
}

class ReliableOverTcp : public ::testing::TestWithParam<bool> {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("reliable");
    make_team_keys(dir_->path(), {"a", "b"});
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  TcpLinkConfig config() {
    TcpLinkConfig c;
    if (GetParam())
      c.tls = TlsConfig::from_directory(dir_->path());
    else
      c.security = TcpLinkConfig::Security::PlainForLoopbackBenchmarks;
    c.log = &log_;
    c.reconnect_initial = std::chrono::milliseconds(10);
    c.reconnect_max = std::chrono::milliseconds(100);
    return c;
  }
  ReliableParams params(std::uint64_t incarnation) {
    ReliableParams p;
    p.incarnation = incarnation;
    p.retry_initial = std::chrono::milliseconds(20);
    p.retry_max = std::chrono::milliseconds(200);
    return p;
  }

  boost::asio::io_context io_;
  AsioExecutor executor_{io_};
  KeptLog log_;
  static TempDir* dir_;
};
TempDir* ReliableOverTcp::dir_ = nullptr;

TEST_P(ReliableOverTcp, TwoProxiesExchangeMessagesOnceAndInOrderBothWays) {
  TcpLink link_a(io_, config());
  TcpLink link_b(io_, config());
  ReliableTransport a(executor_, link_a, log_, params(1));
  ReliableTransport b(executor_, link_b, log_, params(2));
  std::vector<Message> at_a, at_b;
  a.attach("a", [&](Message m) { at_a.push_back(std::move(m)); });
  b.attach("b", [&](Message m) { at_b.push_back(std::move(m)); });
  link_a.set_peer("b", *link_b.local_endpoint("b"));
  link_b.set_peer("a", *link_a.local_endpoint("a"));
  constexpr int kMessages = 300;
  for (int i = 1; i <= kMessages; ++i) {
    a.send(progress("a", "b", i));
    b.send(progress("b", "a", i));
  }
  ASSERT_TRUE(run_until(io_, [&] { return at_a.size() >= kMessages && at_b.size() >= kMessages; }))
      << log_.all();
  run_for(io_, std::chrono::milliseconds(50));  // nothing more may arrive
  EXPECT_EQ(numbers(at_b), one_to(kMessages));
  EXPECT_EQ(numbers(at_a), one_to(kMessages));
  EXPECT_EQ(at_b.front().from, "a");
  EXPECT_EQ(log_.warnings_with("refused"), 0u) << log_.all();
}

TEST_P(ReliableOverTcp, MessagesSentBeforeThePeerListensArriveOnceItDoes) {
  std::uint16_t port = 0;
  {
    boost::asio::ip::tcp::acceptor probe(io_, {boost::asio::ip::make_address("127.0.0.1"), 0});
    port = probe.local_endpoint().port();
  }
  auto config_a = config();
  config_a.peers["b"] = Endpoint{"127.0.0.1", port};
  TcpLink link_a(io_, config_a);
  ReliableTransport a(executor_, link_a, log_, params(1));
  a.attach("a", [](Message) {});
  for (int i = 1; i <= 20; ++i)
    a.send(progress("a", "b", i));
  ASSERT_TRUE(run_until(io_, [&] { return link_a.counters().connects_failed >= 2; })) << log_.all();

  auto config_b = config();
  config_b.listen["b"] = Endpoint{"127.0.0.1", port};
  config_b.peers["a"] = *link_a.local_endpoint("a");
  TcpLink link_b(io_, config_b);
  ReliableTransport b(executor_, link_b, log_, params(2));
  std::vector<Message> at_b;
  b.attach("b", [&](Message m) { at_b.push_back(std::move(m)); });
  ASSERT_TRUE(run_until(io_, [&] { return at_b.size() >= 20; })) << log_.all();
  run_for(io_, std::chrono::milliseconds(50));
  EXPECT_EQ(numbers(at_b), one_to(20));
}

INSTANTIATE_TEST_SUITE_P(PlainAndTls, ReliableOverTcp, ::testing::Bool(),
                         [](const auto& p) { return p.param ? "Tls" : "Plain"; });

}  // namespace
}  // namespace rapteam::net::tcp_test
