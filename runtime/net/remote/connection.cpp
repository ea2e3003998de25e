#include "connection.hpp"

#include <deque>
#include <utility>

#include <boost/asio/post.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>

namespace rapteam::net::remote {

namespace asio = boost::asio;

bool Connection::deliver(std::string_view message) {
  if (handler_ != nullptr) {
    handler_->on_line(*this, message);
  }
  return !ending();
}

void Connection::report_closed(const asio::any_io_executor& executor, std::string why) {
  finished_ = true;
  asio::post(executor, [self = shared_from_this(), why = std::move(why)] {
    if (self->handler_ != nullptr) {
      self->handler_->on_closed(*self, why);
    }
  });
}

std::string peer_of(const asio::ip::tcp::socket& socket) {
  boost::system::error_code ec;
  const auto remote = socket.remote_endpoint(ec);
  return ec ? std::string("?") : remote.address().to_string() + ":" + std::to_string(remote.port());
}

namespace {

class TcpConnection final : public Connection {
 public:
  TcpConnection(asio::ip::tcp::socket socket, std::size_t max_line_bytes, Handler& handler)
      // The buffer's bound is the line limit: room for the longest line and its "\r\n", so that a
      // longer one fails the read (asio::error::not_found) before it is all in memory.
      : Connection(peer_of(socket), handler), socket_(std::move(socket)), in_(max_line_bytes + 2) {
    boost::system::error_code ec;
    // Lines are small and each is a message someone waits for: no Nagle delay (with the peer's
    // delayed acknowledgement it held an offer back some 40 ms).
    socket_.set_option(asio::ip::tcp::no_delay(true), ec);
  }

  void start() override { read(); }
  void send(std::string line) override;
  void close_after_sending(std::string why) override;
  void close_now(std::string why) override;
  const char* carrier() const override { return "TCP"; }

 private:
  std::shared_ptr<TcpConnection> self() {
    return std::static_pointer_cast<TcpConnection>(shared_from_this());
  }
  void read();
  void write();
  void finish(std::string why);

  asio::ip::tcp::socket socket_;
  asio::streambuf in_;
  std::deque<std::string> out_;
  bool writing_ = false;
  std::string close_why_;
};

void TcpConnection::read() {
  asio::async_read_until(
      socket_, in_, '\n', [self = self()](const boost::system::error_code& ec, std::size_t n) {
        if (self->ending()) {
          return;
        }
        if (ec == asio::error::not_found) {
          self->close_now("a line over the limit");
          return;
        }
        if (ec) {
          self->finish(ec == asio::error::eof ? "the RAP closed the connection" : ec.message());
          return;
        }
        std::string line(asio::buffers_begin(self->in_.data()),
                         asio::buffers_begin(self->in_.data()) + static_cast<std::ptrdiff_t>(n));
        self->in_.consume(n);
        line.pop_back();  // '\n'
        if (!line.empty() && line.back() == '\r') {
          line.pop_back();
        }
        if (self->deliver(line)) {
          self->read();
        }
      });
}

void TcpConnection::send(std::string line) {
  if (ending()) {
    return;
  }
  line.push_back('\n');
  out_.push_back(std::move(line));
  if (!writing_) {
    write();
  }
}

void TcpConnection::write() {
  if (out_.empty()) {
    writing_ = false;
    if (closing()) {
      boost::system::error_code ignored;
      socket_.shutdown(asio::ip::tcp::socket::shutdown_both, ignored);
      finish(close_why_);
    }
    return;
  }
  writing_ = true;
  asio::async_write(socket_, asio::buffer(out_.front()),
                    [self = self()](const boost::system::error_code& ec, std::size_t) {
                      if (self->finished()) {
                        return;
                      }
                      if (ec) {
                        self->finish(ec.message());
                        return;
                      }
                      self->out_.pop_front();
                      self->write();
                    });
}

void TcpConnection::close_after_sending(std::string why) {
  if (ending()) {
    return;
  }
  begin_closing();
  close_why_ = std::move(why);
  if (!writing_) {
    write();
  }
}

void TcpConnection::close_now(std::string why) {
  out_.clear();
  finish(std::move(why));
}

void TcpConnection::finish(std::string why) {
  if (finished()) {
    return;
  }
  boost::system::error_code ignored;
  socket_.close(ignored);
  report_closed(socket_.get_executor(), std::move(why));
}

}  // namespace

std::shared_ptr<Connection> make_tcp_connection(asio::ip::tcp::socket socket,
                                                std::size_t max_line_bytes,
                                                Connection::Handler& handler) {
  return std::make_shared<TcpConnection>(std::move(socket), max_line_bytes, handler);
}

}  // namespace rapteam::net::remote
