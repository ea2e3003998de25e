// A ReliableTransport's delivery state kept in a DeliveryStore (delivery_store.hpp,
// docs/journal.md, "The transport's delivery state"): restored at attach, new Data frames held
// until the store has them, deliveries told to the store before the proxy's handler runs.
#include <fmt/format.h>

#include "link_state.hpp"

namespace rapteam::net {

void ReliableTransport::keep_delivery_state(const RapId& proxy, DeliveryStore& store) {
  stores_[proxy] = &store;
}

void ReliableTransport::restore(Local& local, const RapId& local_id) {
  DeliveryState state = local.store->open(params_.incarnation);
  for (DeliveryState::Link& link : state.links) {
    if (link.peer.empty() || link.peer == local_id) {
      continue;
    }
    Peer& peer = peer_of(local, local_id, link.peer);
    if (link.incarnation != 0) {
      // What this peer's run sent was delivered up to `expected`: frames below it that come again
      // (sent before the acknowledgement got out) are duplicates.
      peer.heard = true;
      peer.incarnation = link.incarnation;
      peer.established = true;
      peer.expected = std::max<std::uint64_t>(link.expected, 1);
    }
    peer.failed = link.failed;
    peer.next_seq = std::max<std::uint64_t>(link.next_seq, 1);
    const std::uint64_t base =
        peer.next_seq - std::min<std::uint64_t>(link.unacked.size(), peer.next_seq - 1);
    bool contiguous = base + link.unacked.size() == peer.next_seq;
    for (std::size_t i = 0; contiguous && i < link.unacked.size(); ++i) {
      contiguous = link.unacked[i].first == base + i;
    }
    if (!contiguous) {
      log(LogLevel::Error, local_id,
          fmt::format("the delivery state kept for the link to {} is not contiguous: its {} "
                      "unacknowledged message(s) are not sent again",
                      link.peer, link.unacked.size()));
      continue;
    }
    if (link.unacked.empty()) {
      continue;
    }
    for (auto& [seq, message] : link.unacked) {
      // Sent again below, so no round-trip sample (Karn's rule).
      peer.unacked.push_back(Peer::Pending{Frame{FrameKind::Data, local_id, link.peer,
                                                 params_.incarnation, seq, 0, std::move(message)},
                                           peer.rto, executor_.now(), true});
    }
    // Sent again at once: the crash may have come before they ever left.
    send_control(local_id, link.peer, peer, FrameKind::Hello);
    for (Peer::Pending& pending : peer.unacked) {
      ++counters_.retransmissions;
      transmit(peer, pending.frame);
    }
    arm_retry(local_id, link.peer, peer, peer.due(peer.unacked.front()));
  }
}

void ReliableTransport::hold(Local& local, const RapId& local_id, const RapId& peer_id,
                             Peer& peer) {
  const Peer::Pending& pending = peer.unacked.back();
  local.store->sending(peer_id, pending.frame.seq, *pending.frame.message);
  if (local.held_out.empty()) {
    // After the task that sent it: a proxy's input sends all its messages, then the journal
    // commits them in one transaction, then they leave.
    executor_.post([this, local_id] { release(local_id); });
  }
  local.held_out.emplace_back(peer_id, pending.frame.seq);
}

void ReliableTransport::release(const RapId& local_id) {
  auto lit = locals_.find(local_id);
  if (lit == locals_.end()) {
    return;  // detached meanwhile: what it held is given up, as on detach
  }
  Local& local = *lit->second;
  local.store->flush();
  std::vector<std::pair<RapId, std::uint64_t>> held = std::move(local.held_out);
  local.held_out.clear();
  for (const auto& [peer_id, seq] : held) {
    auto pit = local.peers.find(peer_id);
    if (pit == local.peers.end()) {
      continue;
    }
    Peer& peer = pit->second;
    if (seq < peer.base() || seq >= peer.next_seq) {
      continue;  // acknowledged meanwhile
    }
    transmit(peer, peer.unacked[seq - peer.base()].frame);
  }
}

void ReliableTransport::note_delivery(Local& local, const Message& message) {
  auto pit = local.peers.find(message.from);
  if (pit != local.peers.end()) {
    local.store->delivering(message.from, pit->second.incarnation, pit->second.expected - 1);
  }
}

}  // namespace rapteam::net
