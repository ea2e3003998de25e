#include "ws_connection.hpp"

#include <deque>
#include <utility>

#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

namespace rapteam::net::remote {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;

class WsConnection final : public Connection {
 public:
  WsConnection(asio::ip::tcp::socket socket, std::size_t max_message_bytes, Duration timeout,
               Handler& handler)
      : Connection(peer_of(socket), handler), ws_(std::move(socket)) {
    boost::system::error_code ec;
    beast::get_lowest_layer(ws_).socket().set_option(asio::ip::tcp::no_delay(true), ec);
    // Beast's timer bounds the opening and the closing handshake; no idle timeout and no pings of
    // Beast's own: a RAP may be quiet for as long as it likes (rap-protocol.md, "One connection").
    websocket::stream_base::timeout t{};
    t.handshake_timeout = std::chrono::duration_cast<std::chrono::steady_clock::duration>(timeout);
    t.idle_timeout = websocket::stream_base::none();
    t.keep_alive_pings = false;
    ws_.set_option(t);
    ws_.read_message_max(max_message_bytes);
  }

  void start() override;
  void send(std::string message) override;
  void close_after_sending(std::string why) override;
  void close_now(std::string why) override;
  const char* carrier() const override { return "WebSocket"; }

 private:
  std::shared_ptr<WsConnection> self() {
    return std::static_pointer_cast<WsConnection>(shared_from_this());
  }
  void read();
  void write();
  /// Ends the connection for the handler; `tear_down` closes the socket (else a closing
  /// handshake under way does).
  void finish(std::string why, bool tear_down);

  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer in_;
  std::deque<std::string> out_;
  bool open_ = false;  // the opening handshake is done
  bool writing_ = false;
  bool close_started_ = false;  // an async_close is under way (one at a time)
  std::string close_why_;
};

void WsConnection::start() {
  ws_.async_accept([self = self()](beast::error_code ec) {
    if (self->finished()) {
      return;
    }
    if (ec) {
      self->finish("no WebSocket handshake: " + ec.message(), true);
      return;
    }
    self->open_ = true;
    self->read();
    if (!self->out_.empty() || self->closing()) {
      self->write();
    }
  });
}

void WsConnection::read() {
  ws_.async_read(in_, [self = self()](beast::error_code ec, std::size_t) {
    if (self->ending()) {
      return;
    }
    if (ec == websocket::error::message_too_big) {
      // Beast has sent the close frame (1009) and closed already.
      self->finish("a message over the limit", true);
      return;
    }
    if (ec) {
      self->finish(ec == websocket::error::closed ? "the RAP closed the connection" : ec.message(),
                   true);
      return;
    }
    if (!self->ws_.got_text()) {
      self->close_now("a binary message (the protocol's messages are text)");
      return;
    }
    const std::string message = beast::buffers_to_string(self->in_.data());
    self->in_.consume(self->in_.size());
    if (self->deliver(message)) {
      self->read();
    }
  });
}

void WsConnection::send(std::string message) {
  if (ending()) {
    return;
  }
  out_.push_back(std::move(message));
  if (open_ && !writing_) {
    write();
  }
}

void WsConnection::write() {
  if (out_.empty()) {
    writing_ = false;
    if (closing()) {
      close_started_ = true;
      ws_.async_close(websocket::close_code::normal,
                      [self = self()](beast::error_code) { self->finish(self->close_why_, true); });
    }
    return;
  }
  writing_ = true;
  ws_.text(true);
  ws_.async_write(asio::buffer(out_.front()), [self = self()](beast::error_code ec, std::size_t) {
    if (self->finished()) {
      return;
    }
    if (ec) {
      self->finish(ec.message(), true);
      return;
    }
    self->out_.pop_front();
    self->write();
  });
}

void WsConnection::close_after_sending(std::string why) {
  if (ending()) {
    return;
  }
  if (!open_) {
    close_now(std::move(why));
    return;
  }
  begin_closing();
  close_why_ = std::move(why);
  if (!writing_) {
    write();
  }
}

void WsConnection::close_now(std::string why) {
  if (finished()) {
    return;
  }
  out_.clear();
  if (!open_ || close_started_) {
    finish(std::move(why), true);
    return;
  }
  // The closing handshake (1008, policy violation: nothing of the protocol is sent) goes on by
  // itself, bounded by the handshake timeout; the handler hears of the end at once.
  ws_.async_close(websocket::close_code::policy_error, [self = self()](beast::error_code) {
    boost::system::error_code ignored;
    beast::get_lowest_layer(self->ws_).socket().close(ignored);
  });
  finish(std::move(why), false);
}

void WsConnection::finish(std::string why, bool tear_down) {
  if (finished()) {
    return;
  }
  if (tear_down) {
    boost::system::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }
  report_closed(ws_.get_executor(), std::move(why));
}

}  // namespace

std::shared_ptr<Connection> make_ws_connection(asio::ip::tcp::socket socket,
                                               std::size_t max_message_bytes,
                                               Duration handshake_timeout,
                                               Connection::Handler& handler) {
  return std::make_shared<WsConnection>(std::move(socket), max_message_bytes, handshake_timeout,
                                        handler);
}

}  // namespace rapteam::net::remote
