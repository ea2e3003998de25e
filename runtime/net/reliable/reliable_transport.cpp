// The reliability protocol of interfaces/wire-format.md ("Reliability"), over any Link.
#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include <rapteam/net/reliable_transport.hpp>
#include <rapteam/wire/codec.hpp>

#include "link_state.hpp"

namespace rapteam::net {

using wire::Frame;
using wire::FrameKind;

ReliableTransport::ReliableTransport(Executor& executor, Link& link, LogSink& log,
                                     ReliableParams params)
    : executor_(executor), link_(link), log_(log), params_(params) {}

ReliableTransport::~ReliableTransport() {
  for (auto& [id, local] : locals_) {
    executor_.cancel(local->heartbeat_timer);
    for (auto& [peer_id, peer] : local->peers) {
      executor_.cancel(peer.ack_timer);
      executor_.cancel(peer.silence_timer);
      executor_.cancel(peer.retry_timer);
    }
    link_.close(id);
  }
}

void ReliableTransport::log(LogLevel level, const RapId& proxy, const std::string& text) {
  log_.write(level, proxy, text);
}

void ReliableTransport::attach(const RapId& proxy, Handler handler) {
  auto& local = locals_[proxy];
  if (local) {
    local->handler = std::move(handler);
    return;
  }
  local = std::make_unique<Local>();
  local->handler = std::move(handler);
  if (auto store = stores_.find(proxy); store != stores_.end()) {
    local->store = store->second;
  }
  link_.open(
      proxy, [this, proxy](Frame frame) { on_frame(proxy, std::move(frame)); },
      [this, proxy](const RapId& peer, PeerStatus status) { on_link_peer(proxy, peer, status); });
  if (local->store != nullptr) {
    restore(*local, proxy);
  }
  if (params_.detect_failures) {
    local->heartbeat_timer =
        executor_.schedule_after(params_.heartbeat_interval, [this, proxy] { heartbeat(proxy); });
  }
}

void ReliableTransport::detach(const RapId& proxy) {
  auto it = locals_.find(proxy);
  if (it == locals_.end()) {
    return;
  }
  Local& local = *it->second;
  executor_.cancel(local.heartbeat_timer);
  for (auto& [peer_id, peer] : local.peers) {
    send_control(proxy, peer_id, peer, FrameKind::Bye);
    executor_.cancel(peer.ack_timer);
    executor_.cancel(peer.silence_timer);
    executor_.cancel(peer.retry_timer);
  }
  link_.close(proxy);
  locals_.erase(it);
  stores_.erase(proxy);
}

void ReliableTransport::on_peer_status(const RapId& proxy, PeerHandler handler) {
  peer_handlers_[proxy] = std::move(handler);
}

ReliableTransport::Peer& ReliableTransport::peer_of(Local& local, const RapId& local_id,
                                                    const RapId& peer_id) {
  auto [it, inserted] = local.peers.try_emplace(peer_id);
  Peer& peer = it->second;
  if (inserted) {
    peer.rto = params_.retry_initial;
    peer.store = local.store;
    peer.last_heard = executor_.now();  // silence is counted from first contact
    if (params_.detect_failures) {
      peer.silence_timer = executor_.schedule_after(
          params_.failure_time, [this, local_id, peer_id] { check_silence(local_id, peer_id); });
    }
  }
  return peer;
}

void ReliableTransport::watch(const RapId& proxy, const RapId& peer_id) {
  auto it = locals_.find(proxy);
  if (it == locals_.end() || peer_id == proxy) {
    return;
  }
  Peer& peer = peer_of(*it->second, proxy, peer_id);
  if (!peer.hello_sent) {
    send_control(proxy, peer_id, peer, FrameKind::Hello);
  }
}

std::size_t ReliableTransport::awaiting_acknowledgement() const {
  std::size_t n = 0;
  for (const auto& [local_id, local] : locals_) {
    for (const auto& [peer_id, peer] : local->peers) {
      if (!peer.failed) {
        n += peer.unacked.size();
      }
    }
  }
  return n;
}

void ReliableTransport::send(Message message) {
  auto type = static_cast<std::size_t>(message.type());
  auto it = locals_.find(message.from);
  if (it == locals_.end()) {
    ++counters_.messages.lost[type];
    log(LogLevel::Warning, message.from,
        fmt::format("dropped a {} to {}: {} is not attached to this transport",
                    to_string(message.type()), message.to, message.from));
    return;
  }
  ++counters_.messages.sent[type];
  const RapId& local_id = it->first;
  RapId peer_id = message.to;
  Peer& peer = peer_of(*it->second, local_id, peer_id);
  if (peer.unacked.size() >= params_.send_window) {
    ++counters_.messages.lost[type];
    log(LogLevel::Error, local_id,
        fmt::format("dropped a {} to {}: {} messages already wait for its acknowledgement",
                    to_string(message.type()), peer_id, peer.unacked.size()));
    return;
  }
  if (!peer.hello_sent || peer.hello_due) {
    send_control(local_id, peer_id, peer, FrameKind::Hello);
  }
  std::uint64_t seq = peer.next_seq++;
  Peer::Pending& pending = peer.unacked.emplace_back(Peer::Pending{
      Frame{FrameKind::Data, local_id, peer_id, params_.incarnation, seq, 0, std::move(message)},
      peer.rto, executor_.now()});
  if (peer.retry_timer == 0) {
    arm_retry(local_id, peer_id, peer, peer.due(pending));
  }
  ++counters_.data_frames;
  if (it->second->store != nullptr) {
    hold(*it->second, local_id, peer_id, peer);  // transmitted once the store has it
    return;
  }
  transmit(peer, pending.frame);
}

void ReliableTransport::transmit(Peer& peer, Frame& frame) {
  if (peer.store != nullptr) {
    peer.store->flush();  // write-ahead: no frame acknowledges or carries what is not durable
  }
  frame.ack = peer.ack();  // piggybacked: the peer needs no separate Ack
  peer.ack_due = false;
  peer.last_sent = executor_.now();
  link_.send(frame);
}

void ReliableTransport::send_control(const RapId& local_id, const RapId& peer_id, Peer& peer,
                                     FrameKind kind) {
  Frame frame{kind, local_id, peer_id, params_.incarnation, 0, 0, std::nullopt};
  if (kind == FrameKind::Hello || kind == FrameKind::Heartbeat) {
    frame.seq = peer.base();
  }
  if (kind == FrameKind::Hello) {
    peer.hello_sent = true;
    peer.hello_due = false;
    peer.last_hello = executor_.now();
    ++counters_.hellos;
  } else if (kind == FrameKind::Heartbeat) {
    ++counters_.heartbeats;
  } else if (kind == FrameKind::Ack) {
    ++counters_.acks;
  }
  transmit(peer, frame);
}

void ReliableTransport::arm_retry(const RapId& local_id, const RapId& peer_id, Peer& peer,
                                  TimePoint at) {
  peer.retry_timer =
      executor_.schedule_at(at, [this, local_id, peer_id] { retry(local_id, peer_id); });
}

void ReliableTransport::retry(const RapId& local_id, const RapId& peer_id) {
  auto lit = locals_.find(local_id);
  if (lit == locals_.end()) {
    return;
  }
  auto pit = lit->second->peers.find(peer_id);
  if (pit == lit->second->peers.end()) {
    return;
  }
  Peer& peer = pit->second;
  peer.retry_timer = 0;
  const TimePoint now = executor_.now();
  bool hello_checked = false;
  TimePoint next = TimePoint::max();
  // Every message whose own deadline has come is sent again, each on its own back-off, as if it
  // had a timer of its own; the timer then waits for the earliest deadline left. At most
  // kRetransmitBurst go per turn and the rest a millisecond later, once what arrived meanwhile
  // was read: a window of thousands sent again at once would keep the acknowledgements that make
  // most of it unnecessary waiting behind it.
  constexpr int kRetransmitBurst = 64;
  int sent_again = 0;
  // While the link still holds frames of this peer unwritten, a copy would queue behind its first
  // one: a frame is sent again then only once retry_max has passed since its last transmission
  // (in case that copy was lost with a broken connection while newer frames kept the link busy),
  // and the others are looked at again after retry_initial.
  const bool link_busy = link_.busy(local_id, peer_id);
  for (Peer::Pending& pending : peer.unacked) {
    if (peer.due(pending) <= now && sent_again == kRetransmitBurst) {
      next = std::min(next, now + std::chrono::milliseconds(1));
      break;
    }
    if (peer.due(pending) <= now && link_busy && now - pending.sent < params_.retry_max) {
      next = std::min(next, now + params_.retry_initial);
      continue;
    }
    if (peer.due(pending) <= now) {
      ++sent_again;
      // A peer that restarted knows nothing of this link: a Hello (at most one per
      // retry_initial) tells it where the numbering stands, so that it can deliver the frames
      // sent again.
      if (!hello_checked) {
        hello_checked = true;
        if (now - peer.last_hello >= params_.retry_initial) {
          send_control(local_id, peer_id, peer, FrameKind::Hello);
        }
      }
      pending.backoff = backed_off(pending.backoff);
      pending.sent = now;
      pending.sent_again = true;
      ++counters_.retransmissions;
      transmit(peer, pending.frame);
    }
    next = std::min(next, peer.due(pending));
  }
  if (sent_again > 0) {
    peer.rto = backed_off(peer.rto);  // RFC 6298 5.5
  }
  if (!peer.unacked.empty()) {
    arm_retry(local_id, peer_id, peer, next);
  }
}

Duration ReliableTransport::backed_off(Duration wait) const {
  return std::min(params_.retry_max,
                  Duration(static_cast<Duration::rep>(static_cast<double>(wait.count()) *
                                                      params_.retry_factor)));
}

void ReliableTransport::sample_round_trip(Peer& peer, Duration sample) {
  // RFC 6298 2.2 and 2.3, with alpha 1/8 and beta 1/4; a clock granularity of 1 ms.
  if (!peer.measured) {
    peer.measured = true;
    peer.srtt = sample;
    peer.rttvar = sample / 2;
  } else {
    const Duration error = peer.srtt > sample ? peer.srtt - sample : sample - peer.srtt;
    peer.rttvar = (peer.rttvar * 3 + error) / 4;
    peer.srtt = (peer.srtt * 7 + sample) / 8;
  }
  const Duration wait =
      peer.srtt + std::max<Duration>(std::chrono::milliseconds(1), peer.rttvar * 4);
  peer.rto = std::clamp(wait, params_.retry_initial, params_.retry_max);
}

void ReliableTransport::apply_ack(Peer& peer, std::uint64_t ack) {
  if (ack >= peer.next_seq) {
    return;  // acknowledges what this run never sent: a late frame about a previous run
  }
  const std::uint64_t base = peer.base();
  if (ack < base) {
    return;
  }
  const std::uint64_t acknowledged = ack - base + 1;
  const auto end = peer.unacked.begin() + static_cast<std::ptrdiff_t>(acknowledged);
  // One sample per acknowledgement, from the newest frame it covers if that was sent only once.
  const Peer::Pending& newest = *(end - 1);
  if (!newest.sent_again) {
    sample_round_trip(peer, executor_.now() - newest.sent);
  }
  peer.unacked.erase(peer.unacked.begin(), end);
  peer.progress_at = executor_.now();
  if (peer.unacked.empty() && peer.retry_timer != 0) {
    executor_.cancel(peer.retry_timer);
    peer.retry_timer = 0;
  }
}

}  // namespace rapteam::net
