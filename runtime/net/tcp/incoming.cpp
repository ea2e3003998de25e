// An incoming connection: TLS as a server (the chain is verified by OpenSSL against the team CA
// during the handshake), then a Hello that must name the proxy the certificate names and the
// proxy this listener belongs to, then frames, each from that peer to this proxy. Anything else
// closes this connection alone, logged with the reason. Once the Hello is checked the connection
// also carries this proxy's frames to that peer (TcpLink::send uses it when this proxy has not
// dialled the peer itself): one connection per pair that talks, whichever side spoke first.
#include <boost/asio/ssl/stream_base.hpp>

#include "link_impl.hpp"
#include "tls_context.hpp"

namespace rapteam::net::tcp_detail {

namespace {

std::string_view kind_name(wire::FrameKind kind) {
  switch (kind) {
    case wire::FrameKind::Hello:
      return "Hello";
    case wire::FrameKind::Data:
      return "Data";
    case wire::FrameKind::Ack:
      return "Ack";
    case wire::FrameKind::Heartbeat:
      return "Heartbeat";
    case wire::FrameKind::Bye:
      return "Bye";
  }
  return "unknown";
}

}  // namespace

Incoming::Incoming(Impl& link, std::shared_ptr<Local> local, tcp::socket socket)
    : link_(&link), local_(std::move(local)), decoder_(link.config.limits), deadline_(link.io) {
  error_code error;
  const auto remote = socket.remote_endpoint(error);
  peer_address_ = error ? std::string("an unknown address")
                        : remote.address().to_string() + ":" + std::to_string(remote.port());
  socket.set_option(tcp::no_delay(true), error);
  stream_ = std::make_shared<Stream>(std::move(socket), local_->tls.get());
}

void Incoming::start() {
  auto self = shared_from_this();
  // A peer gets this long to prove who it is; one that never does frees its place.
  deadline_.expires_after(link_->config.handshake_timeout);
  deadline_.async_wait([self](const error_code& error) {
    if (!error && self->link_ != nullptr && !self->claimed_)
      self->refuse("no TLS handshake and Hello within the handshake timeout");
  });
  auto* tls = stream_->tls();
  if (tls == nullptr)
    return read_more();
  tls->async_handshake(
      asio::ssl::stream_base::server, [self, stream = stream_](const error_code& error) {
        if (self->link_ == nullptr)
          return;
        SSL* ssl = stream->tls()->native_handle();
        if (error)
          return self->refuse("TLS handshake failed: " + handshake_failure(error, ssl));
        std::string why_not;
        self->certified_ = peer_proxy_name(ssl, why_not);
        if (!self->certified_)
          return self->refuse(why_not);
        self->read_more();
      });
}

void Incoming::read_more() {
  auto self = shared_from_this();
  stream_->async_read_some(asio::buffer(buffer_),
                           [self, stream = stream_](const error_code& error, std::size_t count) {
                             if (self->link_ == nullptr)
                               return;
                             if (error) {
                               if (error != asio::error::eof && !self->claimed_)
                                 return self->refuse("closed before its Hello: " + error.message());
                               return self->drop();
                             }
                             self->on_bytes(count);
                           });
}

void Incoming::on_bytes(std::size_t count) {
  std::vector<wire::Frame> frames;
  try {
    frames = decoder_.feed(std::string_view(buffer_.data(), count));
  } catch (const wire::DecodeError& error) {
    return refuse(std::string("malformed frame: ") + error.what());
  }
  // The handler may close the proxy (or the link) while we deliver: keep what it needs alive
  // and stop as soon as this connection is detached.
  const std::shared_ptr<Local> local = local_;
  const auto self = shared_from_this();
  for (wire::Frame& frame : frames) {
    if (link_ == nullptr || !local->open)
      return;
    if (!claimed_) {
      if (frame.kind != wire::FrameKind::Hello)
        return refuse("its first frame is a " + std::string(kind_name(frame.kind)) +
                      ", not a Hello");
      if (frame.to != local->id)
        return refuse("its Hello from '" + frame.from + "' is for '" + frame.to + "', not '" +
                      local->id + "'");
      if (certified_ && *certified_ != frame.from)
        return refuse("its certificate names '" + *certified_ + "' but its Hello claims '" +
                      frame.from + "'");
      claimed_ = frame.from;
      deadline_.cancel();
      local->accepted[frame.from] = self;
      // The connection's own Hello: the layer above has its own, with its numbering.
      continue;
    } else if (frame.from != *claimed_ || frame.to != local->id) {
      return refuse("a " + std::string(kind_name(frame.kind)) + " frame from '" + frame.from +
                    "' to '" + frame.to + "' on the connection of '" + *claimed_ + "' to '" +
                    local->id + "'");
    }
    ++link_->counters.frames_received;
    local->on_frame(std::move(frame));
  }
  if (link_ != nullptr && local->open)
    read_more();
}

bool Incoming::send(std::string_view bytes) {
  if (link_ == nullptr || finishing_ || !claimed_ || !queue_.admit(bytes, link_->config))
    return false;
  write_more();
  return true;
}

void Incoming::write_more() {
  if (queue_.in_flight || link_ == nullptr)
    return;
  if (queue_.bytes.empty()) {
    if (finishing_)
      detach();
    return;
  }
  auto [taken, count] = queue_.take();
  const std::shared_ptr<std::string> batch = std::move(taken);
  const std::size_t frames = count;
  stream_->async_write(
      asio::buffer(*batch), [self = shared_from_this(), batch, frames, stream = stream_](
                                const error_code& error, std::size_t) {
        if (self->link_ == nullptr)
          return;
        self->queue_.in_flight = false;
        if (error) {
          // The peer went (its reads see it too): what was written may be lost, as on any
          // best-effort link.
          self->link_->log(LogLevel::Debug, self->local_->id,
                           "cannot write to '" + self->claimed_.value_or("?") +
                               "' on the connection " + "it opened: " + error.message());
          return self->drop();
        }
        self->link_->counters.frames_sent += frames;
        self->write_more();
      });
}

void Incoming::finish() {
  finishing_ = true;
  if (link_ == nullptr)
    return;
  if (!queue_.busy()) {
    detach();
    return;
  }
  link_->finishing_incoming.insert(shared_from_this());
  // Bounded: a peer that does not read within the handshake timeout loses the rest.
  deadline_.expires_after(link_->config.handshake_timeout);
  deadline_.async_wait([self = shared_from_this()](const error_code& error) {
    if (!error)
      self->detach();
  });
}

void Incoming::refuse(const std::string& why) {
  if (link_ == nullptr)
    return;
  ++link_->counters.connections_refused;
  // Who it is as far as we know: its Hello, else its certificate, else only its address.
  std::string who = peer_address_;
  if (claimed_)
    who = "'" + *claimed_ + "' at " + peer_address_;
  else if (certified_)
    who = "'" + *certified_ + "' (by its certificate) at " + peer_address_;
  link_->log(LogLevel::Warning, local_->id, "refused the connection from " + who + ": " + why);
  drop();
}

void Incoming::drop() {
  if (link_ == nullptr)
    return;
  Impl* link = link_;
  detach();
  link->forget(shared_from_this(), *local_);
}

void Incoming::detach() {
  if (link_ != nullptr) {
    link_->finishing_incoming.erase(shared_from_this());
    if (claimed_) {
      const auto it = local_->accepted.find(*claimed_);
      if (it != local_->accepted.end() && it->second.lock().get() == this)
        local_->accepted.erase(it);
    }
  }
  link_ = nullptr;
  deadline_.cancel();
  queue_.clear();
  stream_->close();
}

}  // namespace rapteam::net::tcp_detail
