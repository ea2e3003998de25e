// The receiving half of the protocol (interfaces/wire-format.md, "Reliability"): incarnations,
// the base of a link's numbering, delivery in order once, acknowledgements.
#include <fmt/format.h>

#include <rapteam/wire/codec.hpp>

#include "link_state.hpp"

namespace rapteam::net {

void ReliableTransport::on_frame(const RapId& local_id, Frame frame) {
  auto lit = locals_.find(local_id);
  if (lit == locals_.end()) {
    return;  // closed meanwhile
  }
  Local& local = *lit->second;
  if (frame.to != local_id || frame.from == local_id || frame.from.empty()) {
    ++counters_.refused;
    log(LogLevel::Warning, local_id,
        fmt::format("dropped a {} frame from \"{}\" to \"{}\": not a frame for {} from a peer",
                    wire::to_string(frame.kind), frame.from, frame.to, local_id));
    return;
  }
  const RapId peer_id = frame.from;
  Peer& peer = peer_of(local, local_id, peer_id);
  bool drop = false;
  hear(local_id, peer_id, peer, frame.incarnation, drop);
  if (drop) {
    return;
  }
  apply_ack(peer, frame.ack);
  if (peer.hello_due && peer.hello_sent && frame.ack > 0 && frame.ack < peer.next_seq) {
    // It acknowledges this run's messages: it knows where the numbering stands already.
    peer.hello_due = false;
  }
  if (local.store != nullptr && peer.base() > 1) {
    local.store->acknowledged(peer_id, peer.base() - 1);
  }
  switch (frame.kind) {
    case FrameKind::Hello:
    case FrameKind::Heartbeat:
      establish(peer, frame.seq);
      deliver_ready(local, local_id, peer_id, peer);
      break;
    case FrameKind::Data: {
      std::uint64_t seq = frame.seq;
      peer.ack_due = true;
      // Before delivery: the handler may detach this proxy, and `peer` with it.
      schedule_ack(local_id, peer_id, peer);
      if (peer.established && seq < peer.expected) {
        ++counters_.duplicates;  // its ack was lost: acknowledge again
      } else if (peer.held.contains(seq)) {
        ++counters_.duplicates;
      } else if (peer.established && seq - peer.expected >= params_.receive_window) {
        ++counters_.beyond_window;
      } else if (!peer.established && peer.held.size() >= params_.receive_window) {
        ++counters_.beyond_window;
      } else if (peer.established && seq == peer.expected && peer.held.empty()) {
        // The common case, in order with nothing waiting: delivered without being held.
        ++peer.expected;
        deliver(local, std::move(*frame.message));
      } else {
        if (!peer.established || seq != peer.expected) {
          ++counters_.held;
        }
        peer.held.emplace(seq, std::move(frame));
        deliver_ready(local, local_id, peer_id, peer);
      }
      break;
    }
    case FrameKind::Ack:
      break;
    case FrameKind::Bye:
      // Leaving on purpose is not a failure: it is not watched until heard from again.
      peer.departed = true;
      log(LogLevel::Info, local_id, fmt::format("{} said bye", peer_id));
      break;
  }
}

void ReliableTransport::hear(const RapId& local_id, const RapId& peer_id, Peer& peer,
                             std::uint64_t incarnation, bool& drop) {
  if (peer.heard && incarnation < peer.incarnation) {
    ++counters_.refused;
    drop = true;
    log(LogLevel::Debug, local_id,
        fmt::format("dropped a late frame of {}'s previous run {} (it runs as {} now)", peer_id,
                    incarnation, peer.incarnation));
    return;
  }
  bool restarted = peer.heard && incarnation > peer.incarnation;
  bool first = !peer.heard;
  peer.heard = true;
  peer.last_heard = executor_.now();
  peer.departed = false;
  if (restarted) {
    // Its state is gone: what it was told is forgotten on its side, so its numbering starts
    // afresh here, and the proxy hears that it failed and came back.
    log(LogLevel::Warning, local_id,
        fmt::format("{} restarted (run {} after {}): its state is lost", peer_id, incarnation,
                    peer.incarnation));
    peer.incarnation = incarnation;
    peer.established = false;
    peer.expected = 1;
    peer.held.clear();
    if (!peer.failed) {
      report(local_id, peer_id, peer, PeerStatus::Failed);
    }
    report(local_id, peer_id, peer, PeerStatus::Back);
  } else {
    peer.incarnation = incarnation;
    if (peer.failed) {
      report(local_id, peer_id, peer, PeerStatus::Back);
    }
  }
  if (first || restarted) {
    // A new run of the peer learns where this side's numbering stands: from a Hello that waits
    // for the acknowledgement of what it sent (the ack timer, or the next frame to it, sends it).
    peer.hello_due = true;
    schedule_ack(local_id, peer_id, peer);
  }
}

void ReliableTransport::establish(Peer& peer, std::uint64_t base) {
  base = std::max<std::uint64_t>(base, 1);
  if (!peer.established) {
    peer.established = true;
    peer.expected = base;
  } else if (base > peer.expected) {
    // Frames below the base were acknowledged to the peer by an earlier run of this side's
    // state; none of them will come again.
    peer.expected = base;
  } else {
    return;
  }
  while (!peer.held.empty() && peer.held.begin()->first < peer.expected) {
    peer.held.erase(peer.held.begin());
  }
}

void ReliableTransport::deliver_ready(Local& local, const RapId& local_id, const RapId& peer_id,
                                      Peer& peer) {
  if (!peer.established) {
    return;
  }
  // The handler may detach this proxy (and so destroy `local` and `peer`): look them up again
  // after each delivery.
  while (true) {
    auto lit = locals_.find(local_id);
    if (lit == locals_.end() || lit->second.get() != &local) {
      return;
    }
    auto pit = local.peers.find(peer_id);
    if (pit == local.peers.end() || &pit->second != &peer) {
      return;
    }
    if (peer.held.empty() || peer.held.begin()->first != peer.expected) {
      return;
    }
    Frame frame = std::move(peer.held.begin()->second);
    peer.held.erase(peer.held.begin());
    ++peer.expected;
    deliver(local, std::move(*frame.message));
  }
}

void ReliableTransport::deliver(Local& local, Message message) {
  ++counters_.messages.delivered[static_cast<std::size_t>(message.type())];
  if (local.store != nullptr) {
    note_delivery(local, message);
  }
  if (local.handler) {
    local.handler(std::move(message));
  }
}

void ReliableTransport::schedule_ack(const RapId& local_id, const RapId& peer_id, Peer& peer) {
  if (peer.ack_timer != 0) {
    return;
  }
  peer.ack_timer = executor_.schedule_after(params_.ack_delay, [this, local_id, peer_id] {
    auto lit = locals_.find(local_id);
    if (lit == locals_.end()) {
      return;
    }
    auto pit = lit->second->peers.find(peer_id);
    if (pit == lit->second->peers.end()) {
      return;
    }
    Peer& p = pit->second;
    p.ack_timer = 0;
    if (p.hello_due) {  // carries the acknowledgement too
      send_control(local_id, peer_id, p, FrameKind::Hello);
    } else if (p.ack_due) {  // nothing carried it meanwhile
      send_control(local_id, peer_id, p, FrameKind::Ack);
    }
  });
}

}  // namespace rapteam::net
