// One connection of the RAP protocol, whatever carries it: messages in (each handed to a handler,
// at most max_message_bytes long), messages out (queued, written in order), and one report when
// it ends. Over TCP a message is a line (make_tcp_connection); over WebSocket it is a text message
// (make_ws_connection, ws_connection.hpp). Runs on one io_context thread; nothing here is
// thread-safe, nor needs to be.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/ip/tcp.hpp>

#include <rapteam/interfaces/executor.hpp>

namespace rapteam::net::remote {

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  class Handler {
   public:
    virtual ~Handler() = default;
    /// A message: over TCP a line without its '\n' (and without a '\r' before it).
    virtual void on_line(Connection& connection, std::string_view line) = 0;
    /// The connection ended (`why` for the log); called once, never from inside a call of ours.
    virtual void on_closed(Connection& connection, const std::string& why) = 0;
  };

  virtual ~Connection() = default;

  /// Starts reading messages (over WebSocket: after the opening handshake).
  virtual void start() = 0;
  /// Queues one message (over TCP a '\n' is added). Ignored once the connection is closing.
  virtual void send(std::string line) = 0;
  /// Writes what is queued, then closes (a refused hello: the error reaches the RAP first).
  virtual void close_after_sending(std::string why) = 0;
  /// Closes now; nothing queued is written (a malformed line: a disconnect and nothing else).
  virtual void close_now(std::string why) = 0;
  /// No more calls to the handler (it is going away).
  void detach() { handler_ = nullptr; }

  std::string peer() const { return peer_; }
  /// "TCP" or "WebSocket", for the log.
  virtual const char* carrier() const = 0;
  /// The number for the next message this side sends (interfaces/rap-protocol.md: ids).
  std::uint64_t next_id() { return next_id_++; }

  // The adapter's bookkeeping of this connection.
  bool welcomed = false;
  TimePoint last_heard{};             ///< when the last message came, on the proxy's clock
  Executor::TimerId hello_timer = 0;  ///< closes it if no hello came in time

 protected:
  Connection(std::string peer, Handler& handler) : peer_(std::move(peer)), handler_(&handler) {}

  // What every carrier does alike once it has framed a message or is ending; the framing, the
  // queue and the writes are the carrier's own.

  /// Finished: the handler heard (or is about to hear) of the end; nothing more happens.
  bool finished() const { return finished_; }
  /// Writing what is queued, then closing (close_after_sending).
  bool closing() const { return closing_; }
  void begin_closing() { closing_ = true; }
  /// Finished or closing: nothing more is read, and send() queues nothing.
  bool ending() const { return finished_ || closing_; }
  /// A message the carrier framed: to the handler, unless detached. True when the next one is to
  /// be read (the handler did not close the connection meanwhile).
  bool deliver(std::string_view message);
  /// Marks the connection finished and reports `why` to the handler from a handler of its own on
  /// `executor`, so that the handler never sees the end inside on_line. The caller has checked
  /// finished() and closed what it closes.
  void report_closed(const boost::asio::any_io_executor& executor, std::string why);

 private:
  std::string peer_;
  Handler* handler_;
  std::uint64_t next_id_ = 1;
  bool closing_ = false;
  bool finished_ = false;
};

/// "ADDRESS:PORT" of the socket's peer, or "?".
std::string peer_of(const boost::asio::ip::tcp::socket& socket);

/// The RAP protocol over TCP: one message per line.
std::shared_ptr<Connection> make_tcp_connection(boost::asio::ip::tcp::socket socket,
                                                std::size_t max_line_bytes,
                                                Connection::Handler& handler);

}  // namespace rapteam::net::remote
