#include <algorithm>
#include <cmath>

#include <rapteam/rescue_team/capability_model.hpp>
#include <rapteam/rescue_team/names.hpp>

namespace rapteam::rescue_team {

std::optional<double> state_number(const std::vector<Field>& state, std::string_view name) {
  for (const Field& f : state) {
    if (f.name != name) {
      continue;
    }
    if (const auto* d = std::get_if<double>(&f.value)) {
      return *d;
    }
    if (const auto* i = std::get_if<std::int64_t>(&f.value)) {
      return static_cast<double>(*i);
    }
    return std::nullopt;
  }
  return std::nullopt;
}

RescueCapabilityModel::RescueCapabilityModel(std::shared_ptr<const CityMap> map,
                                             double distance_scale_m, CapabilityParams params)
    : map_(std::move(map)),
      scale_m_(distance_scale_m > 0 ? distance_scale_m : 1000.0),
      params_(params) {}

double RescueCapabilityModel::distance_factor(double distance_m) const {
  return std::exp(-std::max(0.0, distance_m) / scale_m_);
}

double RescueCapabilityModel::water_factor(double water) const {
  if (params_.full_enough_litres <= 0) {
    return 1.0;
  }
  const double full = std::clamp(water / params_.full_enough_litres, 0.0, 1.0);
  const double floor = std::clamp(params_.empty_tank_floor, 0.0, 1.0);
  return floor + (1.0 - floor) * full;
}

double RescueCapabilityModel::distance_to(double x, double y, rescue::BuildingId building) const {
  const rescue::Point& p = map_->entrances[static_cast<std::size_t>(building)];
  return std::abs(p.x - x) + std::abs(p.y - y);
}

double RescueCapabilityModel::capability(const allocation::CapabilityQuery& query) const {
  // The roster's value, or what the RAP reported for the capability (RosterCapabilityModel's rule).
  double base = query.rap.capability(query.capability);
  if (query.known != nullptr) {
    if (const double* reported = query.known->capability(query.capability)) {
      base = *reported;
    }
  }
  if (base <= 0.0 || query.capability != capability::fight_fire || query.known == nullptr ||
      query.known->state.empty()) {
    return base;  // no report yet: the roster's estimate is all this proxy has
  }
  const auto building = bound_building(query.plan.binding);
  if (!building || *building < 0 || static_cast<std::size_t>(*building) >= map_->entrances.size()) {
    return base;
  }
  double c = base;
  const auto x = state_number(query.known->state, field::x);
  const auto y = state_number(query.known->state, field::y);
  if (x && y) {
    c *= distance_factor(distance_to(*x, *y, *building));
  }
  if (const auto water = state_number(query.known->state, field::water)) {
    c *= water_factor(*water);
  }
  return c;
}

}  // namespace rapteam::rescue_team
