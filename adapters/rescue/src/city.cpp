#include "rapteam/rescue/city.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

namespace rapteam::rescue {
namespace {

const MaterialProperties& properties_of(const FireParams& fire, Material m) {
  switch (m) {
    case Material::Wood:
      return fire.wood;
    case Material::Steel:
      return fire.steel;
    case Material::Concrete:
      return fire.concrete;
  }
  return fire.wood;
}

// What the generator draws for one lot. Every lot draws the same numbers in the same order
// whether or not a BuildingSpec overrides it, so that overriding one lot leaves the rest of the
// city unchanged.
struct Draw {
  double side_m;
  int floors;
  Material material;
  int importance;
  int brokenness;
  double burn_rate;
};

Draw draw_lot(const CityParams& c, const FireParams& f, Rng& rng) {
  Draw d{};
  d.side_m = rng.uniform(c.min_side_m, c.max_side_m);
  d.floors = rng.uniform_int(c.min_floors, c.max_floors);
  const double m = rng.uniform01();
  d.material = m < c.wood_share                   ? Material::Wood
               : m < c.wood_share + c.steel_share ? Material::Steel
                                                  : Material::Concrete;
  d.importance = rng.bernoulli(c.high_importance_share) ? c.high_importance : 1;
  const bool damaged = rng.bernoulli(c.damaged_share);
  const int brokenness = rng.uniform_int(25, 100);
  d.brokenness = damaged ? brokenness : 0;
  // A Gaussian burn rate can come out at or below zero, and such a building would never burn.
  d.burn_rate = std::max(rng.gaussian(f.burn_rate_mean, f.burn_rate_sd), 0.01);
  return d;
}

}  // namespace

City City::build(const Scenario& scenario, Rng& rng) {
  if (const auto errors = validate(scenario); !errors.empty()) {
    std::ostringstream out;
    out << "invalid scenario '" << scenario.name << "':";
    for (const std::string& e : errors) {
      out << "\n  " << e;
    }
    throw std::invalid_argument(out.str());
  }
  City city;
  city.params_ = scenario.city;
  city.roads_ =
      RoadGraph::grid(scenario.city.blocks_x, scenario.city.blocks_y, scenario.city.block_pitch_m);
  city.place_buildings(scenario, rng);
  city.link_entrances();
  city.link_radiation(scenario.fire);
  return city;
}

std::size_t City::lot_count() const {
  const auto z = [](int v) { return static_cast<std::size_t>(v); };
  return z(params_.blocks_x) * z(params_.blocks_y) * z(params_.lots_x) * z(params_.lots_y);
}

std::size_t City::lot_index(LotRef l) const {
  const auto z = [](int v) { return static_cast<std::size_t>(v); };
  return ((z(l.block_y) * z(params_.blocks_x) + z(l.block_x)) * z(params_.lots_y) + z(l.lot_y)) *
             z(params_.lots_x) +
         z(l.lot_x);
}

double City::width_m() const {
  return params_.blocks_x * params_.block_pitch_m;
}
double City::height_m() const {
  return params_.blocks_y * params_.block_pitch_m;
}

std::optional<BuildingId> City::building_at(LotRef l) const {
  const CityParams& c = params_;
  if (l.block_x < 0 || l.block_x >= c.blocks_x || l.block_y < 0 || l.block_y >= c.blocks_y ||
      l.lot_x < 0 || l.lot_x >= c.lots_x || l.lot_y < 0 || l.lot_y >= c.lots_y) {
    return std::nullopt;
  }
  const BuildingId id = lot_to_building_[lot_index(l)];
  if (id == kNone) {
    return std::nullopt;
  }
  return id;
}

std::span<const BuildingId> City::buildings_entered_at(NodeId node) const {
  const auto n = static_cast<std::size_t>(node);
  return std::span<const BuildingId>(entrance_buildings_)
      .subspan(static_cast<std::size_t>(entrance_offsets_[n]),
               static_cast<std::size_t>(entrance_offsets_[n + 1] - entrance_offsets_[n]));
}

std::span<const RadiationLink> City::radiation_links(BuildingId id) const {
  const auto n = static_cast<std::size_t>(id);
  return std::span<const RadiationLink>(radiation_links_)
      .subspan(static_cast<std::size_t>(radiation_offsets_[n]),
               static_cast<std::size_t>(radiation_offsets_[n + 1] - radiation_offsets_[n]));
}

void City::place_buildings(const Scenario& scenario, Rng& rng) {
  const CityParams& c = params_;
  const FireParams& f = scenario.fire;
  std::map<LotRef, const BuildingSpec*> specs;
  for (const BuildingSpec& b : c.buildings) {
    specs[b.lot] = &b;
  }
  const double inner = c.block_pitch_m - c.street_width_m;
  const double lot_w = inner / c.lots_x;
  const double lot_h = inner / c.lots_y;
  lot_to_building_.assign(lot_count(), kNone);

  for (int by = 0; by < c.blocks_y; ++by) {
    for (int bx = 0; bx < c.blocks_x; ++bx) {
      for (int ly = 0; ly < c.lots_y; ++ly) {
        for (int lx = 0; lx < c.lots_x; ++lx) {
          const LotRef lot{bx, by, lx, ly};
          const auto spec_it = specs.find(lot);
          const BuildingSpec* spec = spec_it == specs.end() ? nullptr : spec_it->second;
          if (!c.generate && spec == nullptr) {
            continue;
          }
          const Draw d = draw_lot(c, f, rng);
          Building b;
          b.id = static_cast<BuildingId>(buildings_.size());
          b.lot = lot;
          b.centre = Point{bx * c.block_pitch_m + c.street_width_m / 2 + (lx + 0.5) * lot_w,
                           by * c.block_pitch_m + c.street_width_m / 2 + (ly + 0.5) * lot_h};
          if (spec != nullptr) {
            b.ground_area_m2 = spec->ground_area_m2;
            b.side_m = std::sqrt(spec->ground_area_m2);
            b.floors = spec->floors;
            b.material = spec->material;
            b.importance = spec->importance;
            b.brokenness = spec->brokenness;
            b.refuge = spec->refuge;
            b.burn_rate = spec->burn_rate.value_or(d.burn_rate);
          } else {
            b.side_m = d.side_m;
            b.ground_area_m2 = d.side_m * d.side_m;
            b.floors = d.floors;
            b.material = d.material;
            b.importance = d.importance;
            b.brokenness = d.brokenness;
            b.burn_rate = d.burn_rate;
          }
          lot_to_building_[lot_index(lot)] = b.id;
          buildings_.push_back(b);
        }
      }
    }
  }

  // Refuges: listed ones; otherwise, in a generated city, refuge_count random buildings that are
  // not ignited and hold no listed civilian. Drawn lot by lot among all buildings (redrawing
  // excluded ones), so that changing the exclusions moves only the refuges that hit them.
  std::set<BuildingId> refuges;
  for (const Building& b : buildings_) {
    if (b.refuge) {
      refuges.insert(b.id);
    }
  }
  for (const LotRef& l : c.refuge_lots) {
    refuges.insert(*building_at(l));
  }
  if (refuges.empty() && c.generate && c.refuge_count > 0) {
    std::set<BuildingId> excluded;
    for (const Ignition& ig : scenario.ignitions) {
      excluded.insert(*building_at(ig.lot));
    }
    for (const CivilianSpec& civ : scenario.civilians.listed) {
      excluded.insert(*building_at(civ.lot));
    }
    const auto candidates = buildings_.size() - excluded.size();
    const auto wanted = std::min(candidates, static_cast<std::size_t>(c.refuge_count));
    while (refuges.size() < wanted) {
      const BuildingId id = rng.uniform_int(0, static_cast<int>(buildings_.size()) - 1);
      if (!excluded.contains(id)) {
        refuges.insert(id);
      }
    }
  }
  for (const BuildingId id : refuges) {
    Building& b = buildings_[static_cast<std::size_t>(id)];
    b.refuge = true;
    b.brokenness = 0;  // a refuge is a safe place
  }
  refuges_.assign(refuges.begin(), refuges.end());

  for (Building& b : buildings_) {
    const MaterialProperties& m = properties_of(f, b.material);
    b.volume_m3 = b.ground_area_m2 * b.floors * f.floor_height_m;
    b.wall_area_m2 = 4.0 * b.side_m * b.floors * f.floor_height_m;
    b.heat_capacity = b.volume_m3 * m.heat_capacity;
    b.initial_fuel = b.volume_m3 * m.fuel_density;
    b.ignition_point = m.ignition_point;
    // The entrance is the corner of the block closest to the building (ties: lowest node id).
    NodeId best = kNone;
    double best_d = 0.0;
    for (int dy = 0; dy <= 1; ++dy) {
      for (int dx = 0; dx <= 1; ++dx) {
        const NodeId n = roads_.intersection({b.lot.block_x + dx, b.lot.block_y + dy});
        const double d = distance(roads_.position(n), b.centre);
        if (best == kNone || d < best_d - 1e-9 || (std::abs(d - best_d) <= 1e-9 && n < best)) {
          best = n;
          best_d = d;
        }
      }
    }
    b.entrance = best;
  }
}

void City::link_entrances() {
  const auto nodes = static_cast<std::size_t>(roads_.node_count());
  entrance_offsets_.assign(nodes + 1, 0);
  for (const Building& b : buildings_) {
    ++entrance_offsets_[static_cast<std::size_t>(b.entrance) + 1];
  }
  for (std::size_t i = 0; i < nodes; ++i) {
    entrance_offsets_[i + 1] += entrance_offsets_[i];
  }
  entrance_buildings_.assign(buildings_.size(), kNone);
  std::vector<std::int32_t> fill(entrance_offsets_.begin(), entrance_offsets_.end() - 1);
  for (const Building& b : buildings_) {  // in id order, so each list is sorted
    entrance_buildings_[static_cast<std::size_t>(fill[static_cast<std::size_t>(b.entrance)]++)] =
        b.id;
  }
}

void City::link_radiation(const FireParams& fire) {
  const CityParams& c = params_;
  // Buildings by block, so that neighbours are looked for only in nearby blocks.
  std::vector<std::vector<BuildingId>> by_block(static_cast<std::size_t>(c.blocks_x) *
                                                static_cast<std::size_t>(c.blocks_y));
  for (const Building& b : buildings_) {
    by_block[static_cast<std::size_t>(b.lot.block_y * c.blocks_x + b.lot.block_x)].push_back(b.id);
  }
  const int reach = static_cast<int>(std::ceil(fire.radiation_range_m / c.block_pitch_m)) + 1;
  radiation_offsets_.assign(buildings_.size() + 1, 0);
  radiation_links_.clear();
  std::vector<RadiationLink> links;
  for (const Building& from : buildings_) {
    links.clear();
    if (from.inflammable()) {
      for (int by = std::max(0, from.lot.block_y - reach);
           by <= std::min(c.blocks_y - 1, from.lot.block_y + reach); ++by) {
        for (int bx = std::max(0, from.lot.block_x - reach);
             bx <= std::min(c.blocks_x - 1, from.lot.block_x + reach); ++bx) {
          for (const BuildingId id : by_block[static_cast<std::size_t>(by * c.blocks_x + bx)]) {
            const Building& to = buildings_[static_cast<std::size_t>(id)];
            const double d = distance(from.centre, to.centre);
            if (id == from.id || !to.inflammable() || d > fire.radiation_range_m || d <= 0.0) {
              continue;
            }
            // The share of rays from `from` that hit `to`: the angle `to` subtends, over a full
            // turn (RCRS traces rays from the walls; this is its flat, unoccluded estimate).
            const double angle = 2.0 * std::atan(to.side_m / (2.0 * d));
            links.push_back(RadiationLink{id, angle / (2.0 * std::numbers::pi)});
          }
        }
      }
      std::sort(links.begin(), links.end(),
                [](const RadiationLink& a, const RadiationLink& b) { return a.to < b.to; });
      double total = 0.0;
      for (const RadiationLink& l : links) {
        total += l.share;
      }
      if (total > fire.max_radiated_share && total > 0.0) {
        for (RadiationLink& l : links) {
          l.share *= fire.max_radiated_share / total;
        }
      }
    }
    radiation_links_.insert(radiation_links_.end(), links.begin(), links.end());
    radiation_offsets_[static_cast<std::size_t>(from.id) + 1] =
        static_cast<std::int32_t>(radiation_links_.size());
  }
}

}  // namespace rapteam::rescue
