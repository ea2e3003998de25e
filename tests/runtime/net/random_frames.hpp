// Random frames of every kind, carrying every message type with every field filled at random
// (texts with multi-byte UTF-8, integral and extreme reals, times before and after the epoch), from
// a seeded generator: the same seed gives the same frames, so a failing case can be replayed.
#pragma once

#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <rapteam/wire/frame.hpp>

namespace rapteam::wire::testing {

class RandomFrames {
 public:
  explicit RandomFrames(std::uint64_t seed) : rng_(seed) {}

  std::string text(std::size_t max_len = 12) {
    static constexpr std::string_view pieces[] = {"a",
                                                  "b",
                                                  "z",
                                                  "0",
                                                  "-",
                                                  " ",
                                                  "[",
                                                  "=",
                                                  "/",
                                                  "\xc3\xa9",
                                                  "\xe2\x82\xac",
                                                  "\xf0\x9f\x94\xa5"};
    std::string out;
    std::size_t len = below(max_len + 1);
    for (std::size_t i = 0; i < len; ++i) {
      out += pieces[below(std::size(pieces))];
    }
    return out;
  }
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : rng_() % n; }
  bool coin() { return below(2) == 1; }
  std::uint64_t u64() {
    switch (below(4)) {
      case 0:
        return below(3);
      case 1:
        return std::numeric_limits<std::uint64_t>::max() - below(2);
      default:
        return rng_();
    }
  }
  std::uint32_t u32() {
    return coin() ? static_cast<std::uint32_t>(below(5)) : static_cast<std::uint32_t>(rng_());
  }
  double real() {
    switch (below(6)) {
      case 0:
        return static_cast<double>(static_cast<std::int64_t>(below(2000)) -
                                   1000);  // 1.0 stays real
      case 1:
        return std::numeric_limits<double>::max() * (coin() ? 1 : -1);
      case 2:
        return std::numeric_limits<double>::denorm_min();
      case 3:
        return std::numeric_limits<double>::infinity() * (coin() ? 1 : -1);
      default:
        return std::uniform_real_distribution<double>(-1e6, 1e6)(rng_);
    }
  }
  std::int64_t i64() {
    switch (below(4)) {
      case 0:
        return std::numeric_limits<std::int64_t>::min();
      case 1:
        return std::numeric_limits<std::int64_t>::max();
      default:
        return static_cast<std::int64_t>(rng_());
    }
  }
  TimePoint time() {
    return TimePoint(Duration(coin() ? static_cast<std::int64_t>(below(1'000'000'000)) : i64()));
  }
  Value value() {
    switch (below(4)) {
      case 0:
        return coin();
      case 1:
        return i64();
      case 2:
        return real();
      default:
        return text();
    }
  }
  std::vector<Field> fields() {
    std::vector<Field> out(below(4));
    for (Field& f : out) {
      f = Field{text(), value()};
    }
    return out;
  }
  std::vector<std::string> texts() {
    std::vector<std::string> out(below(4));
    for (std::string& s : out) {
      s = text();
    }
    return out;
  }
  Termination termination() { return static_cast<Termination>(below(3)); }
  PlanDescriptor plan() {
    return PlanDescriptor{text(), text(), fields(), text(), texts(), time()};
  }
  std::vector<Evidence> evidence() {
    std::vector<Evidence> out(below(3));
    for (Evidence& e : out) {
      e.belief = Belief(text(), text());
      for (Field& f : fields()) {
        e.belief.set(std::move(f.name), std::move(f.value));
      }
      e.observed_at = time();
    }
    return out;
  }
  CapabilityReport report() {
    CapabilityReport r;
    r.rap = text();
    for (std::size_t i = below(4); i > 0; --i) {
      r.capabilities.emplace_back(text(), real());
    }
    r.load = u32();
    r.capacity = u32();
    r.available = coin();
    r.state = fields();
    return r;
  }

  MessageBody body(MessageType type) {
    switch (type) {
      case MessageType::PlanEstablished:
        return msg::PlanEstablished{plan()};
      case MessageType::PlanEnded:
        return msg::PlanEnded{text(), termination(), texts(), evidence()};
      case MessageType::AllocationPass:
        return msg::AllocationPass{plan(), text(), u32(), texts(), u32(), texts()};
      case MessageType::RoleAccepted:
        return msg::RoleAccepted{text(), text(), text(), time(), texts()};
      case MessageType::RoleReleased:
        return msg::RoleReleased{text(), text(), text(), text()};
      case MessageType::RoleAssigned:
        return msg::RoleAssigned{plan(), text(), text()};
      case MessageType::AssignmentRefused:
        return msg::AssignmentRefused{text(), text(), text(), text()};
      case MessageType::CapabilityInfo:
        return msg::CapabilityInfo{report()};
      case MessageType::RoleProgress:
        return msg::RoleProgress{text(), text(), text(), real(), coin()};
      case MessageType::PlanDecision: {
        std::optional<Termination> end;
        if (coin()) {
          end = termination();
        }
        return msg::PlanDecision{text(), end, text()};
      }
    }
    return msg::PlanEstablished{};
  }

  /// A frame of `kind`; a Data frame carries a message of `type`.
  Frame frame(FrameKind kind, MessageType type = MessageType::PlanEstablished) {
    Frame f;
    f.kind = kind;
    f.from = text();
    f.to = text();
    f.incarnation = u64();
    f.ack = u64();
    if (kind == FrameKind::Hello || kind == FrameKind::Heartbeat) {
      f.seq = u64();
    }
    if (kind == FrameKind::Data) {
      f.seq = std::max<std::uint64_t>(1, u64());
      f.message = Message{f.from, f.to, body(type)};
    }
    return f;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace rapteam::wire::testing
