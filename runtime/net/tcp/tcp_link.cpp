// TcpLink: the proxies opened here, their listeners, and the connection each pair that talks
// uses: the one `from` dialled to `to`, else the one `to` dialled and `from` accepted. Connection
// details are in outgoing.cpp and incoming.cpp.
#include <stdexcept>

#include <rapteam/net/tcp_link.hpp>

#include "link_impl.hpp"
#include "tls_context.hpp"

namespace rapteam::net {

using namespace tcp_detail;

namespace tcp_detail {

Impl::Impl(asio::io_context& io_, TcpLinkConfig config_) : io(io_), config(std::move(config_)) {}

void Impl::accept(const std::shared_ptr<Local>& local) {
  local->acceptor.async_accept([this, local](const error_code& error, tcp::socket socket) {
    if (!local->open)
      return;  // closed: `this` may be gone, the acceptor is
    if (error) {
      // The connection that failed waits in the backlog still: accepting again at once would
      // fail again at once (out of descriptors, say) and spin. Pause, log the run once.
      ++counters.accepts_failed;
      if (local->accepts_failing++ == 0) {
        log(LogLevel::Warning, local->id,
            "accepting a connection failed: " + error.message() + "; trying again every " +
                std::to_string(config.accept_retry.count()) + " ms until it works");
      }
      local->accept_pause.expires_after(config.accept_retry);
      local->accept_pause.async_wait([this, local](const error_code& cancelled) {
        if (local->open && !cancelled)
          accept(local);
      });
      return;
    }
    if (local->accepts_failing > 0) {
      log(LogLevel::Info, local->id,
          "accepting connections again after " + std::to_string(local->accepts_failing) +
              " failed attempts");
      local->accepts_failing = 0;
    }
    if (local->incoming.size() >= config.max_incoming) {
      ++counters.connections_refused;
      log(LogLevel::Warning, local->id,
          "refused a connection: " + std::to_string(config.max_incoming) +
              " incoming connections are open already");
      error_code ignored;
      socket.close(ignored);
    } else {
      auto connection = std::make_shared<Incoming>(*this, local, std::move(socket));
      local->incoming.insert(connection);
      connection->start();
    }
    accept(local);
  });
}

std::optional<Endpoint> Impl::endpoint_of(const RapId& peer) const {
  if (const auto it = config.peers.find(peer); it != config.peers.end())
    return it->second;
  if (const auto it = locals.find(peer); it != locals.end())
    return it->second->bound;
  return std::nullopt;
}

}  // namespace tcp_detail

TcpLink::TcpLink(boost::asio::io_context& io, TcpLinkConfig config)
    : impl_(std::make_unique<Impl>(io, std::move(config))) {
  if (impl_->config.security == TcpLinkConfig::Security::MutualTls && !impl_->config.tls)
    throw std::invalid_argument("a TCP link with mutual TLS needs the team's keys (TlsConfig)");
  if (impl_->config.security == TcpLinkConfig::Security::PlainForLoopbackBenchmarks) {
    impl_->log(LogLevel::Warning, "",
               "TCP link without TLS: anyone who can reach its ports can read and forge frames "
               "(for loopback benchmarks and tests only)");
  }
}

TcpLink::~TcpLink() {
  for (auto& [id, local] : impl_->locals) {
    (void)id;
    local->open = false;
    error_code ignored;
    local->acceptor.close(ignored);
    local->accept_pause.cancel();
    for (const auto& connection : local->incoming)
      connection->detach();
    // An Incoming holds its Local: the set must go, or the two keep each other alive.
    local->incoming.clear();
    local->accepted.clear();
  }
  // detach() erases from `finishing_incoming`: iterate a copy.
  const auto finishing_incoming = impl_->finishing_incoming;
  for (const auto& connection : finishing_incoming)
    connection->detach();
  for (auto& [pair, connection] : impl_->outgoing)
    connection->detach();
  // detach() erases from `finishing`: iterate a copy.
  const auto finishing = impl_->finishing;
  for (const auto& connection : finishing)
    connection->detach();
}

void TcpLink::open(const RapId& local, FrameHandler on_frame, PeerHandler /*on_peer*/) {
  Impl& impl = *impl_;
  if (impl.locals.count(local) != 0)
    throw std::runtime_error("proxy '" + local + "' is open on this TCP link already");
  auto entry = std::make_shared<Local>(impl.io, local, std::move(on_frame));
  if (impl.config.tls && impl.config.security == TcpLinkConfig::Security::MutualTls)
    entry->tls = make_tls_context(*impl.config.tls, local);
  Endpoint want;
  if (const auto it = impl.config.listen.find(local); it != impl.config.listen.end())
    want = it->second;
  error_code error;
  const auto address = asio::ip::make_address(want.host, error);
  if (error) {
    throw std::runtime_error("proxy '" + local + "' cannot listen on " + want.str() +
                             ": not an IP address");
  }
  const tcp::endpoint endpoint(address, want.port);
  const auto check = [&](const char* what) {
    if (error) {
      throw std::runtime_error("proxy '" + local + "' cannot listen on " + want.str() + ": " +
                               what + ": " + error.message());
    }
  };
  entry->acceptor.open(endpoint.protocol(), error);
  check("open");
  entry->acceptor.set_option(tcp::acceptor::reuse_address(true), error);
  check("reuse address");
  entry->acceptor.bind(endpoint, error);
  check("bind");
  entry->acceptor.listen(asio::socket_base::max_listen_connections, error);
  check("listen");
  const auto bound = entry->acceptor.local_endpoint(error);
  check("local endpoint");
  entry->bound = Endpoint{bound.address().to_string(), bound.port()};
  impl.locals.emplace(local, entry);
  impl.accept(entry);
}

void TcpLink::close(const RapId& local) {
  Impl& impl = *impl_;
  const auto it = impl.locals.find(local);
  if (it == impl.locals.end())
    return;
  const std::shared_ptr<Local> entry = it->second;
  impl.locals.erase(it);
  entry->open = false;
  error_code ignored;
  entry->acceptor.close(ignored);
  entry->accept_pause.cancel();
  // What the proxy sent last (a Bye) on the connections peers opened to it still goes out too.
  for (const auto& connection : entry->incoming)
    connection->finish();
  entry->incoming.clear();
  entry->accepted.clear();
  for (auto out = impl.outgoing.begin(); out != impl.outgoing.end();) {
    if (out->first.first == local) {
      // What the proxy sent last (a Bye) still goes out, within the handshake timeout.
      auto connection = out->second;
      impl.finishing.insert(connection);
      out = impl.outgoing.erase(out);
      connection->finish();
    } else {
      ++out;
    }
  }
}

void TcpLink::send(const wire::Frame& frame) {
  Impl& impl = *impl_;
  const auto local = impl.locals.find(frame.from);
  if (local == impl.locals.end()) {
    ++impl.counters.frames_dropped;
    if (impl.warned.insert("from " + frame.from).second)
      impl.log(LogLevel::Error, frame.from,
               "dropped a frame from '" + frame.from + "': not open on this TCP link");
    return;
  }
  const std::pair<RapId, RapId> key{frame.from, frame.to};
  auto it = impl.outgoing.find(key);
  std::shared_ptr<Incoming> accepted;
  if (it == impl.outgoing.end()) {
    // The peer dialled this proxy: its connection carries the answer (FIFO: the proxy keeps
    // using it until it breaks, as it would its own).
    auto& by_peer = local->second->accepted;
    if (const auto in = by_peer.find(frame.to); in != by_peer.end())
      accepted = in->second.lock();
  }
  if (it == impl.outgoing.end() && !accepted) {
    const auto where = impl.endpoint_of(frame.to);
    if (!where) {
      ++impl.counters.frames_dropped;
      if (impl.warned.insert("to " + frame.to).second)
        impl.log(LogLevel::Warning, frame.from,
                 "dropped frames for '" + frame.to + "': no endpoint is known for it");
      return;
    }
    auto connection =
        std::make_shared<Outgoing>(impl, frame.from, frame.to, *where, local->second->tls.get());
    it = impl.outgoing.emplace(key, std::move(connection)).first;
  }
  std::string bytes;
  try {
    bytes = wire::encode_for_stream(frame, impl.config.limits);
  } catch (const wire::DecodeError& error) {
    ++impl.counters.frames_dropped;
    impl.log(LogLevel::Warning, frame.from,
             "dropped a frame for '" + frame.to + "': " + error.what());
    return;
  }
  if (accepted ? !accepted->send(bytes) : !it->second->send(bytes, frame.incarnation)) {
    ++impl.counters.frames_dropped;
    if (impl.warned.insert("full " + frame.from + " " + frame.to).second)
      impl.log(LogLevel::Warning, frame.from,
               "dropping frames for '" + frame.to + "': its queue is full (" +
                   std::to_string(impl.config.max_queued_frames) + " frames or " +
                   std::to_string(impl.config.max_queued_bytes) + " bytes)");
  }
}

void TcpLink::set_peer(const RapId& peer, Endpoint where) {
  impl_->config.peers[peer] = std::move(where);
}

std::optional<Endpoint> TcpLink::local_endpoint(const RapId& local) const {
  const auto it = impl_->locals.find(local);
  if (it == impl_->locals.end())
    return std::nullopt;
  return it->second->bound;
}

bool TcpLink::busy(const RapId& from, const RapId& to) const {
  auto it = impl_->outgoing.find(std::pair<RapId, RapId>{from, to});
  if (it != impl_->outgoing.end())
    return it->second->busy();
  const auto local = impl_->locals.find(from);
  if (local == impl_->locals.end())
    return false;
  const auto in = local->second->accepted.find(to);
  if (in == local->second->accepted.end())
    return false;
  const auto connection = in->second.lock();
  return connection && connection->busy();
}

const TcpLink::Counters& TcpLink::counters() const {
  return impl_->counters;
}

}  // namespace rapteam::net
