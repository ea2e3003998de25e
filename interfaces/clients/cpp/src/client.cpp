#include <algorithm>
#include <fstream>

#include <boost/asio/connect.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/write.hpp>
#include <poll.h>
#include <rapteam_rap/client.hpp>

namespace rapteam_rap {

namespace asio = boost::asio;
using nlohmann::json;

namespace {
constexpr std::size_t kMaxLineBytes = 65536;  // interfaces/rap-protocol.md, "Limits"
}

std::string read_key(const std::string& path) {
  std::ifstream in(path);
  std::string key;
  if (!in || !std::getline(in, key)) {
    throw std::runtime_error("cannot read the key file " + path);
  }
  if (!key.empty() && key.back() == '\r') {
    key.pop_back();
  }
  return key;
}

RapClient::RapClient(const std::string& host, std::uint16_t port, const std::string& rap,
                     const std::string& key)
    : socket_(io_), in_(kMaxLineBytes + 2) {
  asio::ip::tcp::resolver resolver(io_);
  asio::connect(socket_, resolver.resolve(host, std::to_string(port)));
  socket_.set_option(asio::ip::tcp::no_delay(true));
  welcome_ = request("hello", {{"protocol", 1}, {"rap", rap}, {"key", key}});
}

json RapClient::read_line() {
  boost::system::error_code ec;
  const std::size_t n = asio::read_until(socket_, in_, '\n', ec);
  if (ec) {
    throw ConnectionClosed("the connection to the proxy ended: " + ec.message());
  }
  std::string line(asio::buffers_begin(in_.data()),
                   asio::buffers_begin(in_.data()) + static_cast<std::ptrdiff_t>(n));
  in_.consume(n);
  return json::parse(line);
}

std::optional<json> RapClient::buffered_line() {
  const auto begin = asio::buffers_begin(in_.data());
  const auto end = asio::buffers_end(in_.data());
  const auto newline = std::find(begin, end, '\n');
  if (newline == end) {
    return std::nullopt;
  }
  std::string line(begin, newline + 1);
  in_.consume(line.size());
  return json::parse(line);
}

std::optional<json> RapClient::try_next_event() {
  while (events_.empty()) {
    std::optional<json> message = buffered_line();
    if (!message) {
      // Only what the socket has ready: a non-blocking read of at most that much.
      boost::system::error_code ec;
      const std::size_t ready = socket_.available(ec);
      if (!ec && ready == 0) {
        // Ready for reading with nothing to read is the peer's close: read to learn which.
        pollfd fd{socket_.native_handle(), POLLIN, 0};
        if (::poll(&fd, 1, 0) <= 0 || (fd.revents & (POLLIN | POLLHUP | POLLERR)) == 0) {
          return std::nullopt;
        }
      }
      if (ec) {
        throw ConnectionClosed("the connection to the proxy ended: " + ec.message());
      }
      const std::size_t room = in_.max_size() - in_.size();
      if (room == 0) {
        throw ConnectionClosed("a line from the proxy over the protocol's limit");
      }
      auto buffers = in_.prepare(std::min(room, std::max<std::size_t>(ready, 1)));
      const std::size_t n = socket_.read_some(buffers, ec);
      if (ec) {
        throw ConnectionClosed("the connection to the proxy ended: " + ec.message());
      }
      in_.commit(n);
      continue;
    }
    if (!message->contains("re")) {
      events_.push_back(std::move(*message));
    }
  }
  json event = std::move(events_.front());
  events_.pop_front();
  return event;
}

json RapClient::request(const std::string& type, json fields) {
  json message = std::move(fields);
  message["type"] = type;
  const std::uint64_t id = next_id_++;
  message["id"] = id;
  const std::string line = message.dump() + "\n";
  if (line.size() > kMaxLineBytes + 1) {
    throw std::length_error("a message over the protocol's line limit");
  }
  asio::write(socket_, asio::buffer(line));
  while (true) {
    json reply = read_line();
    if (!reply.contains("re")) {
      events_.push_back(std::move(reply));
      continue;
    }
    if (reply["re"] != id) {
      continue;  // a reply to no request of ours (not sent by a correct proxy)
    }
    if (reply.value("type", "") == "error") {
      throw ProtocolError(reply.value("reason", std::string("error")));
    }
    return reply;
  }
}

json RapClient::next_event() {
  while (events_.empty()) {
    json message = read_line();
    if (!message.contains("re")) {
      events_.push_back(std::move(message));
    }
  }
  json event = std::move(events_.front());
  events_.pop_front();
  return event;
}

void RapClient::answer(std::uint64_t offer, bool accept) {
  request("answer", {{"offer", offer}, {"accept", accept}});
}

void RapClient::progress(const json& role, double fraction) {
  request("progress", {{"role", role}, {"fraction", fraction}});
}

void RapClient::done(const json& role) {
  request("done", {{"role", role}});
}

void RapClient::observe(const std::string& cls, const std::string& id, json fields) {
  request("observe", {{"belief", {{"class", cls}, {"id", id}, {"fields", std::move(fields)}}}});
}

}  // namespace rapteam_rap
