// One TCP connection of the RAP protocol: lines in (each handed to a handler, at most
// max_line_bytes long), lines out (queued, written in order), and one report when it ends. Runs
// on one io_context thread; nothing here is thread-safe, nor needs to be.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <string_view>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/streambuf.hpp>

namespace rapteam::net::remote {

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  class Handler {
   public:
    virtual ~Handler() = default;
    /// A line without its '\n' (and without a '\r' before it).
    virtual void on_line(Connection& connection, std::string_view line) = 0;
    /// The connection ended (`why` for the log); called once, never from inside a call of ours.
    virtual void on_closed(Connection& connection, const std::string& why) = 0;
  };

  Connection(boost::asio::ip::tcp::socket socket, std::size_t max_line_bytes, Handler& handler);

  /// Starts reading lines.
  void start();
  /// Queues `line` and a '\n'. Ignored once the connection is closing.
  void send(std::string line);
  /// Writes what is queued, then closes (a refused hello: the error reaches the RAP first).
  void close_after_sending(std::string why);
  /// Closes now; nothing queued is written (a malformed line: a disconnect and nothing else).
  void close_now(std::string why);
  /// No more calls to the handler (it is going away).
  void detach() { handler_ = nullptr; }

  std::string peer() const { return peer_; }
  /// The number for the next message this side sends (interfaces/rap-protocol.md: ids).
  std::uint64_t next_id() { return next_id_++; }
  bool welcomed = false;

 private:
  void read();
  void write();
  void finish(std::string why);

  boost::asio::ip::tcp::socket socket_;
  boost::asio::streambuf in_;
  std::deque<std::string> out_;
  std::string peer_;
  Handler* handler_;
  std::uint64_t next_id_ = 1;
  bool writing_ = false;
  bool closing_ = false;
  bool finished_ = false;
  std::string close_why_;
};

}  // namespace rapteam::net::remote
