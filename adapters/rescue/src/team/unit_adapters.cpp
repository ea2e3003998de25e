#include <algorithm>
#include <cmath>

#include <rapteam/rescue_team/city_camera.hpp>
#include <rapteam/rescue_team/names.hpp>
#include <rapteam/rescue_team/unit_adapters.hpp>

namespace rapteam::rescue_team {

namespace {

using rescue::BuildingId;
using rescue::CivilianId;
using rescue::Observation;
using rescue::Order;
using rescue::Outcome;

std::string_view reason_text(RevokeReason reason) {
  switch (reason) {
    case RevokeReason::PlanEnded:
      return "plan-ended";
    case RevokeReason::Reassigned:
      return "reassigned";
    case RevokeReason::Withdrawn:
      return "withdrawn";
    case RevokeReason::Filled:
      return "filled";
    case RevokeReason::PartnerLost:
      return "partner-lost";
  }
  return "?";
}

bool same_role(const std::optional<RoleInfo>& held, const RoleInfo& role) {
  return held && held->role == role.role;
}

}  // namespace

Belief civilian_belief(CivilianId civilian, bool rescued, bool alive) {
  const std::string key = civilian_key(civilian);
  Belief b("Civilian", key);
  b.set(std::string(field::civilian), key).set("rescued", rescued).set("alive", alive);
  return b;
}

// --- UnitAdapter --------------------------------------------------------------------------------

UnitAdapter::UnitAdapter(const rescue::Simulation& sim, rescue::UnitId unit, RoleJournal& journal)
    : sim_(sim), unit_(unit), journal_(journal) {}

void UnitAdapter::offer(OfferId offer, const RoleInfo& role) {
  context_->answer(offer, !failed_ && !role_ && role.kind == RoleKind::Domain);
}

void UnitAdapter::assigned(const RoleInfo& role) {
  if (role.kind != RoleKind::Domain) {
    return;  // units are no allocation experts
  }
  role_ = role;
  journal_.add(role.role, sim_.unit(unit_).name, "assigned");
}

void UnitAdapter::revoked(const RoleInfo& role, RevokeReason reason) {
  if (!same_role(role_, role)) {
    return;
  }
  journal_.add(role.role, sim_.unit(unit_).name, "revoked", 0, std::string(reason_text(reason)));
  role_.reset();
}

bool UnitAdapter::check_broken(const Observation& seen) {
  if (seen.broken && !failed_) {
    failed_ = true;
    if (role_) {
      journal_.add(role_->role, sim_.unit(unit_).name, "failed", 0, "broke down");
      role_.reset();
    }
    // Every role it holds goes back to allocation (seed 003, 4.2: reallocation on failure).
    context_->failed("the unit broke down");
  }
  return failed_;
}

bool UnitAdapter::new_outcome(const Observation& seen) {
  if (seen.outcome_step == last_outcome_step_ || seen.last_outcome == Outcome::None) {
    return false;
  }
  last_outcome_step_ = seen.outcome_step;
  return true;
}

void UnitAdapter::give_up(const std::string& reason) {
  if (!role_) {
    return;
  }
  journal_.add(role_->role, sim_.unit(unit_).name, "gave-up", 0, reason);
  context_->give_up(role_->role, reason);
  role_.reset();
}

void UnitAdapter::post(Belief belief) {
  context_->observe(std::move(belief));
}

// --- BrigadeAdapter -----------------------------------------------------------------------------

BrigadeAdapter::BrigadeAdapter(const rescue::Simulation& sim, rescue::UnitId unit,
                               RoleJournal& journal, const TeamParameters& params,
                               std::vector<BuildingId> patrol)
    : UnitAdapter(sim, unit, journal), params_(params), patrol_(std::move(patrol)) {}

void BrigadeAdapter::report_fire(BuildingId building, bool extinguished) {
  // With a camera over the city the team's Fire beliefs carry the building's centre (Watch Fire
  // binds it); without, they are exactly seed 003's.
  post(fire_belief(sim_.city(), building, extinguished, params_.camera.enabled));
}

void BrigadeAdapter::sense(const Observation& seen) {
  water_ = seen.water;
  tank_ = seen.tank_capacity;
  if (check_broken(seen)) {
    return;
  }
  // CapabilityInformation (seed 003, Algorithm 1): position to the metre, water to the step's
  // worth of spraying, so that a brigade standing still with a full tank sends nothing.
  const int max_spray = std::max(1, sim_.scenario().units.max_water_per_step);
  context_->report_state({
      Field{std::string(field::x), std::round(seen.position.x)},
      Field{std::string(field::y), std::round(seen.position.y)},
      Field{std::string(field::water),
            static_cast<std::int64_t>(seen.water / max_spray * max_spray)},
      Field{std::string(field::tank), static_cast<std::int64_t>(seen.tank_capacity)},
      Field{std::string(field::activity), std::string(rescue::to_string(seen.activity))},
  });

  const BuildingId target =
      role_ ? bound_building(role_->binding).value_or(rescue::kNone) : rescue::kNone;
  if (new_outcome(seen)) {
    switch (seen.last_outcome) {
      case Outcome::FireOut:
        if (target != rescue::kNone) {
          burning_.erase(target);
          report_fire(target, true);
        }
        break;
      case Outcome::TankEmpty:
        refilling_ = true;
        give_up("tank empty");
        break;
      case Outcome::TankFull:
        refilling_ = false;
        break;
      case Outcome::Arrived:
        if (!patrol_.empty()) {
          next_waypoint_ = (next_waypoint_ + 1) % patrol_.size();
        }
        break;
      default:
        break;
    }
  }

  // The nearest fires in view are reported burning; fires it reported and now sees are out
  // (within view range, not burning any more) are reported extinguished, which ends their plans.
  std::vector<BuildingId> in_view;
  in_view.reserve(seen.fires.size());
  for (const auto& f : seen.fires) {
    in_view.push_back(f.building);
  }
  std::sort(in_view.begin(), in_view.end());
  const int reported = std::min<int>(params_.fires_reported, static_cast<int>(seen.fires.size()));
  for (int i = 0; i < reported; ++i) {
    const BuildingId b = seen.fires[static_cast<std::size_t>(i)].building;
    burning_.insert(b);
    report_fire(b, false);
  }
  const double view = sim_.scenario().units.view_range_m;
  for (auto it = burning_.begin(); it != burning_.end();) {
    if (!std::binary_search(in_view.begin(), in_view.end(), *it) &&
        sim_.straight_distance_m(unit_, *it) <= view) {
      report_fire(*it, true);
      it = burning_.erase(it);
    } else {
      ++it;
    }
  }
}

Order BrigadeAdapter::next_order() {
  if (failed_) {
    return rescue::order::Stop{};
  }
  if (refilling_ && water_ >= tank_) {
    refilling_ = false;
  }
  if (role_) {
    if (auto b = bound_building(role_->binding)) {
      // A role taken with an empty tank: the capability it was taken with counted the empty tank
      // ("it can still come", capability_model.hpp), so the brigade refills and then comes.
      // Ordered to the fire dry, it would run out at once and give the role up again, and the
      // role would go round the other refilling brigades step after step (issue 11).
      if (water_ <= 0 || (refill_first_ && water_ < tank_)) {
        refill_first_ = true;
        refilling_ = true;
        return rescue::order::Refill{rescue::kNone};
      }
      refill_first_ = false;
      return rescue::order::Extinguish{*b, 0};
    }
  }
  refill_first_ = false;
  if (refilling_ || water_ < params_.refill_below * tank_) {
    refilling_ = true;
    return rescue::order::Refill{rescue::kNone};
  }
  if (patrol_.empty()) {
    return rescue::order::Stop{};
  }
  return rescue::order::MoveTo{patrol_[next_waypoint_ % patrol_.size()]};
}

// --- RobotAdapter -------------------------------------------------------------------------------

RobotAdapter::RobotAdapter(const rescue::Simulation& sim, rescue::UnitId unit, RoleJournal& journal)
    : UnitAdapter(sim, unit, journal) {
  for (const auto& b : sim.city().buildings()) {
    if (b.brokenness >= 25 && !b.refuge) {
      damaged_.push_back(b.id);
    }
  }
}

std::optional<BuildingId> RobotAdapter::nearest_unsearched(const Observation& seen) const {
  std::optional<BuildingId> best;
  double best_d = 0.0;
  for (BuildingId b : damaged_) {
    if (done_.contains(b)) {
      continue;
    }
    const bool burning = std::any_of(seen.fires.begin(), seen.fires.end(),
                                     [&](const auto& f) { return f.building == b; });
    if (burning) {
      continue;
    }
    const double d = sim_.travel_distance_m(unit_, b);
    if (!best || d < best_d) {
      best = b;
      best_d = d;
    }
  }
  return best;
}

void RobotAdapter::sense(const Observation& seen) {
  if (check_broken(seen)) {
    return;
  }
  context_->report_state(
      {Field{std::string(field::x), std::round(seen.position.x)},
       Field{std::string(field::y), std::round(seen.position.y)},
       Field{std::string(field::activity), std::string(rescue::to_string(seen.activity))}});
  const bool searching = role_ && role_->capability == capability::search_building;
  const std::optional<BuildingId> target =
      searching ? bound_building(role_->binding) : std::nullopt;
  if (new_outcome(seen) && target) {
    const std::string key = building_key(*target);
    if (seen.last_outcome == Outcome::Searched) {
      done_.insert(*target);
      Belief b("Building", key);
      b.set(std::string(field::building), key).set("searched", true).set("unsafe", false);
      post(std::move(b));
    } else if (seen.last_outcome == Outcome::TooDangerous) {
      done_.insert(*target);
      Belief b("Building", key);
      b.set(std::string(field::building), key).set("searched", false).set("unsafe", true);
      post(std::move(b));
    }
  }
  // Civilians where it stands: their state goes to the proxy (ending plans of the freed and the
  // dead); while free it starts the rescue of one civilian that still needs it.
  std::optional<CivilianId> to_rescue;
  for (const auto& c : seen.civilians) {
    if (c.rescued || c.hp <= 0) {
      if (reported_.contains(c.civilian)) {
        post(civilian_belief(c.civilian, c.rescued, c.hp > 0));
      }
    } else if (!reported_.contains(c.civilian) && !to_rescue) {
      to_rescue = c.civilian;
    }
  }
  if (role_) {
    return;
  }
  if (to_rescue) {
    reported_.insert(*to_rescue);
    post(civilian_belief(*to_rescue, false, true));
    return;
  }
  // Nothing to do here: propose the nearest damaged building nobody has searched (a proposal
  // that did not come back as a role within a few steps is dropped).
  if (proposed_ && seen.step - proposed_at_ < 3) {
    return;
  }
  if (proposed_) {
    done_.insert(*proposed_);
    proposed_.reset();
  }
  if (auto b = nearest_unsearched(seen)) {
    proposed_ = *b;
    proposed_at_ = seen.step;
    const std::string key = building_key(*b);
    Belief belief("Building", key);
    belief.set(std::string(field::building), key).set("searched", false).set("unsafe", false);
    post(std::move(belief));
  }
}

Order RobotAdapter::next_order() {
  if (failed_ || !role_) {
    return rescue::order::Stop{};
  }
  if (role_->capability == capability::search_building) {
    if (auto b = bound_building(role_->binding)) {
      proposed_.reset();
      return rescue::order::Search{*b};
    }
  }
  if (auto c = bound_civilian(role_->binding)) {
    const auto civilians = sim_.civilians();
    if (*c >= 0 && static_cast<std::size_t>(*c) < civilians.size()) {
      // The robot's part of the AND pair: be at the civilian's building while the paramedic works.
      return rescue::order::MoveTo{civilians[static_cast<std::size_t>(*c)].building};
    }
  }
  return rescue::order::Stop{};
}

// --- ParamedicAdapter ---------------------------------------------------------------------------

ParamedicAdapter::ParamedicAdapter(const rescue::Simulation& sim, rescue::UnitId unit,
                                   RoleJournal& journal)
    : UnitAdapter(sim, unit, journal) {}

void ParamedicAdapter::sense(const Observation& seen) {
  if (check_broken(seen)) {
    return;
  }
  context_->report_state(
      {Field{std::string(field::x), std::round(seen.position.x)},
       Field{std::string(field::y), std::round(seen.position.y)},
       Field{std::string(field::activity), std::string(rescue::to_string(seen.activity))}});
  // new_outcome() notes the outcome seen, so it is asked on every step, role or none. (Written
  // without an optional held across the branch: GCC at -O1 with ThreadSanitizer warned it might be
  // read uninitialised, which the tsan preset's -Werror made an error.)
  const bool fresh = new_outcome(seen);
  if (!fresh || !role_) {
    return;
  }
  if (const std::optional<CivilianId> target = bound_civilian(role_->binding)) {
    if (seen.last_outcome == Outcome::Rescued) {
      post(civilian_belief(*target, true, true));
    } else if (seen.last_outcome == Outcome::CivilianDied) {
      post(civilian_belief(*target, false, false));
    }
  }
}

Order ParamedicAdapter::next_order() {
  if (failed_ || !role_) {
    return rescue::order::Stop{};
  }
  if (auto c = bound_civilian(role_->binding)) {
    return rescue::order::Treat{*c};
  }
  return rescue::order::Stop{};
}

}  // namespace rapteam::rescue_team
