#pragma once

#include <optional>
#include <span>
#include <vector>

#include "rapteam/rescue/fire_state.hpp"
#include "rapteam/rescue/geometry.hpp"
#include "rapteam/rescue/ids.hpp"
#include "rapteam/rescue/rng.hpp"
#include "rapteam/rescue/road_graph.hpp"
#include "rapteam/rescue/scenario.hpp"

namespace rapteam::rescue {

/// A building and its fixed thermal constants (derived once from its size and material, as the
/// ResQ fire simulator does in Building.initialize()).
struct Building {
  BuildingId id = kNone;
  LotRef lot;
  Point centre;
  double side_m = 0.0;  ///< square footprint
  double ground_area_m2 = 0.0;
  int floors = 1;
  Material material = Material::Wood;
  int importance = 1;
  int brokenness = 0;
  bool refuge = false;
  NodeId entrance = kNone;  ///< the block corner closest to the building: where units stand

  // Thermal constants (see docs/rescue-simulator.md, "Fire").
  double volume_m3 = 0.0;      ///< ground area x floors x floor height
  double wall_area_m2 = 0.0;   ///< perimeter x floors x floor height
  double heat_capacity = 0.0;  ///< volume x material heat capacity
  double initial_fuel = 0.0;   ///< volume x material fuel density
  double ignition_point = 0.0;
  double burn_rate = 0.0;

  /// Floor area (ground area x floors): RCRS's "total area", the weight in both scores.
  double floor_area_m2() const { return ground_area_m2 * floors; }
  /// Refuges never burn (RCRS refuge_inflammable: false).
  bool inflammable() const { return !refuge; }
};

/// A share of one building's radiation that reaches another.
struct RadiationLink {
  BuildingId to = kNone;
  double share = 0.0;
};

/// The city: buildings on a grid of blocks, the streets around them, and which buildings
/// exchange heat. Immutable after construction; the fire, the units and the civilians live in
/// Simulation.
class City {
 public:
  /// Builds the city of a scenario (validate() it first: this throws std::invalid_argument on an
  /// invalid one). Randomness (sizes, materials, damage, burn rates, refuges) comes from `rng`
  /// only.
  static City build(const Scenario& scenario, Rng& rng);

  const CityParams& params() const { return params_; }
  std::span<const Building> buildings() const { return buildings_; }
  const Building& building(BuildingId id) const { return buildings_[static_cast<std::size_t>(id)]; }
  int building_count() const { return static_cast<int>(buildings_.size()); }
  const RoadGraph& roads() const { return roads_; }
  /// Refuges, in increasing id order.
  std::span<const BuildingId> refuges() const { return refuges_; }

  /// The building on a lot, if any.
  std::optional<BuildingId> building_at(LotRef lot) const;
  /// The buildings whose entrance is this intersection (at most one per adjacent block).
  std::span<const BuildingId> buildings_entered_at(NodeId node) const;
  /// Where heat radiated by a building goes (the rest is lost to the open air).
  std::span<const RadiationLink> radiation_links(BuildingId id) const;

  /// Width (east-west) and height (north-south) of the city in metres.
  double width_m() const;
  double height_m() const;
  /// Number of lots (built or not); computed in std::size_t, which no valid city can overflow
  /// (validate() bounds it by ScenarioLimits::kMaxLots).
  std::size_t lot_count() const;
  /// Dense index of a lot, for per-lot tables; requires the lot to be inside the city.
  std::size_t lot_index(LotRef lot) const;

 private:
  City() = default;
  void place_buildings(const Scenario& scenario, Rng& rng);
  void link_entrances();
  void link_radiation(const FireParams& fire);

  CityParams params_;
  RoadGraph roads_;
  std::vector<Building> buildings_;
  std::vector<BuildingId> lot_to_building_;
  std::vector<BuildingId> refuges_;
  std::vector<std::int32_t> entrance_offsets_;  // CSR node -> buildings entered there
  std::vector<BuildingId> entrance_buildings_;
  std::vector<std::int32_t> radiation_offsets_;  // CSR building -> radiation links
  std::vector<RadiationLink> radiation_links_;
};

}  // namespace rapteam::rescue
