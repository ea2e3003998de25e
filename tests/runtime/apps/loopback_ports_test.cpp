// The ports `rapteam run --processes` hands its processes (loopback_ports.hpp).
#include "loopback_ports.hpp"

#include <set>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <gtest/gtest.h>

namespace rapteam::cli {
namespace {

TEST(LoopbackPorts, AreDistinctBindableAndBelowTheEphemeralRange) {
  // Before: the ports were the system's choice (port 0), so ephemeral ones, and a connection a
  // starting proxy opened to a teammate could take a port before its listener bound it: now and
  // then a proxy of `rapteam run --processes` never listened and the run failed.
  const auto high = lowest_ephemeral_port();
  const auto ports = free_ports(40);
  ASSERT_EQ(ports.size(), 40u);
  EXPECT_EQ(std::set<std::uint16_t>(ports.begin(), ports.end()).size(), ports.size());
  boost::asio::io_context io;
  for (const auto port : ports) {
    EXPECT_GE(port, 10000);
    EXPECT_LT(port, high);
    boost::asio::ip::tcp::acceptor acceptor(io);
    boost::system::error_code error;
    acceptor.open(boost::asio::ip::tcp::v4(), error);
    acceptor.bind({boost::asio::ip::make_address("127.0.0.1"), port}, error);
    EXPECT_FALSE(error) << port << ": " << error.message();  // released for the process to bind
  }
}

}  // namespace
}  // namespace rapteam::cli
