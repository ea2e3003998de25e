#include <numeric>

#include <fmt/format.h>

#include <rapteam/comm/in_process_transport.hpp>

namespace rapteam::comm {

std::uint64_t MessageCounters::total_sent() const {
  return std::accumulate(sent.begin(), sent.end(), std::uint64_t{0});
}

std::string TraceEntry::str() const {
  return fmt::format("{:.6f}s {} -> {} {} {}{}", to_seconds(at), from, to, to_string(type), subject,
                     lost ? " (lost)" : "");
}

std::string message_subject(const Message& message) {
  struct Visitor {
    std::string operator()(const msg::PlanEstablished& m) const { return m.plan.id; }
    std::string operator()(const msg::PlanEnded& m) const {
      return fmt::format("{} {}", m.plan, to_string(m.how));
    }
    std::string operator()(const msg::AllocationPass& m) const {
      return fmt::format("{}/{} level {}", m.plan.id, m.label, m.level);
    }
    std::string operator()(const msg::RoleAccepted& m) const {
      return fmt::format("{}/{} by {}", m.plan, m.label, m.holder);
    }
    std::string operator()(const msg::RoleReleased& m) const {
      return fmt::format("{}/{} by {}", m.plan, m.label, m.holder);
    }
    std::string operator()(const msg::RoleAssigned& m) const {
      return fmt::format("{}/{}", m.plan.id, m.label);
    }
    std::string operator()(const msg::AssignmentRefused& m) const {
      return fmt::format("{}/{}", m.plan, m.label);
    }
    std::string operator()(const msg::CapabilityInfo& m) const { return m.report.rap; }
    std::string operator()(const msg::RoleProgress& m) const {
      return fmt::format("{}/{}", m.plan, m.label);
    }
    std::string operator()(const msg::PlanDecision& m) const { return m.plan; }
  };
  return std::visit(Visitor{}, message.body);
}

InProcessTransport::InProcessTransport(Executor& executor, std::uint64_t seed,
                                       LinkConfig default_link)
    : executor_(executor), default_link_(default_link), rng_state_(seed) {}

namespace {

std::string link_key(const RapId& from, const RapId& to) {
  std::string key;
  key.reserve(from.size() + to.size() + 1);
  key.append(from).push_back('\x1f');
  key.append(to);
  return key;
}

}  // namespace

void InProcessTransport::set_link(const RapId& from, const RapId& to, LinkConfig config) {
  auto [it, inserted] = links_.try_emplace(link_key(from, to));
  if (inserted) {
    // Messages already on their way took the default latency: none sent later may overtake them.
    it->second.last_delivery = executor_.now() + default_link_.latency;
  }
  it->second.config = config;
}

void InProcessTransport::partition(std::set<RapId> side) {
  partition_ = std::move(side);
}

bool InProcessTransport::partitioned(const RapId& from, const RapId& to) const {
  return !partition_.empty() && partition_.contains(from) != partition_.contains(to);
}

std::optional<TimePoint> InProcessTransport::next_delivery() const {
  if (in_flight_.empty()) {
    return std::nullopt;
  }
  return *in_flight_.begin();
}

void InProcessTransport::record(TraceEntry entry) {
  trace_.push_back(std::move(entry));
  if (trace_observer_) {
    trace_observer_(trace_.back());
  }
}

InProcessTransport::LinkState* InProcessTransport::overridden(const RapId& from, const RapId& to) {
  if (links_.empty()) {
    return nullptr;
  }
  auto it = links_.find(link_key(from, to));
  return it == links_.end() ? nullptr : &it->second;
}

bool InProcessTransport::lose(double probability) {
  if (probability <= 0.0) {
    return false;
  }
  // splitmix64: a small, well-mixed generator whose sequence is the same on every platform.
  std::uint64_t z = (rng_state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const double uniform = static_cast<double>(z >> 11) * 0x1.0p-53;
  return uniform < probability;
}

void InProcessTransport::attach(const RapId& proxy, Handler handler) {
  Endpoint& endpoint = endpoints_[proxy];
  endpoint.handler = std::move(handler);
  endpoint.detached = false;
  // Whatever arrived before the proxy started is delivered now, in arrival order, each as its
  // own task so that the proxy handles one message at a time.
  for (Message& message : endpoint.waiting) {
    executor_.post([this, m = std::move(message)]() mutable { deliver(std::move(m)); });
  }
  endpoint.waiting.clear();
}

void InProcessTransport::on_peer_status(const RapId& proxy, PeerHandler handler) {
  endpoints_[proxy].peer_handler = std::move(handler);
}

void InProcessTransport::report_peer_status(const RapId& proxy, const RapId& peer,
                                            PeerStatus status) {
  executor_.post([this, proxy, peer, status] {
    auto it = endpoints_.find(proxy);
    if (it != endpoints_.end() && it->second.handler && it->second.peer_handler) {
      it->second.peer_handler(peer, status);
    }
  });
}

void InProcessTransport::detach(const RapId& proxy) {
  Endpoint& endpoint = endpoints_[proxy];
  endpoint.handler = nullptr;
  endpoint.peer_handler = nullptr;
  endpoint.detached = true;
  endpoint.waiting.clear();
}

void InProcessTransport::send(Message message) {
  const auto type = static_cast<std::size_t>(message.type());
  ++counters_.sent[type];
  LinkState* state = overridden(message.from, message.to);
  const LinkConfig& config = state != nullptr ? state->config : default_link_;
  TimePoint at = executor_.now() + config.latency;
  if (state != nullptr) {
    // FIFO per link: a message never overtakes an earlier one, even if the latency was lowered.
    if (at < state->last_delivery) {
      at = state->last_delivery;
    }
    state->last_delivery = at;
  }
  // A partition loses the message without drawing from the generator, so that a test with a
  // partition sees the same losses elsewhere as one without.
  if (partitioned(message.from, message.to) || lose(config.loss)) {
    ++counters_.lost[type];
    if (tracing_) {
      record(
          TraceEntry{at, message.from, message.to, message.type(), message_subject(message), true});
    }
    return;
  }
  in_flight_.insert(at);
  executor_.schedule_at(at, [this, at, m = std::move(message)]() mutable {
    in_flight_.erase(in_flight_.find(at));
    deliver(std::move(m));
  });
}

void InProcessTransport::deliver(Message message) {
  auto it = endpoints_.find(message.to);
  if (it == endpoints_.end() || !it->second.handler) {
    if (it == endpoints_.end() || !it->second.detached) {
      endpoints_[message.to].waiting.push_back(std::move(message));
    }
    return;
  }
  ++counters_.delivered[static_cast<std::size_t>(message.type())];
  if (tracing_) {
    record(TraceEntry{executor_.now(), message.from, message.to, message.type(),
                      message_subject(message), false});
  }
  if (observer_) {
    const Message copy = message;
    it->second.handler(std::move(message));
    observer_(copy);
  } else {
    it->second.handler(std::move(message));
  }
}

}  // namespace rapteam::comm
