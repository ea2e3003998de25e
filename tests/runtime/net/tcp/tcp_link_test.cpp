// TcpLink over plain TCP on loopback: frames flow both ways, in order, to a peer that starts
// late; a connection that sends something other than frames is closed alone; a listener out of
// file descriptors pauses between accepts. Every wait is bounded (run_until); nothing here
// asserts how long anything took.
#include <algorithm>
#include <filesystem>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <fcntl.h>
#include <gmock/gmock.h>
#include <sys/resource.h>
#include <unistd.h>

#include <rapteam/net/tcp_link.hpp>
#include <rapteam/wire/codec.hpp>

#include "tcp_fixture.hpp"

namespace rapteam::net::tcp_test {
namespace {

using boost::asio::ip::tcp;
using ::testing::HasSubstr;

struct Received {
  std::vector<wire::Frame> frames;
  std::size_t data() const {
    std::size_t n = 0;
    for (const auto& f : frames)
      n += f.kind == wire::FrameKind::Data;
    return n;
  }
  std::vector<std::uint64_t> data_seqs(const RapId& from) const {
    std::vector<std::uint64_t> seqs;
    for (const auto& f : frames)
      if (f.kind == wire::FrameKind::Data && f.from == from)
        seqs.push_back(f.seq);
    return seqs;
  }
};

Link::FrameHandler keep(Received& into) {
  return [&into](wire::Frame frame) { into.frames.push_back(std::move(frame)); };
}

Endpoint endpoint_of(const TcpLink& link, const RapId& proxy) {
  const auto e = link.local_endpoint(proxy);
  EXPECT_TRUE(e.has_value()) << proxy;
  return e.value_or(Endpoint{});
}

TEST(TcpLink, FramesFlowBothWaysBetweenTwoLinks) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink left(io, plain_config(&log));
  TcpLink right(io, plain_config(&log));
  Received at_a, at_b;
  left.open("a", keep(at_a), nullptr);
  right.open("b", keep(at_b), nullptr);
  left.set_peer("b", endpoint_of(right, "b"));
  right.set_peer("a", endpoint_of(left, "a"));

  right.send(data_frame("b", "a", 1));
  left.send(data_frame("a", "b", 1));
  ASSERT_TRUE(run_until(io, [&] { return at_a.data() == 1 && at_b.data() == 1; })) << log.all();
  // The connection's own Hello is the link's business: only the frames sent are delivered.
  ASSERT_EQ(at_a.frames.size(), 1u);
  EXPECT_TRUE(is_data_frame(at_a.frames[0], "b", "a", 1));
  ASSERT_EQ(at_b.frames.size(), 1u);
  EXPECT_TRUE(is_data_frame(at_b.frames[0], "a", "b", 1));
}

TEST(TcpLink, AHelloSentByTheLayerAboveIsDeliveredLikeAnyFrame) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink link(io, plain_config(&log));
  Received at_b, unused;
  link.open("a", keep(unused), nullptr);
  link.open("b", keep(at_b), nullptr);
  wire::Frame hello;
  hello.kind = wire::FrameKind::Hello;
  hello.from = "a";
  hello.to = "b";
  hello.incarnation = 9;
  link.send(hello);
  link.send(data_frame("a", "b", 1));
  ASSERT_TRUE(run_until(io, [&] { return at_b.data() == 1; })) << log.all();
  ASSERT_EQ(at_b.frames.size(), 2u);
  EXPECT_EQ(at_b.frames[0].kind, wire::FrameKind::Hello);
  EXPECT_EQ(at_b.frames[0].incarnation, 9u);
}

TEST(TcpLink, TwoProxiesOfOneLinkReachEachOtherWithoutListingEachOther) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink link(io, plain_config(&log));
  Received at_a, at_b;
  link.open("a", keep(at_a), nullptr);
  link.open("b", keep(at_b), nullptr);
  link.send(data_frame("a", "b", 1));
  link.send(data_frame("b", "a", 1));
  ASSERT_TRUE(run_until(io, [&] { return at_a.data() == 1 && at_b.data() == 1; })) << log.all();
}

TEST(TcpLink, FramesFromOneProxyToAnotherArriveInTheOrderSent) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink link(io, plain_config(&log));
  Received at_b, unused;
  link.open("a", keep(unused), nullptr);
  link.open("b", keep(at_b), nullptr);
  constexpr std::uint64_t kFrames = 5000;
  std::uint64_t sent = 0;
  // Sent in bursts while the link runs, so that batches and partial reads mix.
  ASSERT_TRUE(run_until(io, [&] {
    for (int i = 0; i < 250 && sent < kFrames; ++i)
      link.send(data_frame("a", "b", ++sent));
    return at_b.data() == kFrames;
  })) << log.all();
  std::vector<std::uint64_t> expected(kFrames);
  for (std::uint64_t i = 0; i < kFrames; ++i)
    expected[i] = i + 1;
  EXPECT_EQ(at_b.data_seqs("a"), expected);
  EXPECT_EQ(link.counters().frames_dropped, 0u);
}

TEST(TcpLink, APeerThatStartsListeningLateReceivesTheFramesQueuedForIt) {
  boost::asio::io_context io;
  KeptLog log;
  // A free port for b, known before b listens on it.
  std::uint16_t port = 0;
  {
    tcp::acceptor probe(io, tcp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0));
    port = probe.local_endpoint().port();
  }
  auto config = plain_config(&log);
  config.peers["b"] = Endpoint{"127.0.0.1", port};
  TcpLink sender(io, config);
  Received unused;
  sender.open("a", keep(unused), nullptr);
  for (std::uint64_t seq = 1; seq <= 20; ++seq)
    sender.send(data_frame("a", "b", seq));
  // Nobody listens yet: the connection fails and is retried while the frames wait.
  ASSERT_TRUE(run_until(io, [&] { return sender.counters().connects_failed >= 2; })) << log.all();
  EXPECT_EQ(log.warnings_with("connection to 'b'"), 1u) << "the retries are not warnings";

  auto late_config = plain_config(&log);
  late_config.listen["b"] = Endpoint{"127.0.0.1", port};
  TcpLink late(io, late_config);
  Received at_b;
  late.open("b", keep(at_b), nullptr);
  ASSERT_TRUE(run_until(io, [&] { return at_b.data() == 20; })) << log.all();
  EXPECT_EQ(at_b.data_seqs("a").front(), 1u);
  EXPECT_EQ(at_b.data_seqs("a").back(), 20u);
}

TEST(TcpLink, FramesWaitingForAPeerAreBoundedAndTheRestDropped) {
  boost::asio::io_context io;
  KeptLog log;
  auto config = plain_config(&log);
  config.peers["b"] = Endpoint{"127.0.0.1", 1};  // nobody listens on port 1
  config.max_queued_frames = 100;
  TcpLink link(io, config);
  Received unused;
  link.open("a", keep(unused), nullptr);
  for (std::uint64_t seq = 1; seq <= 130; ++seq)
    link.send(data_frame("a", "b", seq));
  EXPECT_EQ(link.counters().frames_dropped, 30u);
  EXPECT_EQ(log.warnings_with("queue is full"), 1u) << log.all();
}

TEST(TcpLink, AFrameForAPeerWithNoKnownEndpointIsDroppedAndLoggedOnce) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink link(io, plain_config(&log));
  Received unused;
  link.open("a", keep(unused), nullptr);
  link.send(data_frame("a", "nobody", 1));
  link.send(data_frame("a", "nobody", 2));
  EXPECT_EQ(link.counters().frames_dropped, 2u);
  EXPECT_EQ(log.warnings_with("no endpoint is known for it"), 1u) << log.all();
}

// A raw client: what a broken or hostile peer sends, byte for byte.
class RawClient {
 public:
  RawClient(boost::asio::io_context& io, const Endpoint& to) : socket_(io) {
    socket_.connect(tcp::endpoint(boost::asio::ip::make_address(to.host), to.port));
  }
  void write(const std::string& bytes) { boost::asio::write(socket_, boost::asio::buffer(bytes)); }
  /// Reads until the other side closes, on `io`; true once it has.
  void watch_close() {
    socket_.async_read_some(boost::asio::buffer(byte_),
                            [this](const boost::system::error_code& error, std::size_t) {
                              if (error)
                                closed = true;
                              else
                                watch_close();
                            });
  }
  bool closed = false;

 private:
  tcp::socket socket_;
  char byte_[1] = {};
};

std::string hello_from(const RapId& from, const RapId& to) {
  wire::Frame hello;
  hello.kind = wire::FrameKind::Hello;
  hello.from = from;
  hello.to = to;
  return wire::encode_for_stream(hello);
}

TEST(TcpLink, AMalformedFrameClosesOnlyItsSendersConnectionAndIsLoggedWithTheReason) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink link(io, plain_config(&log));
  Received at_b, unused;
  link.open("a", keep(unused), nullptr);
  link.open("b", keep(at_b), nullptr);
  link.send(data_frame("a", "b", 1));
  ASSERT_TRUE(run_until(io, [&] { return at_b.data() == 1; })) << log.all();

  RawClient rogue(io, endpoint_of(link, "b"));
  // A Hello, then a length prefix of 9 bytes that are no frame at all.
  rogue.write(hello_from("rogue", "b") + std::string("\0\0\0\x09", 4) + "not-a-frm");
  rogue.watch_close();
  ASSERT_TRUE(run_until(io, [&] { return rogue.closed; })) << log.all();
  EXPECT_EQ(log.warnings_with("refused the connection from 127.0.0.1"), 1u) << log.all();
  EXPECT_EQ(log.warnings_with("malformed frame"), 1u) << log.all();

  // a's connection goes on.
  link.send(data_frame("a", "b", 2));
  ASSERT_TRUE(run_until(io, [&] { return at_b.data() == 2; })) << log.all();
  EXPECT_EQ(at_b.data_seqs("a"), (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(link.counters().connections_refused, 1u);
}

TEST(TcpLink, AFrameLongerThanTheLimitClosesItsConnectionBeforeItIsBuffered) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink link(io, plain_config(&log));
  Received at_b;
  link.open("b", keep(at_b), nullptr);
  RawClient rogue(io, endpoint_of(link, "b"));
  rogue.write(hello_from("rogue", "b") + std::string("\x7f\xff\xff\xff", 4));
  rogue.watch_close();
  ASSERT_TRUE(run_until(io, [&] { return rogue.closed; })) << log.all();
  EXPECT_EQ(log.warnings_with("malformed frame"), 1u) << log.all();
}

TEST(TcpLink, AConnectionWhoseFirstFrameIsNotAHelloIsRefused) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink link(io, plain_config(&log));
  Received at_b;
  link.open("b", keep(at_b), nullptr);
  RawClient rogue(io, endpoint_of(link, "b"));
  rogue.write(wire::encode_for_stream(data_frame("x", "b", 1)));
  rogue.watch_close();
  ASSERT_TRUE(run_until(io, [&] { return rogue.closed; })) << log.all();
  EXPECT_EQ(log.warnings_with("its first frame is a Data, not a Hello"), 1u) << log.all();
  EXPECT_TRUE(at_b.frames.empty());
}

TEST(TcpLink, AFrameFromAnotherSenderThanTheHelloNamedIsRefused) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink link(io, plain_config(&log));
  Received at_b;
  link.open("b", keep(at_b), nullptr);
  RawClient rogue(io, endpoint_of(link, "b"));
  rogue.write(hello_from("x", "b") + wire::encode_for_stream(data_frame("y", "b", 1)));
  rogue.watch_close();
  ASSERT_TRUE(run_until(io, [&] { return rogue.closed; })) << log.all();
  EXPECT_EQ(log.warnings_with("a Data frame from 'y' to 'b' on the connection of 'x'"), 1u)
      << log.all();
  EXPECT_EQ(at_b.data(), 0u);
}

TEST(TcpLink, AHelloForAnotherProxyThanTheListenersIsRefused) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink link(io, plain_config(&log));
  Received at_b;
  link.open("b", keep(at_b), nullptr);
  RawClient rogue(io, endpoint_of(link, "b"));
  rogue.write(hello_from("x", "c"));
  rogue.watch_close();
  ASSERT_TRUE(run_until(io, [&] { return rogue.closed; })) << log.all();
  EXPECT_EQ(log.warnings_with("is for 'c', not 'b'"), 1u) << log.all();
}

TEST(TcpLink, AClosedProxyStillSendsWhatItQueuedLast) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink link(io, plain_config(&log));
  Received at_b, unused;
  link.open("a", keep(unused), nullptr);
  link.open("b", keep(at_b), nullptr);
  link.send(data_frame("a", "b", 1));
  ASSERT_TRUE(run_until(io, [&] { return at_b.data() == 1; })) << log.all();
  wire::Frame bye;
  bye.kind = wire::FrameKind::Bye;
  bye.from = "a";
  bye.to = "b";
  link.send(bye);
  link.close("a");
  ASSERT_TRUE(run_until(io, [&] { return at_b.frames.back().kind == wire::FrameKind::Bye; }))
      << log.all();
  link.send(data_frame("a", "b", 2));  // closed: dropped
  EXPECT_EQ(link.counters().frames_dropped, 1u);
}

// Holds every file descriptor this process may still open (its soft limit lowered a little
// above the highest open one), until it goes; then gives them back and restores the limit.
class DescriptorsUsedUp {
 public:
  DescriptorsUsedUp() {
    getrlimit(RLIMIT_NOFILE, &saved_);
    int highest = 0;
    for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd"))
      highest = std::max(highest, std::stoi(entry.path().filename().string()));
    rlimit lowered = saved_;
    lowered.rlim_cur = static_cast<rlim_t>(highest) + 16;
    setrlimit(RLIMIT_NOFILE, &lowered);
    for (int fd; held_.size() < 4096 && (fd = ::open("/dev/null", O_RDONLY)) >= 0;)
      held_.push_back(fd);
  }
  ~DescriptorsUsedUp() {
    for (const int fd : held_)
      ::close(fd);
    setrlimit(RLIMIT_NOFILE, &saved_);
  }
  DescriptorsUsedUp(const DescriptorsUsedUp&) = delete;
  DescriptorsUsedUp& operator=(const DescriptorsUsedUp&) = delete;

 private:
  rlimit saved_{};
  std::vector<int> held_;
};

TEST(TcpLink, AListenerOutOfDescriptorsPausesBetweenAcceptsAndAcceptsOnceTheyAreFree) {
  boost::asio::io_context io;
  KeptLog log;
  auto config = plain_config(&log);
  config.accept_retry = std::chrono::milliseconds(50);
  TcpLink link(io, config);
  Received at_b;
  link.open("b", keep(at_b), nullptr);
  // The connection waits in b's backlog, its Hello and a frame sent, when b has no descriptor
  // left to accept it with.
  RawClient peer(io, endpoint_of(link, "b"));
  peer.write(hello_from("x", "b") + wire::encode_for_stream(data_frame("x", "b", 1)));
  std::size_t failed = 0;
  std::size_t delivered = 0;
  {
    // Nothing but the link runs while no descriptor is left: the sanitizers' runtime needs some
    // for checks of its own, so the results are looked at after.
    DescriptorsUsedUp used_up;
    run_for(io, std::chrono::milliseconds(300));
    failed = link.counters().accepts_failed;
    delivered = at_b.data();
  }
  // Without the pause it tries again at once, thousands of times in 300 ms, at full CPU.
  EXPECT_GE(failed, 1u);
  EXPECT_LE(failed, 10u);
  EXPECT_EQ(log.warnings_with("accepting a connection failed"), 1u) << log.all();
  EXPECT_EQ(delivered, 0u);
  ASSERT_TRUE(run_until(io, [&] { return at_b.data() == 1; })) << log.all();
  EXPECT_EQ(at_b.data_seqs("x"), (std::vector<std::uint64_t>{1}));
  bool said_so = false;
  for (const auto& line : log.lines)
    said_so |= line.text.find("accepting connections again after") != std::string::npos;
  EXPECT_TRUE(said_so) << log.all();
}

TEST(TcpLink, PlainTcpMustBeAskedForAndIsLoggedAsAWarning) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLinkConfig tls_without_keys;
  EXPECT_THROW(TcpLink(io, tls_without_keys), std::invalid_argument);
  TcpLink plain(io, plain_config(&log));
  EXPECT_EQ(log.warnings_with("without TLS"), 1u) << log.all();
}

TEST(TcpLink, OpeningAProxyOnAPortInUseSaysWhichEndpoint) {
  boost::asio::io_context io;
  KeptLog log;
  TcpLink first(io, plain_config(&log));
  Received unused;
  first.open("a", keep(unused), nullptr);
  auto config = plain_config(&log);
  config.listen["a"] = endpoint_of(first, "a");
  TcpLink second(io, config);
  try {
    second.open("a", keep(unused), nullptr);
    FAIL() << "opened a proxy on a port in use";
  } catch (const std::runtime_error& error) {
    EXPECT_THAT(error.what(), HasSubstr(endpoint_of(first, "a").str()));
  }
}

TEST(Endpoint, ParsesHostAndPortAndRefusesAnythingElse) {
  EXPECT_EQ(Endpoint::parse("127.0.0.1:7000"), (Endpoint{"127.0.0.1", 7000}));
  EXPECT_EQ(Endpoint::parse(":7000"), (Endpoint{"127.0.0.1", 7000}));
  EXPECT_EQ(Endpoint::parse("[::1]:7000"), (Endpoint{"::1", 7000}));
  EXPECT_EQ(Endpoint::parse("laptop-3:0"), (Endpoint{"laptop-3", 0}));
  EXPECT_EQ((Endpoint{"::1", 7000}).str(), "[::1]:7000");
  for (const char* bad : {"", "7000", "host:", "host:65536", "host:-1", "host:12x", "::1:7000"})
    EXPECT_FALSE(Endpoint::parse(bad).has_value()) << bad;
}

TEST(TlsConfig, EveryProxyIdNamesAFileInsideTheKeyFolder) {
  EXPECT_EQ(key_file_stem("brigade-1"), "brigade-1");
  EXPECT_EQ(key_file_stem("fire chief"), "fire%20chief");
  EXPECT_EQ(key_file_stem("../x"), "%2E.%2Fx");
  EXPECT_EQ(key_file_stem("a%b"), "a%25b");
  const auto config = TlsConfig::from_directory("/keys");
  EXPECT_EQ(config.ca_certificate, "/keys/ca.crt");
  EXPECT_EQ(config.identity_of("fire chief").certificate, "/keys/proxies/fire%20chief.crt");
  EXPECT_EQ(config.identity_of("fire chief").private_key, "/keys/proxies/fire%20chief.key");
}

}  // namespace
}  // namespace rapteam::net::tcp_test
