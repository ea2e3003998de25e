// TcpLink with mutual TLS on loopback: the team's keys are made at test time (make_team_keys)
// in a folder of the test's own. A peer with the team's certificate connects; one whose
// certificate comes from another CA, names another proxy than it claims, or is missing is
// refused, and the refusal is logged with its reason.
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/ssl/context.hpp>
#include <boost/asio/ssl/stream.hpp>
#include <boost/asio/write.hpp>
#include <gmock/gmock.h>

#include <rapteam/net/tcp_link.hpp>
#include <rapteam/net/team_keys.hpp>
#include <rapteam/wire/codec.hpp>

#include "tcp_fixture.hpp"

namespace rapteam::net::tcp_test {
namespace {

using boost::asio::ip::tcp;
using ::testing::HasSubstr;

// One team's keys (a, b, mallory) and another team's (b, with a CA of its own), made once for
// every test of this program.
class TcpLinkTls : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("tls");
    make_team_keys(dir_->path() / "team", {"a", "b", "mallory"});
    TeamKeysOptions other;
    other.team_name = "other";
    make_team_keys(dir_->path() / "other", {"b"}, other);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::filesystem::path team() { return dir_->path() / "team"; }
  static std::filesystem::path other() { return dir_->path() / "other"; }

  TcpLinkConfig config(TlsConfig tls) {
    TcpLinkConfig c;
    c.tls = std::move(tls);
    c.log = &log_;
    c.reconnect_initial = std::chrono::milliseconds(10);
    c.reconnect_max = std::chrono::milliseconds(100);
    return c;
  }
  TlsConfig team_tls() { return TlsConfig::from_directory(team()); }

  std::size_t data_at(const std::vector<wire::Frame>& frames) {
    std::size_t n = 0;
    for (const auto& f : frames)
      n += f.kind == wire::FrameKind::Data;
    return n;
  }

  Link::FrameHandler keep(std::vector<wire::Frame>& into) {
    return [&into](wire::Frame frame) { into.push_back(std::move(frame)); };
  }

  boost::asio::io_context io_;
  KeptLog log_;
  static TempDir* dir_;
};
TempDir* TcpLinkTls::dir_ = nullptr;

TEST_F(TcpLinkTls, PeersWithTheTeamsCertificatesExchangeFramesBothWays) {
  TcpLink left(io_, config(team_tls()));
  TcpLink right(io_, config(team_tls()));
  std::vector<wire::Frame> at_a, at_b;
  left.open("a", keep(at_a), nullptr);
  right.open("b", keep(at_b), nullptr);
  left.set_peer("b", *right.local_endpoint("b"));
  right.set_peer("a", *left.local_endpoint("a"));
  for (std::uint64_t seq = 1; seq <= 100; ++seq) {
    left.send(data_frame("a", "b", seq));
    right.send(data_frame("b", "a", seq));
  }
  ASSERT_TRUE(run_until(io_, [&] { return data_at(at_a) == 100 && data_at(at_b) == 100; }))
      << log_.all();
  EXPECT_TRUE(is_data_frame(at_b.back(), "a", "b", 100));
  EXPECT_EQ(left.counters().connections_refused + right.counters().connections_refused, 0u);
  EXPECT_EQ(log_.warnings_with("refused"), 0u) << log_.all();
}

TEST_F(TcpLinkTls, AnAnswerTravelsOverTheTlsConnectionItsQuestionCameOn) {
  TcpLink left(io_, config(team_tls()));
  TcpLink right(io_, config(team_tls()));
  std::vector<wire::Frame> at_a, at_b;
  left.open("a", keep(at_a), nullptr);
  right.open("b", keep(at_b), nullptr);
  left.set_peer("b", *right.local_endpoint("b"));
  right.set_peer("a", *left.local_endpoint("a"));
  left.send(data_frame("a", "b", 1));
  ASSERT_TRUE(run_until(io_, [&] { return data_at(at_b) == 1; })) << log_.all();
  for (std::uint64_t seq = 1; seq <= 50; ++seq)
    right.send(data_frame("b", "a", seq));
  ASSERT_TRUE(run_until(io_, [&] { return data_at(at_a) == 50; })) << log_.all();
  EXPECT_TRUE(is_data_frame(at_a.back(), "b", "a", 50));
  // b answered on the connection a dialled (b's certificate checked by a, a's by b).
  EXPECT_EQ(left.counters().connections_opened, 1u);
  EXPECT_EQ(right.counters().connections_opened, 0u);
  EXPECT_EQ(log_.warnings_with("refused"), 0u) << log_.all();
}

TEST_F(TcpLinkTls, APeerWithACertificateFromAnotherCaIsRefusedAndLogged) {
  TcpLink link_a(io_, config(team_tls()));
  std::vector<wire::Frame> at_a, at_b;
  link_a.open("a", keep(at_a), nullptr);
  // b trusts the team CA, but its own certificate is the other team's.
  TlsConfig foreign = team_tls();
  foreign.identities["b"] = TlsConfig::from_directory(other()).identity_of("b");
  TcpLink link_b(io_, config(foreign));
  link_b.open("b", keep(at_b), nullptr);
  link_b.set_peer("a", *link_a.local_endpoint("a"));
  link_a.set_peer("b", *link_b.local_endpoint("b"));

  link_b.send(data_frame("b", "a", 1));
  ASSERT_TRUE(run_until(io_, [&] { return link_a.counters().connections_refused >= 1; }))
      << log_.all();
  EXPECT_GE(log_.warnings_with("refused the connection from 127.0.0.1"), 1u) << log_.all();
  EXPECT_GE(log_.warnings_with("certificate verify failed"), 1u) << log_.all();
  // And a, connecting to b, refuses b's certificate on its side.
  link_a.send(data_frame("a", "b", 1));
  ASSERT_TRUE(run_until(io_, [&] { return log_.warnings_with("connection to 'b'") >= 1; }))
      << log_.all();
  run_for(io_, std::chrono::milliseconds(100));
  EXPECT_EQ(data_at(at_a), 0u);
  EXPECT_EQ(data_at(at_b), 0u);
}

TEST_F(TcpLinkTls, APeerWhoseCertificateNamesAnotherProxyThanItClaimsIsRefused) {
  TcpLink link_a(io_, config(team_tls()));
  std::vector<wire::Frame> at_a, at_b;
  link_a.open("a", keep(at_a), nullptr);
  // mallory holds a good team certificate, for mallory, and claims to be b.
  TlsConfig impostor = team_tls();
  impostor.identities["b"] = team_tls().identity_of("mallory");
  TcpLink link_b(io_, config(impostor));
  link_b.open("b", keep(at_b), nullptr);
  link_b.set_peer("a", *link_a.local_endpoint("a"));
  link_a.set_peer("b", *link_b.local_endpoint("b"));

  link_b.send(data_frame("b", "a", 1));
  ASSERT_TRUE(run_until(io_, [&] { return link_a.counters().connections_refused >= 1; }))
      << log_.all();
  EXPECT_GE(log_.warnings_with("its certificate names 'mallory' but its Hello claims 'b'"), 1u)
      << log_.all();
  // a, connecting to "b", finds mallory there and refuses to send.
  link_a.send(data_frame("a", "b", 1));
  ASSERT_TRUE(run_until(io_, [&] {
    return log_.warnings_with("its certificate names 'mallory', not 'b'") >= 1;
  })) << log_.all();
  EXPECT_EQ(data_at(at_a), 0u);
  EXPECT_EQ(data_at(at_b), 0u);
}

TEST_F(TcpLinkTls, APeerWithoutACertificateIsRefusedAndLogged) {
  TcpLink link_a(io_, config(team_tls()));
  std::vector<wire::Frame> at_a;
  link_a.open("a", keep(at_a), nullptr);
  const Endpoint where = *link_a.local_endpoint("a");
  // A TLS client that trusts the team CA but has no certificate of its own.
  boost::asio::ssl::context context(boost::asio::ssl::context::tls_client);
  context.load_verify_file((team() / "ca.crt").string());
  boost::asio::ssl::stream<tcp::socket> client(io_, context);
  client.next_layer().connect(tcp::endpoint(boost::asio::ip::make_address(where.host), where.port));
  bool done = false;
  client.async_handshake(boost::asio::ssl::stream_base::client,
                         [&](const boost::system::error_code&) { done = true; });
  ASSERT_TRUE(run_until(io_, [&] { return link_a.counters().connections_refused == 1; }))
      << log_.all();
  EXPECT_EQ(log_.warnings_with("refused the connection from 127.0.0.1"), 1u) << log_.all();
  EXPECT_GE(log_.warnings_with("certificate"), 1u) << log_.all();
  EXPECT_TRUE(at_a.empty());
}

TEST_F(TcpLinkTls, AMalformedFrameOverTlsClosesOnlyItsSendersConnection) {
  TcpLink link_a(io_, config(team_tls()));
  TcpLink link_b(io_, config(team_tls()));
  std::vector<wire::Frame> at_a, at_b;
  link_a.open("a", keep(at_a), nullptr);
  link_b.open("b", keep(at_b), nullptr);
  link_b.set_peer("a", *link_a.local_endpoint("a"));
  link_b.send(data_frame("b", "a", 1));
  ASSERT_TRUE(run_until(io_, [&] { return data_at(at_a) == 1; })) << log_.all();

  // mallory, a team member, sends its Hello, then garbage.
  const Endpoint where = *link_a.local_endpoint("a");
  const TlsIdentity mallory = team_tls().identity_of("mallory");
  boost::asio::ssl::context context(boost::asio::ssl::context::tls_client);
  context.load_verify_file((team() / "ca.crt").string());
  context.use_certificate_chain_file(mallory.certificate.string());
  context.use_private_key_file(mallory.private_key.string(), boost::asio::ssl::context::pem);
  boost::asio::ssl::stream<tcp::socket> client(io_, context);
  client.next_layer().connect(tcp::endpoint(boost::asio::ip::make_address(where.host), where.port));
  wire::Frame hello;
  hello.kind = wire::FrameKind::Hello;
  hello.from = "mallory";
  hello.to = "a";
  const std::string bytes = wire::encode_for_stream(hello) + std::string("\0\0\0\x03", 4) + "bad";
  bool closed = false;
  char byte = 0;
  client.async_handshake(
      boost::asio::ssl::stream_base::client, [&](const boost::system::error_code& error) {
        ASSERT_FALSE(error) << error.message();
        boost::asio::write(client, boost::asio::buffer(bytes));
        client.async_read_some(boost::asio::buffer(&byte, 1),
                               [&](const boost::system::error_code& e, std::size_t) {
                                 closed = static_cast<bool>(e);
                               });
      });
  ASSERT_TRUE(run_until(io_, [&] { return closed; })) << log_.all();
  EXPECT_EQ(log_.warnings_with("refused the connection from 'mallory'"), 1u) << log_.all();
  EXPECT_EQ(log_.warnings_with("malformed frame"), 1u) << log_.all();

  link_b.send(data_frame("b", "a", 2));
  ASSERT_TRUE(run_until(io_, [&] { return data_at(at_a) == 2; })) << log_.all();
}

TEST_F(TcpLinkTls, OpeningAProxyWhoseKeyIsMissingSaysWhichFileAndNothingOfItsContent) {
  TcpLink link(io_, config(team_tls()));
  std::vector<wire::Frame> unused;
  try {
    link.open("carol", keep(unused), nullptr);
    FAIL() << "opened a proxy without a certificate";
  } catch (const std::runtime_error& error) {
    EXPECT_THAT(error.what(), HasSubstr("carol.crt"));
  }
}

}  // namespace
}  // namespace rapteam::net::tcp_test
