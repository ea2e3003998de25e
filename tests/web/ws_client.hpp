// A test's WebSocket client on Boost.Beast: connects to 127.0.0.1, sends text frames in order,
// and hands every frame it receives to a callback. All on the caller's io_context.
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <string>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>

namespace rapteam::web::testing {

class WsClient : public std::enable_shared_from_this<WsClient> {
 public:
  using OnText = std::function<void(const std::string&)>;
  using OnReady = std::function<void(bool ok)>;

  WsClient(boost::asio::io_context& io, std::uint16_t port, std::string target)
      : ws_(io), port_(port), target_(std::move(target)) {}

  void start(OnReady ready, OnText text) {
    ready_ = std::move(ready);
    text_ = std::move(text);
    const boost::asio::ip::tcp::endpoint to(boost::asio::ip::make_address("127.0.0.1"), port_);
    boost::beast::get_lowest_layer(ws_).async_connect(to, [self = shared_from_this()](
                                                              boost::beast::error_code ec) {
      if (ec) {
        self->ready_(false);
        return;
      }
      self->ws_.async_handshake("127.0.0.1", self->target_, [self](boost::beast::error_code hec) {
        self->ready_(!hec);
        if (!hec) {
          self->read();
        }
      });
    });
  }

  void send(std::string text) {
    queue_.push_back(std::move(text));
    if (queue_.size() == 1) {
      write();
    }
  }

  void close() {
    boost::beast::error_code ignored;
    boost::beast::get_lowest_layer(ws_).socket().close(ignored);
  }

 private:
  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](boost::beast::error_code ec, std::size_t) {
      if (ec) {
        return;
      }
      if (self->text_) {
        self->text_(boost::beast::buffers_to_string(self->buffer_.data()));
      }
      self->buffer_.consume(self->buffer_.size());
      self->read();
    });
  }

  void write() {
    ws_.async_write(boost::asio::buffer(queue_.front()),
                    [self = shared_from_this()](boost::beast::error_code ec, std::size_t) {
                      if (ec) {
                        return;
                      }
                      self->queue_.pop_front();
                      if (!self->queue_.empty()) {
                        self->write();
                      }
                    });
  }

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  std::uint16_t port_;
  std::string target_;
  boost::beast::flat_buffer buffer_;
  std::deque<std::string> queue_;
  OnReady ready_;
  OnText text_;
};

}  // namespace rapteam::web::testing
