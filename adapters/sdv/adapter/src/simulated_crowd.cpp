#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <rapteam/sdv_adapter/simulated_crowd.hpp>

namespace rapteam::sdv_adapter {

std::string_view to_string(VoterKind kind) {
  switch (kind) {
    case VoterKind::leader:
      return "leader";
    case VoterKind::follower:
      return "follower";
    case VoterKind::noise:
      return "noise";
  }
  return "?";
}

namespace {

void check_probability(double p, const char* name) {
  if (!(p >= 0.0 && p <= 1.0)) {
    throw std::invalid_argument(std::string("SimulatedCrowdOptions::") + name +
                                " must be in [0, 1]");
  }
}

void check_window(const PeriodWindow& w, const char* name) {
  if (!(w.from >= 0.0 && w.from <= w.to && w.to <= 1.0)) {
    throw std::invalid_argument(std::string("SimulatedCrowdOptions::") + name +
                                " must satisfy 0 <= from <= to <= 1");
  }
}

}  // namespace

SimulatedCrowd::SimulatedCrowd(CrowdRap& rap, SimulatedCrowdOptions options, TargetFn target)
    : rap_(&rap), options_(std::move(options)), target_(std::move(target)), engine_(options_.seed) {
  if (options_.leaders < 0 || options_.followers < 0 || options_.noise < 0) {
    throw std::invalid_argument("SimulatedCrowdOptions: voter counts must not be negative");
  }
  check_probability(options_.participation, "participation");
  check_probability(options_.leader_accuracy, "leader_accuracy");
  if (!(options_.aim_spread >= 0.0 && std::isfinite(options_.aim_spread))) {
    throw std::invalid_argument("SimulatedCrowdOptions::aim_spread must be finite and >= 0");
  }
  check_window(options_.leader_time, "leader_time");
  check_window(options_.follower_time, "follower_time");
  check_window(options_.noise_time, "noise_time");
  const auto add = [&](int count, VoterKind kind) {
    for (int i = 1; i <= count; ++i) {
      voters_.push_back(
          {options_.prefix + std::string(to_string(kind)) + "-" + std::to_string(i), kind});
    }
  };
  add(options_.leaders, VoterKind::leader);
  add(options_.followers, VoterKind::follower);
  add(options_.noise, VoterKind::noise);
  rap_->listen(*this);
}

SimulatedCrowd::~SimulatedCrowd() {
  lifetime_.end();
  if (rap_ != nullptr) {
    rap_->unlisten(*this);
  }
}

VoterKind SimulatedCrowd::kind_of(std::string_view voter) const {
  for (const SimulatedVoter& v : voters_) {
    if (v.id == voter) {
      return v.kind;
    }
  }
  return VoterKind::noise;
}

void SimulatedCrowd::detached(CrowdRap& /*rap*/) {
  rap_ = nullptr;
  lifetime_.renew();  // votes already scheduled must not run
}

double SimulatedCrowd::uniform() {
  // The top 53 bits as a fraction: the same numbers with every standard library.
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double SimulatedCrowd::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

sdv::Point SimulatedCrowd::clamp(sdv::Point p, const sdv::ImageGrid& grid) const {
  return {std::clamp(p.x, 0.0, grid.width), std::clamp(p.y, 0.0, grid.height)};
}

void SimulatedCrowd::period_opened(CrowdRap& rap, const OpenPeriod& period) {
  const sdv::ImageGrid& grid = period.grid;
  const double spread = options_.aim_spread * std::max(grid.width, grid.height);
  const sdv::Point target = target_ ? target_(period) : sdv::Point{grid.width / 2, grid.height / 2};
  const auto random_point = [&] {
    return sdv::Point{uniform() * grid.width, uniform() * grid.height};
  };
  const auto in = [&](const PeriodWindow& w) { return w.from + (w.to - w.from) * uniform(); };

  // Every draw of the period happens here, in voter order, so the votes do not depend on the
  // order in which other events interleave with them.
  std::vector<Plan> plans;
  for (std::size_t i = 0; i < voters_.size(); ++i) {
    const bool votes = uniform() < options_.participation;
    Plan plan{i, 0.0, {}, {}};
    switch (voters_[i].kind) {
      case VoterKind::leader: {
        plan.when = in(options_.leader_time);
        const bool right = uniform() < options_.leader_accuracy;
        const sdv::Point aim = right ? target : random_point();
        plan.aim = {aim.x + spread * normal(), aim.y + spread * normal()};
        break;
      }
      case VoterKind::follower:
        plan.when = in(options_.follower_time);
        plan.aim = {spread * normal(), spread * normal()};
        plan.fallback = random_point();
        break;
      case VoterKind::noise:
        plan.when = in(options_.noise_time);
        plan.aim = random_point();
        break;
    }
    if (votes) {
      plans.push_back(plan);
    }
  }
  const Duration length = period.closes_at - period.opens_at;
  for (const Plan& plan : plans) {
    const TimePoint at =
        period.opens_at +
        Duration(static_cast<Duration::rep>(plan.when * static_cast<double>(length.count())));
    rap.executor().schedule_at(std::min(at, period.closes_at - Duration(1)),
                               lifetime_.guard([id = period.id, plan, grid](SimulatedCrowd& self) {
                                 self.cast(id, plan, grid);
                               }));
  }
}

void SimulatedCrowd::cast(PeriodId period, const Plan& plan, const sdv::ImageGrid& grid) {
  if (rap_ == nullptr) {
    return;
  }
  const SimulatedVoter& voter = voters_[plan.voter];
  sdv::Point at = plan.aim;
  if (voter.kind == VoterKind::follower) {
    // Copy the emerging consensus: the centroid of the live majority region.
    const sdv::VotingSession* live = rap_->live();
    const sdv::Consensus consensus = live ? live->consensus() : sdv::Consensus{};
    if (consensus.majority) {
      const sdv::Point c = region_centroid(consensus, grid, *consensus.majority);
      at = {c.x + plan.aim.x, c.y + plan.aim.y};
    } else {
      at = plan.fallback;  // nothing to copy yet
    }
  }
  const VoteReceipt receipt = rap_->vote(period, voter.id, clamp(at, grid));
  if (receipt.counted()) {
    ++counted_;
  } else {
    ++refused_;
  }
}

}  // namespace rapteam::sdv_adapter
