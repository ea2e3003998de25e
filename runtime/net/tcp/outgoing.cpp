// An outgoing connection: connect on demand, TLS as a client (the peer must be the proxy we
// meant), a Hello first, then the queued frames in order, batched into as few writes as the
// socket allows; the frames the peer sends back on it are read and delivered (each must be from
// the peer to this proxy). On failure it waits (exponential back-off) and connects again while
// frames wait.
#include <algorithm>

#include <boost/asio/ssl/stream_base.hpp>

#include "link_impl.hpp"
#include "tls_context.hpp"

namespace rapteam::net::tcp_detail {

namespace {

// A connection that lasted this long was a good one: the next failure starts the back-off again.
constexpr auto kStable = std::chrono::seconds(1);

}  // namespace

Outgoing::Outgoing(Impl& link, RapId from, RapId to, Endpoint where, asio::ssl::context* tls)
    : link_(&link),
      from_(std::move(from)),
      to_(std::move(to)),
      where_(std::move(where)),
      tls_(tls),
      resolver_(link.io),
      deadline_(link.io),
      backoff_(link.io),
      delay_(link.config.reconnect_initial),
      decoder_(link.config.limits) {}

bool Outgoing::send(std::string_view bytes, std::uint64_t incarnation) {
  if (link_ == nullptr || finishing_)
    return false;
  if (!queue_.admit(bytes, link_->config))
    return false;
  incarnation_ = incarnation;
  if (state_ == State::Idle)
    connect();
  else if (state_ == State::Ready)
    write_more();
  return true;
}

void Outgoing::connect() {
  state_ = State::Connecting;
  // The peer may have moved (set_peer): a restarted proxy listening on another port.
  if (auto where = link_->endpoint_of(to_))
    where_ = std::move(*where);
  const std::uint64_t generation = ++generation_;
  auto self = shared_from_this();
  deadline_.expires_after(link_->config.handshake_timeout);
  deadline_.async_wait([self, generation](const error_code& error) {
    if (!error && self->generation_ == generation && self->state_ == State::Connecting)
      self->fail(generation, "no connection within the handshake timeout");
  });
  error_code not_numeric;
  const auto address = asio::ip::make_address(where_.host, not_numeric);
  if (!not_numeric) {
    // A numeric address (loopback's, and a roster's usual) needs no resolver: its thread and
    // the hand-over to it and back cost more than the connection itself.
    stream_ = std::make_shared<Stream>(tcp::socket(link_->io), tls_);
    stream_->socket().async_connect(
        tcp::endpoint(address, where_.port),
        [self, generation, stream = stream_](const error_code& connect_error) {
          self->connected(generation, connect_error);
        });
    return;
  }
  resolver_.async_resolve(
      where_.host, std::to_string(where_.port),
      [self, generation](const error_code& error, const tcp::resolver::results_type& results) {
        if (self->link_ == nullptr || self->generation_ != generation)
          return;
        if (error)
          return self->fail(generation,
                            "cannot resolve " + self->where_.str() + ": " + error.message());
        self->stream_ = std::make_shared<Stream>(tcp::socket(self->link_->io), self->tls_);
        asio::async_connect(self->stream_->socket(), results,
                            [self, generation, stream = self->stream_](
                                const error_code& connect_error, const tcp::endpoint&) {
                              self->connected(generation, connect_error);
                            });
      });
}

void Outgoing::connected(std::uint64_t generation, const error_code& connect_error) {
  if (link_ == nullptr || generation_ != generation)
    return;
  if (connect_error)
    return fail(generation, "cannot connect: " + connect_error.message());
  error_code ignored;
  stream_->socket().set_option(tcp::no_delay(true), ignored);
  auto* tls = stream_->tls();
  if (tls == nullptr)
    return on_handshaken(generation);
  tls->async_handshake(asio::ssl::stream_base::client, [self = shared_from_this(), generation,
                                                        stream = stream_](const error_code& e) {
    if (self->link_ == nullptr || self->generation_ != generation)
      return;
    SSL* ssl = stream->tls()->native_handle();
    if (e)
      return self->fail(generation, "TLS handshake failed: " + handshake_failure(e, ssl));
    // The chain verified against the team CA; it must also be the proxy we meant, not another
    // member of the team listening there.
    std::string why_not;
    const auto name = peer_proxy_name(ssl, why_not);
    if (!name)
      return self->fail(generation, "refused the peer: " + why_not);
    if (*name != self->to_)
      return self->fail(generation, "refused the peer: its certificate names '" + *name +
                                        "', not '" + self->to_ + "'");
    self->on_handshaken(generation);
  });
}

void Outgoing::on_handshaken(std::uint64_t generation) {
  deadline_.cancel();
  state_ = State::Ready;
  ++link_->counters.connections_opened;
  decoder_ = wire::StreamDecoder(link_->config.limits);
  connected_at_ = std::chrono::steady_clock::now();
  if (failures_ > 0) {
    link_->log(LogLevel::Info, from_,
               "connected to '" + to_ + "' at " + where_.str() + " after " +
                   std::to_string(failures_) + " failed attempt(s)");
  }
  failures_ = 0;
  // The Hello goes first on every connection: it names who is sending (checked against the
  // certificate by the receiver) and for whom.
  wire::Frame hello;
  hello.kind = wire::FrameKind::Hello;
  hello.from = from_;
  hello.to = to_;
  hello.incarnation = incarnation_;
  std::string first;
  try {
    first = wire::encode_for_stream(hello, link_->config.limits);
  } catch (const wire::DecodeError& error) {
    return fail(generation, std::string("cannot encode the Hello: ") + error.what());
  }
  queue_.bytes.insert(0, first);
  ++queue_.frames;
  read_more(generation);
  write_more();
}

void Outgoing::write_more() {
  if (queue_.in_flight || state_ != State::Ready)
    return;
  if (queue_.bytes.empty()) {
    if (finishing_)
      detach();
    return;
  }
  auto [taken, count] = queue_.take();
  const std::shared_ptr<std::string> batch = std::move(taken);
  const std::size_t frames = count;
  const std::uint64_t generation = generation_;
  auto self = shared_from_this();
  stream_->async_write(asio::buffer(*batch), [self, generation, batch, frames, stream = stream_](
                                                 const error_code& error, std::size_t) {
    if (self->link_ == nullptr || self->generation_ != generation)
      return;
    self->queue_.in_flight = false;
    if (error)
      return self->fail(generation, "cannot write: " + error.message());
    self->link_->counters.frames_sent += frames;
    self->write_more();
  });
}

void Outgoing::read_more(std::uint64_t generation) {
  auto self = shared_from_this();
  stream_->async_read_some(asio::buffer(buffer_), [self, generation, stream = stream_](
                                                      const error_code& error, std::size_t count) {
    if (self->link_ == nullptr || self->generation_ != generation)
      return;
    if (error)
      return self->fail(generation, error == asio::error::eof ? std::string("closed by the peer")
                                                              : "closed: " + error.message());
    self->on_bytes(generation, count);
  });
}

void Outgoing::on_bytes(std::uint64_t generation, std::size_t count) {
  std::vector<wire::Frame> frames;
  try {
    frames = decoder_.feed(std::string_view(buffer_.data(), count));
  } catch (const wire::DecodeError& error) {
    ++link_->counters.connections_refused;
    return fail(generation, std::string("malformed frame from the peer: ") + error.what());
  }
  // The handler may close this proxy (or the link) while we deliver: stop as soon as this
  // connection is no longer the current one.
  const auto self = shared_from_this();
  for (wire::Frame& frame : frames) {
    if (link_ == nullptr || generation_ != generation || finishing_)
      return;
    if (frame.from != to_ || frame.to != from_) {
      ++link_->counters.connections_refused;
      return fail(generation, "refused a " + std::string(wire::to_string(frame.kind)) +
                                  " frame from '" + frame.from + "' to '" + frame.to +
                                  "' on the connection of '" + from_ + "' to '" + to_ + "'");
    }
    const auto local = link_->locals.find(from_);
    if (local == link_->locals.end())
      return;
    const std::shared_ptr<Local> keep = local->second;
    ++link_->counters.frames_received;
    keep->on_frame(std::move(frame));
  }
  if (link_ != nullptr && generation_ == generation)
    read_more(generation);
}

void Outgoing::fail(std::uint64_t generation, const std::string& why) {
  if (link_ == nullptr || generation != generation_)
    return;
  ++generation_;  // every handler of this connection now does nothing
  const bool was_ready = state_ == State::Ready;
  close_stream();
  ++link_->counters.connects_failed;
  // What was being written may or may not have arrived: lost, as on any best-effort link.
  queue_.in_flight = false;
  if (finishing_) {
    detach();
    return;
  }
  if (was_ready && std::chrono::steady_clock::now() - connected_at_ >= kStable)
    delay_ = link_->config.reconnect_initial;
  // The first failure of a run is worth a warning; the retries after it are not.
  link_->log(failures_ == 0 ? LogLevel::Warning : LogLevel::Debug, from_,
             "connection to '" + to_ + "' at " + where_.str() + ": " + why + "; retrying in " +
                 std::to_string(delay_.count()) + " ms while frames wait");
  ++failures_;
  state_ = State::Waiting;
  auto self = shared_from_this();
  backoff_.expires_after(delay_);
  delay_ = std::min(delay_ * 2, link_->config.reconnect_max);
  backoff_.async_wait([self](const error_code& error) {
    if (error || self->link_ == nullptr || self->state_ != State::Waiting)
      return;
    self->state_ = State::Idle;
    if (!self->queue_.bytes.empty())
      self->connect();
  });
}

void Outgoing::finish() {
  finishing_ = true;
  if (state_ != State::Ready || !queue_.busy()) {
    detach();
    return;
  }
  // Bounded: a peer that does not read within the handshake timeout loses the rest.
  auto self = shared_from_this();
  deadline_.expires_after(link_->config.handshake_timeout);
  deadline_.async_wait([self](const error_code& error) {
    if (!error)
      self->detach();
  });
}

void Outgoing::close_stream() {
  deadline_.cancel();
  error_code ignored;
  resolver_.cancel();
  if (stream_)
    stream_->close();
}

void Outgoing::detach() {
  if (link_ == nullptr)
    return;
  ++generation_;
  close_stream();
  backoff_.cancel();
  queue_.clear();
  Impl* link = link_;
  link_ = nullptr;
  link->finishing.erase(shared_from_this());
}

}  // namespace rapteam::net::tcp_detail
