// Loopback ports below the ephemeral range (loopback_ports.hpp).
#include "loopback_ports.hpp"

#include <algorithm>
#include <fstream>
#include <memory>
#include <random>
#include <stdexcept>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

namespace rapteam::cli {

std::uint16_t lowest_ephemeral_port() {
  std::ifstream range("/proc/sys/net/ipv4/ip_local_port_range");
  unsigned low = 0;
  if (range >> low && low > 10001 && low <= 65535) {
    return static_cast<std::uint16_t>(low);
  }
  return 32768;
}

std::vector<std::uint16_t> free_ports(std::size_t n) {
  namespace ip = boost::asio::ip;
  boost::asio::io_context io;
  const std::uint16_t high = lowest_ephemeral_port();
  std::random_device seed;  // which ports is not part of a run's outcome
  std::mt19937 pick(seed());
  std::uniform_int_distribution<unsigned> port_in(10000, high - 1u);
  std::vector<std::unique_ptr<ip::tcp::acceptor>> held;
  std::vector<std::uint16_t> ports;
  for (int attempts = 0; ports.size() < n; ++attempts) {
    if (attempts == 100000) {
      throw std::runtime_error("no free loopback ports below the ephemeral range");
    }
    const auto port = static_cast<std::uint16_t>(port_in(pick));
    if (std::find(ports.begin(), ports.end(), port) != ports.end()) {
      continue;
    }
    auto a = std::make_unique<ip::tcp::acceptor>(io);
    boost::system::error_code error;
    a->open(ip::tcp::v4(), error);
    if (!error) {
      a->bind(ip::tcp::endpoint(ip::make_address("127.0.0.1"), port), error);
    }
    if (error) {
      continue;
    }
    ports.push_back(port);
    held.push_back(std::move(a));
  }
  return ports;
}

}  // namespace rapteam::cli
