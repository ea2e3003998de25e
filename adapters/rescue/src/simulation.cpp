#include "rapteam/rescue/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rapteam::rescue {
namespace {

const BuriednessTable& buriedness_table(const CivilianParams& p, Material m) {
  switch (m) {
    case Material::Wood:
      return p.wood;
    case Material::Steel:
      return p.steel;
    case Material::Concrete:
      return p.concrete;
  }
  return p.wood;
}

// RCRS MiscSimulator: buriedness by construction type and by how badly the building is broken
// (25, 50, 75, 100: slight, moderate, severe, destroyed).
int buriedness_for(const CivilianParams& p, const Building& b) {
  const BuriednessTable& t = buriedness_table(p, b.material);
  if (b.brokenness >= 100) {
    return t.destroyed;
  }
  if (b.brokenness >= 75) {
    return t.severe;
  }
  if (b.brokenness >= 50) {
    return t.moderate;
  }
  if (b.brokenness >= 25) {
    return t.slight;
  }
  return 0;
}

}  // namespace

Simulation::Simulation(Scenario scenario) : Simulation(scenario, Rng(scenario.seed)) {}

Simulation::Simulation(Scenario scenario, Rng rng)
    : scenario_(std::move(scenario)), rng_(rng), city_(City::build(scenario_, rng_)) {
  fires_ = initial_fire_state(city_);
  civilians_in_.resize(static_cast<std::size_t>(city_.building_count()));
  place_units(rng_);
  place_civilians(rng_);
  refresh_fire_list();
  record_score();
}

void Simulation::place_units(Rng& rng) {
  const auto add = [&](UnitKind kind, int count) {
    for (int n = 1; n <= count; ++n) {
      Unit u;
      u.id = static_cast<UnitId>(units_.size());
      u.kind = kind;
      u.name = std::string(unit_name_prefix(kind)) + "-" + std::to_string(n);
      // Drawn for every unit, listed start or not, so that listing one start moves no other unit.
      u.node = rng.uniform_int(0, city_.roads().node_count() - 1);
      for (const StartPosition& s : scenario_.team.starts) {
        if (s.unit == u.name) {
          u.node = city_.roads().intersection(s.at);
        }
      }
      if (kind == UnitKind::FireBrigade) {
        u.water = scenario_.units.tank_capacity;
      }
      units_.push_back(std::move(u));
    }
  };
  add(UnitKind::FireBrigade, scenario_.team.brigades);
  add(UnitKind::SearchRobot, scenario_.team.robots);
  add(UnitKind::Paramedic, scenario_.team.paramedics);
}

void Simulation::place_civilians(Rng& rng) {
  const CivilianParams& p = scenario_.civilians;
  const auto add = [&](BuildingId building, int hp, int damage, int buriedness) {
    Civilian c;
    c.id = static_cast<CivilianId>(civilians_.size());
    c.building = building;
    c.hp = hp;
    c.damage = damage;
    c.buriedness = buriedness;
    civilians_in_[static_cast<std::size_t>(building)].push_back(c.id);
    civilians_.push_back(c);
  };
  for (const CivilianSpec& spec : p.listed) {
    const BuildingId b = *city_.building_at(spec.lot);
    add(b, spec.hp, spec.damage, spec.buriedness.value_or(buriedness_for(p, city_.building(b))));
  }
  std::vector<BuildingId> damaged;
  for (const Building& b : city_.buildings()) {
    if (b.brokenness >= 25 && !b.refuge) {
      damaged.push_back(b.id);
    }
  }
  if (damaged.empty()) {
    return;  // validate() only lets this happen without random civilians
  }
  for (int i = 0; i < p.count; ++i) {
    const BuildingId b =
        damaged[static_cast<std::size_t>(rng.uniform_int(0, static_cast<int>(damaged.size()) - 1))];
    const int damage = rng.uniform_int(p.initial_damage_min, p.initial_damage_max);
    add(b, p.max_hp, damage, buriedness_for(p, city_.building(b)));
  }
}

std::optional<UnitId> Simulation::find_unit(std::string_view name) const {
  for (const Unit& u : units_) {
    if (u.name == name) {
      return u.id;
    }
  }
  return std::nullopt;
}

Point Simulation::position(UnitId id) const {
  const Unit& u = unit(id);
  const Point at = city_.roads().position(u.node);
  if (u.prev == kNone) {
    return at;
  }
  const Point from = city_.roads().position(u.prev);
  const double length = distance(from, at);
  const double t = length > 0.0 ? u.remaining_m / length : 0.0;
  return Point{at.x + (from.x - at.x) * t, at.y + (from.y - at.y) * t};
}

double Simulation::temperature(BuildingId id) const {
  return fire(id).temperature(city_.building(id));
}

void Simulation::step() {
  events_.clear();
  // Events raised between steps (orders replaced, breakdowns, repairs) are reported with the step
  // in which they take effect.
  for (Event e : pending_events_) {
    e.step = steps_done_;
    events_.push_back(e);
  }
  pending_events_.clear();
  in_step_ = true;
  apply_breakdowns();
  apply_ignitions();
  run_units();
  fire_model_.step(city_, scenario_.fire, fires_, steps_done_);
  for (const FireStateChange& c : fire_model_.changed()) {
    events_.push_back(Event{.step = steps_done_,
                            .kind = EventKind::FireStateChanged,
                            .building = c.building,
                            .from = c.from,
                            .to = c.to});
  }
  run_civilians();
  end_finished_orders();
  refresh_fire_list();
  in_step_ = false;
  ++steps_done_;
  record_score();
}

void Simulation::run_to_end() {
  while (!finished()) {
    step();
  }
}

void Simulation::apply_breakdowns() {
  for (const Breakdown& b : scenario_.breakdowns) {
    if (b.step == steps_done_) {
      break_down(*find_unit(b.unit));
    }
  }
}

void Simulation::apply_ignitions() {
  for (const Ignition& ig : scenario_.ignitions) {
    if (ig.step != steps_done_) {
      continue;
    }
    const BuildingId id = *city_.building_at(ig.lot);
    BuildingFire& f = fires_[static_cast<std::size_t>(id)];
    const FireState before = f.state;
    if (ignite(city_.building(id), f, scenario_.fire, steps_done_)) {
      events_.push_back(Event{.step = steps_done_, .kind = EventKind::Ignited, .building = id});
      events_.push_back(Event{.step = steps_done_,
                              .kind = EventKind::FireStateChanged,
                              .building = id,
                              .from = before,
                              .to = f.state});
    }
  }
}

void Simulation::run_civilians() {
  const CivilianParams& p = scenario_.civilians;
  for (Civilian& c : civilians_) {
    if (!c.alive() || c.rescued) {
      continue;
    }
    // RCRS MiscSimulator.updateHealth(): damage grows with burial and fire; health drops by it.
    if (c.buriedness > 0) {
      const double grow = rng_.gaussian(p.damage_mean, p.damage_sd) * c.buriedness;
      c.damage += std::max(0, static_cast<int>(grow));
    }
    if (is_on_fire(fires_[static_cast<std::size_t>(c.building)].state)) {
      c.damage += p.fire_damage;
    }
    c.hp = std::max(0, c.hp - c.damage);
    if (!c.alive()) {
      c.died_step = steps_done_;
      events_.push_back(Event{.step = steps_done_,
                              .kind = EventKind::CivilianDied,
                              .building = c.building,
                              .civilian = c.id});
    }
  }
}

void Simulation::refresh_fire_list() {
  on_fire_.clear();
  for (const Building& b : city_.buildings()) {
    if (is_on_fire(fires_[static_cast<std::size_t>(b.id)].state)) {
      on_fire_.push_back(b.id);
    }
  }
}

void Simulation::record_score() {
  score_buildings_.clear();
  for (const Building& b : city_.buildings()) {
    score_buildings_.push_back(
        {b.floor_area_m2(), b.importance, fires_[static_cast<std::size_t>(b.id)].state});
  }
  score_civilians_.clear();
  int rescued = 0;
  for (const Civilian& c : civilians_) {
    score_civilians_.push_back({c.hp});
    rescued += c.rescued && c.alive() ? 1 : 0;
  }
  ScoreSample s;
  s.step = steps_done_;
  s.destroyed_share = destroyed_share(score_buildings_);
  s.building_score = building_score(score_buildings_);
  s.health = health_share(score_civilians_, scenario_.civilians.max_hp);
  s.civilians = static_cast<int>(civilians_.size());
  s.civilians_alive = civilians_alive(score_civilians_);
  s.civilians_rescued = rescued;
  s.buildings_on_fire = static_cast<int>(on_fire_.size());
  s.robocup_score = robocup_score(s.civilians_alive, s.health, s.building_score);
  history_.push_back(s);
}

// Orders and breakdowns ------------------------------------------------------------------------

OrderStatus Simulation::order(UnitId id, Order o) {
  const auto reject = [](std::string reason) { return OrderStatus{false, std::move(reason)}; };
  if (id < 0 || id >= static_cast<UnitId>(units_.size())) {
    return reject("no unit has id " + std::to_string(id));
  }
  Unit& u = units_[static_cast<std::size_t>(id)];
  if (u.broken) {
    return reject(u.name + " is broken down");
  }
  const auto valid_building = [&](BuildingId b) { return b >= 0 && b < city_.building_count(); };
  const auto must_be = [&](UnitKind kind, std::string_view what) -> std::optional<OrderStatus> {
    if (u.kind != kind) {
      return reject(u.name + " is a " + std::string(to_string(u.kind)) + "; only a " +
                    std::string(to_string(kind)) + " can " + std::string(what));
    }
    return std::nullopt;
  };
  BuildingId place = kNone;
  if (auto* m = std::get_if<order::MoveTo>(&o)) {
    if (!valid_building(m->building)) {
      return reject("no building has id " + std::to_string(m->building));
    }
    place = m->building;
  } else if (auto* e = std::get_if<order::Extinguish>(&o)) {
    if (auto r = must_be(UnitKind::FireBrigade, "extinguish")) {
      return *r;
    }
    if (!valid_building(e->building)) {
      return reject("no building has id " + std::to_string(e->building));
    }
    if (!city_.building(e->building).inflammable()) {
      return reject("building " + std::to_string(e->building) + " is a refuge and cannot burn");
    }
    if (e->water_per_step < 0) {
      return reject("water_per_step " + std::to_string(e->water_per_step) + " is negative");
    }
    place = e->building;
  } else if (auto* r = std::get_if<order::Refill>(&o)) {
    if (auto bad = must_be(UnitKind::FireBrigade, "refill")) {
      return *bad;
    }
    if (r->refuge == kNone) {
      // Resolved now, so that the brigade does not change refuge on its way.
      const auto nearest = nearest_refuge(id);
      if (!nearest) {
        return reject("the city has no refuge to refill at");
      }
      r->refuge = *nearest;
    } else if (!valid_building(r->refuge) || !city_.building(r->refuge).refuge) {
      return reject("building " + std::to_string(r->refuge) + " is not a refuge");
    }
    place = r->refuge;
  } else if (auto* s = std::get_if<order::Search>(&o)) {
    if (auto bad = must_be(UnitKind::SearchRobot, "search buildings")) {
      return *bad;
    }
    if (!valid_building(s->building)) {
      return reject("no building has id " + std::to_string(s->building));
    }
    place = s->building;
  } else if (auto* t = std::get_if<order::Treat>(&o)) {
    if (auto bad = must_be(UnitKind::Paramedic, "treat civilians")) {
      return *bad;
    }
    if (t->civilian < 0 || t->civilian >= static_cast<CivilianId>(civilians_.size())) {
      return reject("no civilian has id " + std::to_string(t->civilian));
    }
    const Civilian& c = civilians_[static_cast<std::size_t>(t->civilian)];
    if (!c.found) {
      return reject("civilian " + std::to_string(c.id) +
                    " has not been found yet: a robot must search their building first");
    }
    if (!c.alive()) {
      return reject("civilian " + std::to_string(c.id) + " is dead");
    }
    if (c.rescued) {
      return reject("civilian " + std::to_string(c.id) + " is already rescued");
    }
    place = c.building;
  }
  if (o == u.current) {
    return OrderStatus{};  // the same order again: keep its progress
  }
  if (!std::holds_alternative<order::Stop>(u.current)) {
    end_order(u, Outcome::Replaced);
  }
  u.current = o;
  u.search_progress = 0;
  if (place != kNone) {
    u.place = place;
  }
  return OrderStatus{};
}

void Simulation::end_order(Unit& u, Outcome outcome) {
  u.last_outcome = outcome;
  u.outcome_step = steps_done_;
  u.current = order::Stop{};
  u.search_progress = 0;
  Event e{.step = steps_done_, .kind = EventKind::OrderEnded, .unit = u.id, .outcome = outcome};
  if (in_step_) {
    events_.push_back(e);
  } else {
    pending_events_.push_back(e);
  }
}

void Simulation::break_down(UnitId id) {
  Unit& u = units_.at(static_cast<std::size_t>(id));
  if (u.broken) {
    return;
  }
  if (!std::holds_alternative<order::Stop>(u.current)) {
    end_order(u, Outcome::BrokeDown);
  }
  u.broken = true;
  u.activity = Activity::Broken;
  u.route.clear();
  u.route_next = 0;
  u.destination = kNone;
  const Event e{.step = steps_done_, .kind = EventKind::UnitBrokeDown, .unit = id};
  (in_step_ ? events_ : pending_events_).push_back(e);
}

void Simulation::repair(UnitId id) {
  Unit& u = units_.at(static_cast<std::size_t>(id));
  if (!u.broken) {
    return;
  }
  u.broken = false;
  u.activity = Activity::Idle;
  const Event e{.step = steps_done_, .kind = EventKind::UnitRepaired, .unit = id};
  (in_step_ ? events_ : pending_events_).push_back(e);
}

// Distances -------------------------------------------------------------------------------------

double Simulation::travel_distance_m(UnitId id, BuildingId building) const {
  const Unit& u = unit(id);
  const RoadGraph& roads = city_.roads();
  const NodeId goal = city_.building(building).entrance;
  const double ahead = u.remaining_m + roads.road_distance(u.node, goal);
  if (u.prev == kNone) {
    return ahead;
  }
  // Mid-street, the unit may also turn round and leave by the other end.
  const double length = distance(roads.position(u.prev), roads.position(u.node));
  return std::min(ahead, (length - u.remaining_m) + roads.road_distance(u.prev, goal));
}

int Simulation::travel_steps(UnitId id, BuildingId building) const {
  const UnitParams& p = scenario_.units;
  const Unit& u = unit(id);
  const double speed = u.kind == UnitKind::FireBrigade   ? p.brigade_speed_m
                       : u.kind == UnitKind::SearchRobot ? p.robot_speed_m
                                                         : p.paramedic_speed_m;
  const double d = travel_distance_m(id, building);
  return static_cast<int>(std::ceil(d / speed - 1e-9));
}

double Simulation::straight_distance_m(UnitId id, BuildingId building) const {
  return distance(position(id), city_.building(building).centre);
}

bool Simulation::in_extinguish_range(UnitId id, BuildingId building) const {
  return straight_distance_m(id, building) <= scenario_.units.extinguish_range_m + 1e-9;
}

double Simulation::distance_capability(double distance_m) const {
  return std::exp(-std::max(0.0, distance_m) / scenario_.units.capability_distance_scale_m);
}

std::optional<BuildingId> Simulation::nearest_refuge(UnitId id) const {
  std::optional<BuildingId> best;
  double best_d = 0.0;
  for (const BuildingId r : city_.refuges()) {
    const double d = travel_distance_m(id, r);
    if (!best || d < best_d) {
      best = r;
      best_d = d;
    }
  }
  return best;
}

}  // namespace rapteam::rescue
