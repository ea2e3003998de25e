// Heartbeats and failure detection (interfaces/wire-format.md, "Liveness"): a peer not heard for
// failure_time is reported Failed; heard again, Back. A link that knows liveness itself (MQTT's
// last will) reports through on_link_peer instead, with detection here turned off.
#include <fmt/format.h>

#include "link_state.hpp"

namespace rapteam::net {

void ReliableTransport::heartbeat(const RapId& local_id) {
  auto lit = locals_.find(local_id);
  if (lit == locals_.end()) {
    return;
  }
  Local& local = *lit->second;
  const TimePoint now = executor_.now();
  for (auto& [peer_id, peer] : local.peers) {
    // A peer sent anything within the interval has had its sign of life.
    if (!peer.departed && peer.last_sent <= now - params_.heartbeat_interval) {
      send_control(local_id, peer_id, peer, FrameKind::Heartbeat);
    }
  }
  local.heartbeat_timer = executor_.schedule_after(params_.heartbeat_interval,
                                                   [this, local_id] { heartbeat(local_id); });
}

void ReliableTransport::check_silence(const RapId& local_id, const RapId& peer_id) {
  auto lit = locals_.find(local_id);
  if (lit == locals_.end()) {
    return;
  }
  auto pit = lit->second->peers.find(peer_id);
  if (pit == lit->second->peers.end()) {
    return;
  }
  Peer& peer = pit->second;
  TimePoint due = peer.last_heard + params_.failure_time;
  if (executor_.now() >= due && !peer.failed && !peer.departed) {
    log(LogLevel::Warning, local_id,
        fmt::format("{} not heard for {}: believed failed", peer_id,
                    format_duration(executor_.now() - peer.last_heard)));
    report(local_id, peer_id, peer, PeerStatus::Failed);
  }
  // Checked again when the peer could next be silent for failure_time (a timer per peer, moved
  // only when it fires, rather than on every frame heard).
  TimePoint next = std::max(due, executor_.now() + params_.heartbeat_interval);
  peer.silence_timer =
      executor_.schedule_at(next, [this, local_id, peer_id] { check_silence(local_id, peer_id); });
}

void ReliableTransport::on_link_peer(const RapId& local_id, const RapId& peer_id,
                                     PeerStatus status) {
  auto lit = locals_.find(local_id);
  if (lit == locals_.end()) {
    return;
  }
  Peer& peer = peer_of(*lit->second, local_id, peer_id);
  if ((status == PeerStatus::Failed) != peer.failed) {
    report(local_id, peer_id, peer, status);
  }
}

void ReliableTransport::report(const RapId& local_id, const RapId& peer_id, Peer& peer,
                               PeerStatus status) {
  peer.failed = status == PeerStatus::Failed;
  if (status == PeerStatus::Back) {
    log(LogLevel::Info, local_id, fmt::format("{} is back", peer_id));
  }
  auto it = peer_handlers_.find(local_id);
  if (it != peer_handlers_.end() && it->second) {
    PeerHandler handler = it->second;  // the handler may replace itself
    handler(peer_id, status);
  }
}

}  // namespace rapteam::net
