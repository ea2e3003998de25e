// A C++ client for the RAP protocol (interfaces/rap-protocol.md): a RAP written in C++ that talks
// to its rapteam proxy over TCP. Blocking and single-threaded: request() sends a message and
// reads lines until its reply, keeping the proxy's other messages (offers, assignments, ...) for
// next_event(). Depends on Boost.Asio and nlohmann-json only, not on the rest of rapteam.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <optional>
#include <stdexcept>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/streambuf.hpp>
#include <nlohmann/json.hpp>

namespace rapteam_rap {

/// The proxy answered with an `error` (reason()), or refused the hello.
class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The connection ended.
class ConnectionClosed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The key in a key file: its first line without the line end. Throws std::runtime_error.
std::string read_key(const std::string& path);

class RapClient {
 public:
  /// Connects and says hello; throws ProtocolError if refused, ConnectionClosed or
  /// boost::system::system_error if the proxy cannot be reached.
  RapClient(const std::string& host, std::uint16_t port, const std::string& rap,
            const std::string& key);

  /// The welcome: `resumed`, `roles`, `offers` (interfaces/rap-protocol.md).
  const nlohmann::json& welcome() const { return welcome_; }

  /// Sends `{"type": type, "id": N, ...fields}` and returns its reply; an `error` reply throws
  /// ProtocolError with its reason.
  nlohmann::json request(const std::string& type, nlohmann::json fields = nlohmann::json::object());
  /// The next message from the proxy that is not a reply (offer, withdraw, assigned, revoked,
  /// teammate_free), blocking until one comes; throws ConnectionClosed when the connection ends.
  nlohmann::json next_event();
  /// The next such message if one has arrived already, without blocking: what was read with
  /// earlier replies first, then whole lines the socket has ready; nullopt if none. For a RAP
  /// that must act on a clock of its own (a simulator pacing its steps) and waits on
  /// native_handle() with poll(2) in between. Throws ConnectionClosed when the connection ended.
  std::optional<nlohmann::json> try_next_event();
  /// The socket's descriptor, to wait for it to become readable (poll(2)); never read from it.
  int native_handle() { return socket_.native_handle(); }

  void answer(std::uint64_t offer, bool accept);
  void progress(const nlohmann::json& role, double fraction);
  void done(const nlohmann::json& role);
  void observe(const std::string& cls, const std::string& id, nlohmann::json fields);

 private:
  nlohmann::json read_line();
  /// A whole line already buffered, parsed; nullopt if the buffer holds none.
  std::optional<nlohmann::json> buffered_line();

  boost::asio::io_context io_;
  boost::asio::ip::tcp::socket socket_;
  boost::asio::streambuf in_;
  std::deque<nlohmann::json> events_;
  std::uint64_t next_id_ = 1;
  nlohmann::json welcome_;
};

}  // namespace rapteam_rap
