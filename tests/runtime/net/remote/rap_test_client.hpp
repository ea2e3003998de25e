// A test's RAP-protocol client over TCP (lines) or WebSocket (text messages, Boost.Beast), all on
// the caller's io_context: every wait pumps that context until a condition holds, bounded by a
// real-time deadline, so that the adapter under test (on the same context) runs meanwhile.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

namespace rapteam::net::testing {

/// Runs `io` until `done()` or 10 s of real time; whether done() came true.
inline bool pump_until(boost::asio::io_context& io, const std::function<bool()>& done) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) {
      return false;
    }
    io.restart();
    io.run_one_for(std::chrono::milliseconds(20));
  }
  return true;
}

class RapTestClient : public std::enable_shared_from_this<RapTestClient> {
 public:
  enum class Over { Tcp, WebSocket };

  RapTestClient(boost::asio::io_context& io, Over over) : io_(io), over_(over), ws_(io) {}

  /// Connects to 127.0.0.1:port (and, over WebSocket, completes the opening handshake when
  /// `handshake`); false if that did not happen.
  bool connect(std::uint16_t port, bool handshake = true) {
    namespace asio = boost::asio;
    const asio::ip::tcp::endpoint to(asio::ip::make_address("127.0.0.1"), port);
    boost::system::error_code ec;
    beast_socket().connect(to, ec);
    if (ec) {
      return false;
    }
    if (over_ == Over::Tcp) {
      read_line();
      return true;
    }
    if (!handshake) {
      watch_raw();  // only to see the proxy end it
      return true;
    }
    std::optional<bool> shaken;
    ws_.async_handshake("127.0.0.1", "/rap",
                        [self = shared_from_this(), &shaken](boost::beast::error_code hec) {
                          shaken = !hec;
                          if (!hec) {
                            self->read_message();
                          } else {
                            self->closed_ = true;
                          }
                        });
    return pump_until(io_, [&] { return shaken.has_value(); }) && *shaken;
  }

  /// Sends one message as it is (a line gets its '\n' here).
  void send_raw(std::string text, bool binary = false) {
    out_.push_back({over_ == Over::Tcp ? text + "\n" : std::move(text), binary});
    if (out_.size() == 1) {
      write();
    }
  }
  void send(nlohmann::json message) { send_raw(message.dump()); }

  /// The next message from the proxy, or nullopt if the connection ended first (or 10 s passed).
  std::optional<nlohmann::json> next() {
    pump_until(io_, [&] { return !in_.empty() || closed_; });
    if (in_.empty()) {
      return std::nullopt;
    }
    auto m = nlohmann::json::parse(in_.front());
    in_.pop_front();
    return m;
  }

  /// Sends `message` with `id` and returns the proxy's reply to it, skipping nothing: a message
  /// that is not the reply is a test failure shown by the caller (it comes back instead).
  std::optional<nlohmann::json> request(nlohmann::json message, std::uint64_t id) {
    message["id"] = id;
    send(std::move(message));
    return next();
  }

  /// Whether the proxy ended the connection within 10 s, with nothing more received.
  bool wait_closed() {
    return pump_until(io_, [&] { return closed_; });
  }
  bool closed() const { return closed_; }
  std::size_t unread() const { return in_.size(); }

  void close() {
    boost::system::error_code ignored;
    beast_socket().close(ignored);
  }

 private:
  boost::asio::ip::tcp::socket& beast_socket() {
    return boost::beast::get_lowest_layer(ws_).socket();
  }

  void read_line() {
    boost::asio::async_read_until(
        beast_socket(), line_, '\n',
        [self = shared_from_this()](const boost::system::error_code& ec, std::size_t n) {
          if (ec) {
            self->closed_ = true;
            return;
          }
          std::string line(
              boost::asio::buffers_begin(self->line_.data()),
              boost::asio::buffers_begin(self->line_.data()) + static_cast<std::ptrdiff_t>(n) - 1);
          self->line_.consume(n);
          self->in_.push_back(std::move(line));
          self->read_line();
        });
  }

  void watch_raw() {
    beast_socket().async_read_some(
        boost::asio::buffer(raw_),
        [self = shared_from_this()](const boost::system::error_code& ec, std::size_t) {
          if (ec) {
            self->closed_ = true;
            return;
          }
          self->watch_raw();
        });
  }

  void read_message() {
    ws_.async_read(buffer_, [self = shared_from_this()](boost::beast::error_code ec, std::size_t) {
      if (ec) {
        self->closed_ = true;
        return;
      }
      self->in_.push_back(boost::beast::buffers_to_string(self->buffer_.data()));
      self->buffer_.consume(self->buffer_.size());
      self->read_message();
    });
  }

  void write() {
    auto done = [self = shared_from_this()](const boost::system::error_code& ec, std::size_t) {
      if (ec) {
        self->closed_ = true;
        return;
      }
      self->out_.pop_front();
      if (!self->out_.empty()) {
        self->write();
      }
    };
    if (over_ == Over::Tcp) {
      boost::asio::async_write(beast_socket(), boost::asio::buffer(out_.front().text), done);
    } else {
      ws_.binary(out_.front().binary);
      ws_.async_write(boost::asio::buffer(out_.front().text), done);
    }
  }

  struct Out {
    std::string text;
    bool binary;
  };

  boost::asio::io_context& io_;
  Over over_;
  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::asio::streambuf line_;
  boost::beast::flat_buffer buffer_;
  char raw_[256];
  std::deque<Out> out_;
  std::deque<std::string> in_;
  bool closed_ = false;
};

}  // namespace rapteam::net::testing
