#include <fmt/format.h>

#include <rapteam/net/memory_link.hpp>
#include <rapteam/wire/codec.hpp>

namespace rapteam::net {

MemoryLink::MemoryLink(Executor& executor, LogSink& log, Duration latency, wire::Limits limits)
    : executor_(executor), log_(log), latency_(latency), limits_(limits) {}

void MemoryLink::open(const RapId& local, FrameHandler on_frame, PeerHandler on_peer) {
  endpoints_[local] = Endpoint{std::move(on_frame), std::move(on_peer), ++generations_[local]};
}

void MemoryLink::close(const RapId& local) {
  endpoints_.erase(local);
  ++generations_[local];
}

void MemoryLink::set_silent(const RapId& proxy, bool silent) {
  if (silent) {
    silent_.insert(proxy);
  } else {
    silent_.erase(proxy);
  }
}

void MemoryLink::send(const wire::Frame& frame) {
  if (silent_.contains(frame.from) || silent_.contains(frame.to)) {
    return;
  }
  std::string bytes;
  try {
    bytes = wire::encode(frame, limits_);
  } catch (const wire::DecodeError& e) {
    log_.write(LogLevel::Error, frame.from,
               fmt::format("cannot send a {} frame to {}: {}", wire::to_string(frame.kind),
                           frame.to, e.what()));
    return;
  }
  ++frames_sent_;
  bytes_sent_ += bytes.size();
  inject(frame.to, std::move(bytes));
}

void MemoryLink::inject(const RapId& to, std::string bytes) {
  std::uint64_t generation = generations_[to];
  executor_.schedule_after(latency_, [this, to, bytes = std::move(bytes), generation] {
    arrive(to, bytes, generation);
  });
}

void MemoryLink::arrive(const RapId& to, const std::string& bytes, std::uint64_t generation) {
  auto it = endpoints_.find(to);
  if (it == endpoints_.end() || silent_.contains(to) || it->second.generation < generation) {
    return;
  }
  wire::Frame frame;
  try {
    frame = wire::decode(bytes, limits_);
  } catch (const wire::DecodeError& e) {
    ++malformed_;
    log_.write(LogLevel::Warning, to, fmt::format("dropped a malformed frame: {}", e.what()));
    return;
  }
  it->second.on_frame(std::move(frame));
}

}  // namespace rapteam::net
