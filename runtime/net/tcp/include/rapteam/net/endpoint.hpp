// Where a proxy listens on the network: a host (an IP address or a name) and a TCP port.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rapteam::net {

struct Endpoint {
  std::string host = "127.0.0.1";  ///< loopback unless told otherwise (issue 12: loopback default)
  std::uint16_t port = 0;          ///< 0 when listening: the system picks a free port

  /// "127.0.0.1:7000"; an IPv6 address in brackets, "[::1]:7000".
  std::string str() const;

  /// "host:port", "[v6]:port" or ":port" (loopback); the port a whole number up to 65535. Empty
  /// for anything else.
  static std::optional<Endpoint> parse(std::string_view text);

  friend bool operator==(const Endpoint&, const Endpoint&) = default;
};

}  // namespace rapteam::net
