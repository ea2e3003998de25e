#include <algorithm>
#include <tuple>

#include <rapteam/rescue_team/crowd_priority.hpp>
#include <rapteam/rescue_team/names.hpp>
#include <rapteam/rescue_team/team_setup.hpp>
#include <rapteam/sdv_adapter/crowd_rap.hpp>
#include <rapteam/sdv_adapter/roster_options.hpp>
#include <rapteam/sdv_adapter/simulated_crowd.hpp>

namespace rapteam::rescue_team {

namespace {

bool burning(rescue::FireState s) {
  return s == rescue::FireState::Heating || s == rescue::FireState::Burning ||
         s == rescue::FireState::Inferno;
}

Belief priority_belief(rescue::BuildingId building, double priority, bool inside) {
  const std::string key = building_key(building);
  Belief b(std::string(kPriorityClass), key);
  b.set(std::string(field::location), key)
      .set(std::string(proxy::kPriorityField), priority)
      .set("in_consensus", inside);
  return b;
}

}  // namespace

// Hears the crowd RAP's periods: relays each decision once it is posted, and forgets the RAP
// when it goes away with its proxy.
class CrowdPriority::Relay final : public sdv_adapter::CrowdListener {
 public:
  explicit Relay(CrowdPriority& owner) : owner_(owner) {}
  void period_closed(sdv_adapter::CrowdRap& /*rap*/, const sdv_adapter::Decision& d) override {
    owner_.relay(d);
  }
  void detached(sdv_adapter::CrowdRap& /*rap*/) override { owner_.rap_ = nullptr; }

 private:
  CrowdPriority& owner_;
};

CrowdPriority::CrowdPriority(const rescue::Simulation& sim, CrowdParams params,
                             double base_priority, std::uint64_t seed)
    : sim_(sim),
      params_(params),
      base_priority_(base_priority),
      seed_(seed),
      relay_(std::make_unique<Relay>(*this)) {}

CrowdPriority::~CrowdPriority() {
  people_.reset();  // it unlistens from a RAP that is still there, if it is
  if (rap_ != nullptr) {
    rap_->unlisten(*relay_);
  }
}

std::unique_ptr<RapAdapter> CrowdPriority::make_adapter(const top::RapSpec& spec) {
  sdv_adapter::CrowdRapOptions options = sdv_adapter::crowd_rap_options(spec);
  // The voting image is the city map. The people's interest functions are as wide as the
  // roster default's rule for an image (1/32 of its larger side: 78 m on the default 50 x 20
  // block city), a few blocks: "which part of the city", not which house.
  sdv::ImageGrid& grid = options.analysis.session.grid;
  grid.width = sim_.city().width_m();
  grid.height = sim_.city().height_m();
  options.analysis.session.covariance =
      sdv::Covariance::isotropic(std::max(grid.width, grid.height) / 32.0);
  sdv_adapter::DecisionSpec* spec_of = options.decision(capability::determine_priority);
  if (spec_of == nullptr) {
    throw std::invalid_argument("the crowd RAP '" + spec.id + "' does not decide " +
                                std::string(capability::determine_priority));
  }
  // What the people are asked about: the fires burning when the period closes.
  spec_of->candidates = [this](const RoleInfo&) {
    std::vector<sdv_adapter::Candidate> fires;
    for (const auto& b : sim_.city().buildings()) {
      if (burning(sim_.fire_state(b.id))) {
        fires.push_back({building_key(b.id), {b.centre.x, b.centre.y}, {}});
      }
    }
    return fires;
  };
  spec_of->make_beliefs = [this, beliefs = spec_of->beliefs](const sdv_adapter::Decision& d) {
    std::vector<Belief> out = beliefs_for(d);
    out.insert(out.begin(), sdv_adapter::decision_belief(d, beliefs));
    return out;
  };
  auto rap = std::make_unique<sdv_adapter::CrowdRap>(std::move(options));
  rap_ = rap.get();
  return rap;
}

void CrowdPriority::attach(proxy::SimulatedTeam& team) {
  if (rap_ == nullptr) {
    return;
  }
  team_ = &team;
  rap_->listen(*relay_);
  sdv_adapter::SimulatedCrowdOptions people;
  people.seed = seed_;
  people.leaders = params_.leaders;
  people.followers = params_.followers;
  people.noise = params_.noise;
  people_ = std::make_unique<sdv_adapter::SimulatedCrowd>(
      *rap_, people, [this](const sdv_adapter::OpenPeriod& period) {
        if (const auto b = most_at_stake()) {
          const rescue::Point& at = sim_.city().building(*b).centre;
          return sdv::Point{at.x, at.y};
        }
        return sdv::Point{period.grid.width / 2, period.grid.height / 2};  // all out meanwhile
      });
}

// What the leaders among the people see at once: the burning building with the most trapped
// people still alive in it (seed 003, section 2: they make "the priority of fighting fire in
// those buildings much higher"), then the most important, the largest, the lowest id; none when
// nothing burns.
std::optional<rescue::BuildingId> CrowdPriority::most_at_stake() const {
  std::vector<int> trapped(static_cast<std::size_t>(sim_.city().building_count()), 0);
  for (const auto& c : sim_.civilians()) {
    if (c.alive() && !c.rescued && c.building != rescue::kNone) {
      ++trapped[static_cast<std::size_t>(c.building)];
    }
  }
  std::optional<rescue::BuildingId> best;
  std::tuple<int, int, double> best_key{-1, 0, 0.0};
  for (const auto& b : sim_.city().buildings()) {
    if (!burning(sim_.fire_state(b.id))) {
      continue;
    }
    const std::tuple<int, int, double> key{trapped[static_cast<std::size_t>(b.id)], b.importance,
                                           b.floor_area_m2()};
    if (key > best_key) {
      best_key = key;
      best = b.id;
    }
  }
  return best;
}

std::vector<Belief> CrowdPriority::beliefs_for(const sdv_adapter::Decision& decision) {
  std::vector<Belief> out;
  if (!decision.decided()) {
    return out;
  }
  std::set<rescue::BuildingId> inside;
  for (const auto& c : decision.inside) {
    if (const auto b = parse_building_key(c.name)) {
      inside.insert(*b);
    }
  }
  for (const rescue::BuildingId b : inside) {
    out.push_back(priority_belief(b, params_.priority, true));
  }
  // The fires the last consensus raised and this one does not go back to the plan's priority:
  // the beliefs always say what the latest consensus is.
  for (const rescue::BuildingId b : raised_) {
    if (!inside.contains(b)) {
      out.push_back(priority_belief(b, base_priority_, false));
    }
  }
  raised_ = std::move(inside);
  to_relay_ = out;
  return out;
}

void CrowdPriority::relay(const sdv_adapter::Decision& decision) {
  if (!decision.decided() || team_ == nullptr) {
    return;
  }
  ++decided_;
  // On the executor, after the crowd RAP has finished with its period: every other proxy senses
  // the new priorities (the crowd's own posted them).
  team_->executor().post([this, beliefs = std::move(to_relay_)] {
    for (const auto& proxy : team_->proxies()) {
      if (proxy->id() == kCrowdId) {
        continue;
      }
      for (const Belief& b : beliefs) {
        team_->sense(proxy->id(), b);
      }
    }
  });
  to_relay_.clear();
}

void CrowdPriority::after_step(int step) {
  if (rap_ == nullptr || team_ == nullptr) {
    return;
  }
  if (last_round_step_ && step - *last_round_step_ < params_.every_steps) {
    return;
  }
  const auto& buildings = sim_.city().buildings();
  if (std::none_of(buildings.begin(), buildings.end(),
                   [&](const auto& b) { return burning(sim_.fire_state(b.id)); })) {
    return;  // nothing to put first
  }
  last_round_step_ = step;
  ++rounds_;
  const auto round = static_cast<std::int64_t>(rounds_);
  team_->sense(kCrowdId, Belief(std::string(kPriorityRoundClass), "round-" + std::to_string(round))
                             .set("round", round)
                             .set("decided", false));
}

}  // namespace rapteam::rescue_team
