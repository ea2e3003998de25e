#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>

#include "rapteam/rescue/scenario.hpp"

// validate(): every check names the field it is about, what was found and what is allowed, so
// that the scenario-file loader can attach a file:line:col to each message as it is.

namespace rapteam::rescue {
namespace {

class Checker {
 public:
  explicit Checker(const Scenario& s) : s_(s) {}

  std::vector<std::string> run() {
    check_basics();
    check_city();
    check_fire();
    check_units();
    check_civilians();
    check_team();
    check_ignitions();
    check_breakdowns();
    return std::move(errors_);
  }

 private:
  template <typename... Parts>
  void fail(const Parts&... parts) {
    std::ostringstream out;
    (out << ... << parts);
    errors_.push_back(out.str());
  }

  void positive(const std::string& field, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      fail(field, ": ", value, " must be a positive number");
    }
  }
  void non_negative(const std::string& field, double value) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      fail(field, ": ", value, " must be zero or more");
    }
  }
  void share(const std::string& field, double value) {
    if (!(value >= 0.0 && value <= 1.0)) {
      fail(field, ": ", value, " must be a share between 0 and 1");
    }
  }
  void at_least(const std::string& field, long long value, long long min) {
    if (value < min) {
      fail(field, ": ", value, " must be at least ", min);
    }
  }

  void between(const std::string& field, long long value, long long min, long long max) {
    if (value < min || value > max) {
      fail(field, ": ", value, " must be between ", min, " and ", max);
    }
  }

  // The number of lots, in a type that cannot wrap for any int dimensions.
  long long lot_count() const {
    const CityParams& c = s_.city;
    return static_cast<long long>(c.blocks_x) * c.blocks_y * c.lots_x * c.lots_y;
  }

  // Whether the grid's dimensions are within ScenarioLimits, so that the checks that walk it or
  // index into it are safe.
  bool grid_ok() const {
    const CityParams& c = s_.city;
    using L = ScenarioLimits;
    return c.blocks_x >= 1 && c.blocks_x <= L::kMaxBlocks && c.blocks_y >= 1 &&
           c.blocks_y <= L::kMaxBlocks && c.lots_x >= 1 && c.lots_x <= L::kMaxLotsPerBlock &&
           c.lots_y >= 1 && c.lots_y <= L::kMaxLotsPerBlock && lot_count() <= L::kMaxLots;
  }

  bool lot_inside(const LotRef& l) const {
    const CityParams& c = s_.city;
    return l.block_x >= 0 && l.block_x < c.blocks_x && l.block_y >= 0 && l.block_y < c.blocks_y &&
           l.lot_x >= 0 && l.lot_x < c.lots_x && l.lot_y >= 0 && l.lot_y < c.lots_y;
  }

  std::string describe(const LotRef& l) const {
    std::ostringstream out;
    out << "block (" << l.block_x << ", " << l.block_y << ") lot (" << l.lot_x << ", " << l.lot_y
        << ")";
    return out.str();
  }

  // Reports a lot outside the city; returns whether it is inside.
  bool check_lot(const std::string& field, const LotRef& l) {
    if (!grid_ok()) {
      return false;
    }
    if (!lot_inside(l)) {
      fail(field, ": ", describe(l), " is outside the ", s_.city.blocks_x, " x ", s_.city.blocks_y,
           " city of ", s_.city.lots_x, " x ", s_.city.lots_y, " lots per block");
      return false;
    }
    return true;
  }

  const BuildingSpec* spec_at(const LotRef& l) const {
    for (const BuildingSpec& b : s_.city.buildings) {
      if (b.lot == l) {
        return &b;
      }
    }
    return nullptr;
  }

  bool has_building(const LotRef& l) const { return s_.city.generate || spec_at(l) != nullptr; }

  bool is_listed_refuge(const LotRef& l) const {
    const BuildingSpec* spec = spec_at(l);
    if (spec != nullptr && spec->refuge) {
      return true;
    }
    for (const LotRef& r : s_.city.refuge_lots) {
      if (r == l) {
        return true;
      }
    }
    return false;
  }

  double lot_side_m() const {
    const CityParams& c = s_.city;
    const double inner = c.block_pitch_m - c.street_width_m;
    return std::min(inner / std::max(1, c.lots_x), inner / std::max(1, c.lots_y));
  }

  void check_basics() { between("steps", s_.steps, 1, ScenarioLimits::kMaxSteps); }

  void check_city() {
    const CityParams& c = s_.city;
    using L = ScenarioLimits;
    between("city.blocks_x", c.blocks_x, 1, L::kMaxBlocks);
    between("city.blocks_y", c.blocks_y, 1, L::kMaxBlocks);
    between("city.lots_x", c.lots_x, 1, L::kMaxLotsPerBlock);
    between("city.lots_y", c.lots_y, 1, L::kMaxLotsPerBlock);
    if (c.blocks_x >= 1 && c.blocks_y >= 1 && c.lots_x >= 1 && c.lots_y >= 1 &&
        lot_count() > L::kMaxLots) {
      // Named after the first dimension; the others are named too, so that the message is
      // located at whichever of them the file wrote.
      fail("city.blocks_x: ", c.blocks_x, " x ", c.blocks_y, " blocks (city.blocks_y) of ",
           c.lots_x, " x ", c.lots_y, " lots (city.lots_x, city.lots_y) make ", lot_count(),
           " lots; at most ", L::kMaxLots, " are allowed");
    }
    positive("city.block_pitch_m", c.block_pitch_m);
    non_negative("city.street_width_m", c.street_width_m);
    if (c.street_width_m >= c.block_pitch_m) {
      fail("city.street_width_m: ", c.street_width_m, " must be less than city.block_pitch_m (",
           c.block_pitch_m, ")");
    }
    const double lot = lot_side_m();
    if (c.generate) {
      positive("city.min_side_m", c.min_side_m);
      if (c.max_side_m < c.min_side_m) {
        fail("city.max_side_m: ", c.max_side_m, " must be at least city.min_side_m (", c.min_side_m,
             ")");
      }
      if (c.max_side_m > lot) {
        fail("city.max_side_m: ", c.max_side_m, " m does not fit in a ", lot, " m lot");
      }
      at_least("city.min_floors", c.min_floors, 1);
      if (c.max_floors < c.min_floors) {
        fail("city.max_floors: ", c.max_floors, " must be at least city.min_floors (", c.min_floors,
             ")");
      }
      share("city.wood_share", c.wood_share);
      share("city.steel_share", c.steel_share);
      if (c.wood_share + c.steel_share > 1.0 + 1e-12) {
        fail("city.wood_share + city.steel_share: ", c.wood_share + c.steel_share,
             " must not exceed 1 (the rest is concrete)");
      }
      share("city.high_importance_share", c.high_importance_share);
      at_least("city.high_importance", c.high_importance, 1);
      share("city.damaged_share", c.damaged_share);
    } else if (c.buildings.empty()) {
      fail(
          "city.buildings: the list is empty and city.generate is false, so the city would have "
          "no buildings");
    }
    at_least("city.refuge_count", c.refuge_count, 0);
    if (grid_ok()) {
      const long long lots = lot_count();
      if (c.generate && c.refuge_lots.empty() && c.refuge_count > lots) {
        fail("city.refuge_count: ", c.refuge_count, " refuges do not fit in ", lots, " lots");
      }
    }
    for (std::size_t i = 0; i < c.refuge_lots.size(); ++i) {
      const std::string field = "city.refuge_lots[" + std::to_string(i) + "]";
      if (check_lot(field, c.refuge_lots[i]) && !has_building(c.refuge_lots[i])) {
        fail(field, ": ", describe(c.refuge_lots[i]), " has no building");
      }
    }
    std::set<LotRef> seen;
    for (std::size_t i = 0; i < c.buildings.size(); ++i) {
      const BuildingSpec& b = c.buildings[i];
      const std::string field = "city.buildings[" + std::to_string(i) + "]";
      if (check_lot(field + ".lot", b.lot) && !seen.insert(b.lot).second) {
        fail(field + ".lot: ", describe(b.lot), " is given twice");
      }
      positive(field + ".ground_area_m2", b.ground_area_m2);
      if (b.ground_area_m2 > 0.0 && std::sqrt(b.ground_area_m2) > lot) {
        fail(field, ".ground_area_m2: ", b.ground_area_m2, " m2 (a square of ",
             std::sqrt(b.ground_area_m2), " m) does not fit in a ", lot, " m lot");
      }
      at_least(field + ".floors", b.floors, 1);
      at_least(field + ".importance", b.importance, 1);
      if (b.brokenness < 0 || b.brokenness > 100) {
        fail(field, ".brokenness: ", b.brokenness, " must be between 0 and 100");
      }
      if (b.burn_rate) {
        positive(field + ".burn_rate", *b.burn_rate);
      }
    }
  }

  void check_material(const std::string& field, const MaterialProperties& m) {
    positive(field + ".heat_capacity", m.heat_capacity);
    positive(field + ".fuel_density", m.fuel_density);
    positive(field + ".ignition_point", m.ignition_point);
  }

  void check_fire() {
    const FireParams& f = s_.fire;
    check_material("fire.wood", f.wood);
    check_material("fire.steel", f.steel);
    check_material("fire.concrete", f.concrete);
    positive("fire.floor_height_m", f.floor_height_m);
    positive("fire.burn_rate_mean", f.burn_rate_mean);
    non_negative("fire.burn_rate_sd", f.burn_rate_sd);
    share("fire.min_burn_fraction", f.min_burn_fraction);
    if (f.ignition_energy_factor < 1.0) {
      fail("fire.ignition_energy_factor: ", f.ignition_energy_factor,
           " must be at least 1, or an ignited building would not be at its ignition point");
    }
    non_negative("fire.water_cooling_per_litre", f.water_cooling_per_litre);
    share("fire.gamma", f.gamma);
    non_negative("fire.air_loss_coefficient", f.air_loss_coefficient);
    non_negative("fire.radiation_coefficient", f.radiation_coefficient);
    non_negative("fire.radiation_range_m", f.radiation_range_m);
    share("fire.max_radiated_share", f.max_radiated_share);
    positive("fire.ambient_temperature_k", f.ambient_temperature_k);
  }

  void check_units() {
    const UnitParams& u = s_.units;
    at_least("units.tank_capacity", u.tank_capacity, 0);
    at_least("units.max_water_per_step", u.max_water_per_step, 0);
    non_negative("units.extinguish_range_m", u.extinguish_range_m);
    at_least("units.refill_per_step", u.refill_per_step, 1);
    positive("units.brigade_speed_m", u.brigade_speed_m);
    positive("units.robot_speed_m", u.robot_speed_m);
    positive("units.paramedic_speed_m", u.paramedic_speed_m);
    non_negative("units.view_range_m", u.view_range_m);
    non_negative("units.fire_visibility_growth_m", u.fire_visibility_growth_m);
    at_least("units.search_steps", u.search_steps, 1);
    at_least("units.rescue_per_step", u.rescue_per_step, 1);
    positive("units.capability_distance_scale_m", u.capability_distance_scale_m);
    const double reach = farthest_entrance_m();
    if (reach > u.extinguish_range_m) {
      // A derived value: the causes are named, so that the message is located at the one the
      // file wrote when it did not write the range itself.
      fail("units.extinguish_range_m: ", u.extinguish_range_m, " m is less than the ", reach,
           " m from a lot's centre to its entrance (made by city.block_pitch_m, "
           "city.street_width_m, city.lots_x and city.lots_y), so brigades could not reach every "
           "fire");
    }
  }

  // The largest distance from a lot's centre to the closest corner of its block (its entrance).
  double farthest_entrance_m() const {
    const CityParams& c = s_.city;
    if (!grid_ok() || !(c.block_pitch_m > c.street_width_m)) {
      return 0.0;
    }
    const double lot_w = (c.block_pitch_m - c.street_width_m) / c.lots_x;
    const double lot_h = (c.block_pitch_m - c.street_width_m) / c.lots_y;
    double worst = 0.0;
    for (int lx = 0; lx < c.lots_x; ++lx) {
      for (int ly = 0; ly < c.lots_y; ++ly) {
        const double ox = c.street_width_m / 2 + (lx + 0.5) * lot_w;
        const double oy = c.street_width_m / 2 + (ly + 0.5) * lot_h;
        worst = std::max(worst, std::hypot(std::min(ox, c.block_pitch_m - ox),
                                           std::min(oy, c.block_pitch_m - oy)));
      }
    }
    return worst;
  }

  void check_buriedness(const std::string& field, const BuriednessTable& t) {
    at_least(field + ".slight", t.slight, 0);
    at_least(field + ".moderate", t.moderate, 0);
    at_least(field + ".severe", t.severe, 0);
    at_least(field + ".destroyed", t.destroyed, 0);
  }

  void check_civilians() {
    const CivilianParams& c = s_.civilians;
    between("civilians.count", c.count, 0, ScenarioLimits::kMaxCivilians);
    if (c.listed.size() > static_cast<std::size_t>(ScenarioLimits::kMaxCivilians)) {
      fail("civilians.listed: ", c.listed.size(), " listed civilians; at most ",
           ScenarioLimits::kMaxCivilians, " are allowed");
    }
    at_least("civilians.max_hp", c.max_hp, 1);
    at_least("civilians.initial_damage_min", c.initial_damage_min, 0);
    if (c.initial_damage_max < c.initial_damage_min) {
      fail("civilians.initial_damage_max: ", c.initial_damage_max,
           " must be at least civilians.initial_damage_min (", c.initial_damage_min, ")");
    }
    non_negative("civilians.damage_sd", c.damage_sd);
    at_least("civilians.fire_damage", c.fire_damage, 0);
    check_buriedness("civilians.wood", c.wood);
    check_buriedness("civilians.steel", c.steel);
    check_buriedness("civilians.concrete", c.concrete);
    if (c.count > 0 && !damaged_building_possible()) {
      fail("civilians.count: ", c.count,
           " civilians need damaged buildings (brokenness >= 25) to be trapped in, and this city "
           "has none");
    }
    for (std::size_t i = 0; i < c.listed.size(); ++i) {
      const CivilianSpec& civ = c.listed[i];
      const std::string field = "civilians.listed[" + std::to_string(i) + "]";
      if (check_lot(field + ".lot", civ.lot)) {
        if (!has_building(civ.lot)) {
          fail(field, ".lot: ", describe(civ.lot), " has no building");
        } else if (is_listed_refuge(civ.lot)) {
          fail(field, ".lot: ", describe(civ.lot), " is a refuge; civilians are trapped elsewhere");
        }
      }
      if (civ.hp < 1 || civ.hp > c.max_hp) {
        fail(field, ".hp: ", civ.hp, " must be between 1 and civilians.max_hp (", c.max_hp, ")");
      }
      at_least(field + ".damage", civ.damage, 0);
      if (civ.buriedness) {
        at_least(field + ".buriedness", *civ.buriedness, 0);
      }
    }
  }

  bool damaged_building_possible() const {
    const CityParams& c = s_.city;
    if (c.generate && c.damaged_share > 0.0) {
      return true;
    }
    for (const BuildingSpec& b : c.buildings) {
      if (b.brokenness >= 25 && !b.refuge) {
        return true;
      }
    }
    return false;
  }

  void check_team() {
    const TeamComposition& t = s_.team;
    between("team.brigades", t.brigades, 0, ScenarioLimits::kMaxBrigades);
    between("team.robots", t.robots, 0, ScenarioLimits::kMaxRobots);
    between("team.paramedics", t.paramedics, 0, ScenarioLimits::kMaxParamedics);
    std::set<std::string> seen;
    for (std::size_t i = 0; i < t.starts.size(); ++i) {
      const StartPosition& p = t.starts[i];
      const std::string field = "team.starts[" + std::to_string(i) + "]";
      if (!unit_exists(p.unit)) {
        fail(field, ".unit: no unit is named '", p.unit, "' (the team has ", t.brigades,
             " brigades, ", t.robots, " robots and ", t.paramedics, " paramedics)");
      } else if (!seen.insert(p.unit).second) {
        fail(field, ".unit: '", p.unit, "' is given a start twice");
      }
      if (grid_ok() &&
          (p.at.x < 0 || p.at.x > s_.city.blocks_x || p.at.y < 0 || p.at.y > s_.city.blocks_y)) {
        fail(field, ".at: intersection (", p.at.x, ", ", p.at.y,
             ") is outside the city's intersections (0, 0) to (", s_.city.blocks_x, ", ",
             s_.city.blocks_y, ")");
      }
    }
  }

  bool unit_exists(const std::string& name) const { return team_has_unit(s_.team, name); }

  void check_ignitions() {
    for (std::size_t i = 0; i < s_.ignitions.size(); ++i) {
      const Ignition& ig = s_.ignitions[i];
      const std::string field = "ignitions[" + std::to_string(i) + "]";
      at_least(field + ".step", ig.step, 0);
      if (check_lot(field + ".lot", ig.lot)) {
        if (!has_building(ig.lot)) {
          fail(field, ".lot: ", describe(ig.lot), " has no building to set on fire");
        } else if (is_listed_refuge(ig.lot)) {
          fail(field, ".lot: ", describe(ig.lot), " is a refuge, and refuges do not burn");
        }
      }
    }
  }

  void check_breakdowns() {
    for (std::size_t i = 0; i < s_.breakdowns.size(); ++i) {
      const Breakdown& b = s_.breakdowns[i];
      const std::string field = "breakdowns[" + std::to_string(i) + "]";
      at_least(field + ".step", b.step, 0);
      if (!unit_exists(b.unit)) {
        fail(field, ".unit: no unit is named '", b.unit, "'");
      }
    }
  }

  const Scenario& s_;
  std::vector<std::string> errors_;
};

}  // namespace

std::vector<std::string> validate(const Scenario& scenario) {
  return Checker(scenario).run();
}

}  // namespace rapteam::rescue
