#include <algorithm>
#include <stdexcept>

#include <rapteam/net/fault_injecting_link.hpp>

namespace rapteam::net {

FaultInjectingLink::FaultInjectingLink(Link& inner, Faults faults)
    : inner_(inner), faults_(faults), rng_(faults.seed) {
  auto check = [](double p, const char* what) {
    if (!(p >= 0.0 && p <= 1.0)) {
      throw std::invalid_argument(std::string(what) + " probability must be in [0, 1]");
    }
  };
  check(faults.drop, "the drop");
  check(faults.duplicate, "the duplicate");
}

void FaultInjectingLink::open(const RapId& local, FrameHandler on_frame, PeerHandler on_peer) {
  inner_.open(local, std::move(on_frame), std::move(on_peer));
}

void FaultInjectingLink::close(const RapId& local) {
  inner_.close(local);
}

void FaultInjectingLink::send(const wire::Frame& frame) {
  if (disconnected_) {
    waiting_.push_back(frame);
    return;
  }
  pass(frame);
}

void FaultInjectingLink::pass(const wire::Frame& frame) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (unit(rng_) < faults_.drop) {
    ++dropped_;
    return;
  }
  inner_.send(frame);
  if (unit(rng_) < faults_.duplicate) {
    ++duplicated_;
    inner_.send(frame);
  }
}

void FaultInjectingLink::disconnect() {
  disconnected_ = true;
}

void FaultInjectingLink::reconnect() {
  disconnected_ = false;
  std::vector<wire::Frame> waiting = std::move(waiting_);
  waiting_.clear();
  std::shuffle(waiting.begin(), waiting.end(), rng_);
  for (const wire::Frame& frame : waiting) {
    pass(frame);
  }
}

}  // namespace rapteam::net
