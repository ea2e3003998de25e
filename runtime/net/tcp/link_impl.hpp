// The inside of a TcpLink (internal): a Stream (TLS or plain), a Local per proxy opened (its
// listener and the connections it accepted), an Outgoing per (from, to) pair that dialled, and
// the Impl that owns them. A connection carries both directions: the dialler's frames, and the
// accepting proxy's answers (sent on the accepted connection when it has no Outgoing of its own
// to the dialler). Every object here lives on the link's io_context thread. Connections outlive the
// link while their handlers are pending (they hold themselves by shared_ptr); the link detaches
// them (link_ = nullptr) before it goes, and a detached connection's handlers do nothing.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/ssl/context.hpp>
#include <boost/asio/ssl/stream.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>

#include <rapteam/net/tcp_link.hpp>
#include <rapteam/wire/codec.hpp>

namespace rapteam::net::tcp_detail {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using error_code = boost::system::error_code;

/// A TCP socket, with TLS over it or not.
class Stream {
 public:
  Stream(tcp::socket socket, asio::ssl::context* tls) {
    if (tls != nullptr)
      tls_.emplace(std::move(socket), *tls);
    else
      plain_.emplace(std::move(socket));
  }
  tcp::socket& socket() { return tls_ ? tls_->next_layer() : *plain_; }
  /// Null on a plain stream.
  asio::ssl::stream<tcp::socket>* tls() { return tls_ ? &*tls_ : nullptr; }

  template <typename Buffer, typename Handler>
  void async_read_some(const Buffer& buffer, Handler&& handler) {
    if (tls_)
      tls_->async_read_some(buffer, std::forward<Handler>(handler));
    else
      plain_->async_read_some(buffer, std::forward<Handler>(handler));
  }
  template <typename Buffer, typename Handler>
  void async_write(const Buffer& buffer, Handler&& handler) {
    if (tls_)
      asio::async_write(*tls_, buffer, std::forward<Handler>(handler));
    else
      asio::async_write(*plain_, buffer, std::forward<Handler>(handler));
  }
  /// Closes the socket; pending operations complete with operation_aborted.
  void close() {
    error_code ignored;
    socket().shutdown(tcp::socket::shutdown_both, ignored);
    socket().close(ignored);
  }

 private:
  std::optional<asio::ssl::stream<tcp::socket>> tls_;
  std::optional<tcp::socket> plain_;
};

class Impl;
class Incoming;

/// A proxy opened on the link.
struct Local {
  Local(asio::io_context& io, RapId id_, Link::FrameHandler handler)
      : id(std::move(id_)), on_frame(std::move(handler)), acceptor(io), accept_pause(io) {}
  RapId id;
  Link::FrameHandler on_frame;
  std::unique_ptr<asio::ssl::context> tls;  // null on a plain link
  tcp::acceptor acceptor;
  asio::steady_timer accept_pause;  // waits accept_retry after a failed accept
  std::size_t accepts_failing = 0;  // failed accepts in a row (logged at the first and after)
  Endpoint bound;
  std::set<std::shared_ptr<Incoming>> incoming;
  /// The latest connection accepted from each peer whose Hello it checked: frames to that peer
  /// go on it when this proxy has no Outgoing to the peer.
  std::map<RapId, std::weak_ptr<Incoming>> accepted;
  bool open = true;
};

/// Encoded frames waiting for a connection's socket, bounded by the link's configuration.
struct WriteQueue {
  std::string bytes;  // encoded frames (with their stream prefixes) not yet handed to the socket
  std::size_t frames = 0;
  bool in_flight = false;  // a write is under way
  /// Appends the frame; false (and nothing appended) past max_queued_frames/bytes.
  bool admit(std::string_view frame, const TcpLinkConfig& config) {
    if (frames >= config.max_queued_frames || bytes.size() + frame.size() > config.max_queued_bytes)
      return false;
    bytes.append(frame);
    ++frames;
    return true;
  }
  bool busy() const { return frames > 0 || in_flight; }
  /// What the next write sends: every queued frame, in a buffer of the write's own (a connection
  /// that fails and is replaced while the write is pending cannot have it reused under it), and
  /// how many frames it holds. Marks the write in flight; the queue keeps its capacity.
  std::pair<std::shared_ptr<std::string>, std::size_t> take() {
    auto batch = std::make_shared<std::string>();
    batch->swap(bytes);
    bytes.reserve(batch->capacity());
    in_flight = true;
    return {std::move(batch), std::exchange(frames, 0)};
  }
  void clear() {
    bytes.clear();
    frames = 0;
  }
};

/// A connection `from` (opened here) made to `to`'s endpoint: carries from's frames to `to`, and
/// the frames `to` sends back on it (each checked to be from `to` for `from`).
class Outgoing : public std::enable_shared_from_this<Outgoing> {
 public:
  Outgoing(Impl& link, RapId from, RapId to, Endpoint where, asio::ssl::context* tls);
  /// Queues the encoded frame (with its stream prefix); connects first if not connected.
  /// False when the queue is full (the frame is dropped).
  bool send(std::string_view bytes, std::uint64_t incarnation);
  /// Writes what is queued, then closes (the proxy closed; a Bye should reach the peer).
  void finish();
  /// Closes now and forgets the link.
  void detach();
  /// Frames are queued or being written.
  bool busy() const { return queue_.busy(); }

 private:
  enum class State { Idle, Connecting, Ready, Waiting };
  void connect();
  void connected(std::uint64_t generation, const error_code& connect_error);
  void on_handshaken(std::uint64_t generation);
  void write_more();
  void read_more(std::uint64_t generation);
  void on_bytes(std::uint64_t generation, std::size_t count);
  void fail(std::uint64_t generation, const std::string& why);
  void close_stream();

  Impl* link_;
  RapId from_, to_;
  Endpoint where_;
  asio::ssl::context* tls_;
  State state_ = State::Idle;
  std::uint64_t generation_ = 0;    // of the current connection: handlers of older ones do nothing
  std::shared_ptr<Stream> stream_;  // shared with its pending handlers
  tcp::resolver resolver_;
  asio::steady_timer deadline_;  // connect + handshake
  asio::steady_timer backoff_;
  std::chrono::milliseconds delay_;
  std::chrono::steady_clock::time_point connected_at_{};
  std::size_t failures_ = 0;  // in a row
  std::uint64_t incarnation_ = 0;
  WriteQueue queue_;
  bool finishing_ = false;
  wire::StreamDecoder decoder_;  // of the current connection
  // Not zeroed (as Incoming's): a team of a hundred proxies in one process has thousands.
  std::array<char, 65536> buffer_;
};

/// A connection a peer made to a Local: checked (TLS, Hello), then read frame by frame; once its
/// Hello is checked, it also carries the Local's frames to that peer.
class Incoming : public std::enable_shared_from_this<Incoming> {
 public:
  Incoming(Impl& link, std::shared_ptr<Local> local, tcp::socket socket);
  void start();
  /// Queues an encoded frame from the Local to the peer its Hello named. False when the queue is
  /// full or the connection is closing (the frame is dropped).
  bool send(std::string_view bytes);
  bool busy() const { return queue_.busy(); }
  /// Writes what is queued (within the handshake timeout), then closes: the Local closed.
  void finish();
  /// Closes now and forgets the link.
  void detach();

 private:
  void write_more();
  void read_more();
  void on_bytes(std::size_t count);
  /// Closes the connection for `why`, logged and counted as a refusal.
  void refuse(const std::string& why);
  void drop();  // closed without blame (the peer left, the proxy closed)

  Impl* link_;
  std::shared_ptr<Local> local_;
  std::shared_ptr<Stream> stream_;
  std::string peer_address_;
  std::optional<std::string> certified_;  // the proxy the peer's certificate names (TLS)
  std::optional<RapId> claimed_;          // the proxy its Hello names
  wire::StreamDecoder decoder_;
  asio::steady_timer deadline_;  // TLS + Hello; then, when finishing, the last writes
  WriteQueue queue_;
  bool finishing_ = false;
  // Not zeroed: reads fill what they return, and zeroing 64 KiB per connection cost a team of a
  // hundred proxies in one process (thousands of connections) more than its frames did.
  std::array<char, 65536> buffer_;
};

class Impl {
 public:
  Impl(asio::io_context& io_, TcpLinkConfig config_);

  void log(LogLevel level, const RapId& proxy, const std::string& text) const {
    if (config.log != nullptr)
      config.log->write(level, proxy, text);
  }
  void accept(const std::shared_ptr<Local>& local);
  std::optional<Endpoint> endpoint_of(const RapId& peer) const;
  void forget(const std::shared_ptr<Incoming>& connection, Local& local) {
    local.incoming.erase(connection);
  }

  asio::io_context& io;
  TcpLinkConfig config;
  TcpLink::Counters counters;
  std::map<RapId, std::shared_ptr<Local>> locals;
  std::map<std::pair<RapId, RapId>, std::shared_ptr<Outgoing>> outgoing;
  std::set<std::shared_ptr<Outgoing>> finishing;           // closed proxies' connections, draining
  std::set<std::shared_ptr<Incoming>> finishing_incoming;  // the same, accepted ones
  std::set<std::string> warned;                            // what was logged once
};

}  // namespace rapteam::net::tcp_detail
