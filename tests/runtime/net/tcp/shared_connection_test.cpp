// TcpLink's connections carry both directions of a pair (rapteam/net/tcp_link.hpp): the proxy
// that was dialled answers on the connection it accepted instead of opening one of its own, in
// the order sent, and it checks what comes back on a connection it dialled as strictly as what
// comes in on one it accepted. Every wait is bounded (run_until); nothing asserts a duration.
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <gmock/gmock.h>

#include <rapteam/net/tcp_link.hpp>
#include <rapteam/wire/codec.hpp>

#include "tcp_fixture.hpp"

namespace rapteam::net::tcp_test {
namespace {

using boost::asio::ip::tcp;

struct Frames {
  std::vector<wire::Frame> list;
  std::vector<std::uint64_t> data_seqs() const {
    std::vector<std::uint64_t> seqs;
    for (const auto& f : list)
      if (f.kind == wire::FrameKind::Data)
        seqs.push_back(f.seq);
    return seqs;
  }
};

Link::FrameHandler keep(Frames& into) {
  return [&into](wire::Frame frame) { into.list.push_back(std::move(frame)); };
}

std::vector<std::uint64_t> one_to(std::uint64_t n) {
  std::vector<std::uint64_t> seqs;
  for (std::uint64_t i = 1; i <= n; ++i)
    seqs.push_back(i);
  return seqs;
}

TEST(TcpLink, AnAnswerGoesBackOnTheConnectionItsQuestionCameOnInTheOrderSent) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink left(io, plain_config(&log));
  TcpLink right(io, plain_config(&log));
  Frames at_a, at_b;
  left.open("a", keep(at_a), nullptr);
  right.open("b", keep(at_b), nullptr);
  left.set_peer("b", *right.local_endpoint("b"));
  right.set_peer("a", *left.local_endpoint("a"));

  left.send(data_frame("a", "b", 1));
  ASSERT_TRUE(run_until(io, [&] { return at_b.data_seqs().size() == 1; })) << log.all();
  for (std::uint64_t seq = 1; seq <= 200; ++seq)
    right.send(data_frame("b", "a", seq));
  ASSERT_TRUE(run_until(io, [&] { return at_a.data_seqs().size() == 200; })) << log.all();
  EXPECT_EQ(at_a.data_seqs(), one_to(200));
  EXPECT_TRUE(is_data_frame(at_a.list.back(), "b", "a", 200));
  // One connection, a's: b never dialled a.
  EXPECT_EQ(left.counters().connections_opened, 1u);
  EXPECT_EQ(right.counters().connections_opened, 0u);
  // Written by b on a's connection (counted once the write completes, which may come after the
  // frames arrived).
  EXPECT_TRUE(run_until(io, [&] { return right.counters().frames_sent == 200u; })) << log.all();
  EXPECT_EQ(left.counters().frames_received, 200u);
  EXPECT_EQ(log.warnings_with("refused"), 0u) << log.all();
}

TEST(TcpLink, AnAnsweringProxyThatClosesStillSendsWhatItQueuedLastOnTheAcceptedConnection) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink link(io, plain_config(&log));
  Frames at_a, at_b;
  link.open("a", keep(at_a), nullptr);
  link.open("b", keep(at_b), nullptr);
  link.send(data_frame("a", "b", 1));
  ASSERT_TRUE(run_until(io, [&] { return at_b.data_seqs().size() == 1; })) << log.all();
  link.send(data_frame("b", "a", 1));
  wire::Frame bye;
  bye.kind = wire::FrameKind::Bye;
  bye.from = "b";
  bye.to = "a";
  link.send(bye);
  link.close("b");
  ASSERT_TRUE(run_until(io, [&] {
    return !at_a.list.empty() && at_a.list.back().kind == wire::FrameKind::Bye;
  })) << log.all();
  EXPECT_EQ(at_a.data_seqs(), one_to(1));
  EXPECT_EQ(link.counters().connections_opened, 1u);  // a's only
}

TEST(TcpLink, AfterTheAcceptedConnectionBreaksTheAnswerOpensOneOfItsOwn) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink left(io, plain_config(&log));
  TcpLink right(io, plain_config(&log));
  Frames at_a, at_b;
  left.open("a", keep(at_a), nullptr);
  right.open("b", keep(at_b), nullptr);
  left.set_peer("b", *right.local_endpoint("b"));
  right.set_peer("a", *left.local_endpoint("a"));
  left.send(data_frame("a", "b", 1));
  ASSERT_TRUE(run_until(io, [&] { return at_b.data_seqs().size() == 1; })) << log.all();

  // a's link goes (its connection with it); a comes back on a new link at a new port.
  left.close("a");
  TcpLink again(io, plain_config(&log));
  Frames at_a_again;
  again.open("a", keep(at_a_again), nullptr);
  right.set_peer("a", *again.local_endpoint("a"));
  // Frames sent while the broken connection is still believed open may be lost (best effort);
  // once it is known broken, b dials a itself.
  std::uint64_t seq = 0;
  ASSERT_TRUE(run_until(io, [&] {
    right.send(data_frame("b", "a", ++seq));
    return !at_a_again.data_seqs().empty();
  })) << log.all();
  EXPECT_EQ(right.counters().connections_opened, 1u);
}

// A listener that is not a TcpLink: accepts one connection, reads its Hello, writes `bytes`.
class RawServer {
 public:
  explicit RawServer(boost::asio::io_context& io)
      : acceptor_(io, tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0)), socket_(io) {}
  Endpoint endpoint() const { return Endpoint{"127.0.0.1", acceptor_.local_endpoint().port()}; }
  void answer_with(std::string bytes) {
    bytes_ = std::move(bytes);
    acceptor_.async_accept(socket_, [this](const boost::system::error_code& error) {
      if (error)
        return;
      boost::asio::write(socket_, boost::asio::buffer(bytes_));
      watch_close();
    });
  }
  bool closed = false;

 private:
  void watch_close() {
    socket_.async_read_some(boost::asio::buffer(byte_),
                            [this](const boost::system::error_code& error, std::size_t) {
                              if (error)
                                closed = true;
                              else
                                watch_close();
                            });
  }
  tcp::acceptor acceptor_;
  tcp::socket socket_;
  std::string bytes_;
  char byte_[1] = {};
};

TEST(TcpLink, AMalformedFrameOnADialledConnectionClosesItAndIsLoggedWithTheReason) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLinkConfig config = plain_config(&log);
  config.reconnect_initial = std::chrono::seconds(5);  // no second connection in this test
  RawServer b(io);
  config.peers["b"] = b.endpoint();
  TcpLink link(io, config);
  Frames at_a;
  link.open("a", keep(at_a), nullptr);
  b.answer_with(std::string("\0\0\0\x09", 4) + "not-a-frm");
  link.send(data_frame("a", "b", 1));
  ASSERT_TRUE(run_until(io, [&] { return b.closed; })) << log.all();
  EXPECT_EQ(log.warnings_with("malformed frame from the peer"), 1u) << log.all();
  EXPECT_EQ(link.counters().connections_refused, 1u);
  EXPECT_TRUE(at_a.list.empty());
}

TEST(TcpLink, AFrameFromAnotherProxyThanTheOneDialledIsRefused) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLinkConfig config = plain_config(&log);
  config.reconnect_initial = std::chrono::seconds(5);
  RawServer b(io);
  config.peers["b"] = b.endpoint();
  TcpLink link(io, config);
  Frames at_a;
  link.open("a", keep(at_a), nullptr);
  // "mallory" answers on the connection a dialled to b.
  b.answer_with(wire::encode_for_stream(data_frame("mallory", "a", 1)));
  link.send(data_frame("a", "b", 1));
  ASSERT_TRUE(run_until(io, [&] { return b.closed; })) << log.all();
  EXPECT_EQ(log.warnings_with("refused a data frame from 'mallory' to 'a' on the connection of "
                              "'a' to 'b'"),
            1u)
      << log.all();
  EXPECT_TRUE(at_a.list.empty());
}

}  // namespace
}  // namespace rapteam::net::tcp_test
