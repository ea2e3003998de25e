#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rapteam/rescue/fire_state.hpp"

// The scenario: everything a run depends on, as plain structs with defaults. A Scenario plus its
// seed determines a run completely. Defaults and their sources are listed in
// docs/rescue-simulator.md; "RCRS" below means the RoboCup Rescue Simulation server
// (boot/config/resq-fire.cfg, misc.cfg, score.cfg and the ResQ Freiburg fire simulator).

namespace rapteam::rescue {

/// A building lot: block (block_x, block_y) of the street grid and lot (lot_x, lot_y) inside it.
/// Block (0, 0) is the south-west block.
struct LotRef {
  int block_x = 0;
  int block_y = 0;
  int lot_x = 0;
  int lot_y = 0;

  friend auto operator<=>(const LotRef&, const LotRef&) = default;
};

/// A street intersection: (0, 0) is the south-west corner of the city, (blocks_x, blocks_y) the
/// north-east one.
struct IntersectionRef {
  int x = 0;
  int y = 0;

  friend auto operator<=>(const IntersectionRef&, const IntersectionRef&) = default;
};

/// One building given by hand: overrides the generated building on its lot, or (when
/// CityParams::generate is false) is one of the only buildings of the city.
struct BuildingSpec {
  LotRef lot;
  double ground_area_m2 = 225.0;  ///< square footprint; its side must fit in the lot
  int floors = 2;
  Material material = Material::Wood;
  int importance = 1;   ///< weight in RoboCup Rescue's building score (RCRS "importance")
  int brokenness = 0;   ///< earthquake damage 0-100 (RCRS); civilians are trapped only if >= 25
  bool refuge = false;  ///< brigades refill here; refuges never burn (RCRS refuge_inflammable)
  std::optional<double> burn_rate;  ///< default: drawn from FireParams::burn_rate_mean/sd
};

/// The street grid and how its buildings are generated.
struct CityParams {
  int blocks_x = 50;  ///< issue 3: a 50 x 20 street grid
  int blocks_y = 20;
  int lots_x = 2;               ///< building lots per block, east-west
  int lots_y = 2;               ///< building lots per block, north-south
  double block_pitch_m = 50.0;  ///< distance between parallel street centre lines
  double street_width_m = 10.0;
  double min_side_m = 12.0;  ///< generated footprints are squares with a side in [min, max]
  double max_side_m = 18.0;
  int min_floors = 1;
  int max_floors = 3;
  double wood_share = 0.6;             ///< share of generated buildings made of wood
  double steel_share = 0.2;            ///< ... of steel; the rest is concrete
  double high_importance_share = 0.1;  ///< share of buildings with importance high_importance
  int high_importance = 3;
  double damaged_share = 0.15;  ///< share of buildings the earthquake damaged (brokenness 25-100)
  int refuge_count = 4;         ///< refuges placed at random lots, unless refuge lots are listed
  std::vector<LotRef> refuge_lots;
  bool generate = true;  ///< false: the city has only the buildings listed below
  std::vector<BuildingSpec> buildings;
};

/// Thermal constants of one construction type (RCRS resq-fire.cfg, per cubic metre).
struct MaterialProperties {
  double heat_capacity = 1.0;    ///< energy per m3 per degree
  double fuel_density = 1000.0;  ///< energy per m3 of building volume
  double ignition_point = 47.0;  ///< degrees above ambient at which the building burns
};

/// The fire model: RCRS's ResQ fire simulator with its air grid replaced by heat loss to ambient.
struct FireParams {
  MaterialProperties wood{1.1, 2400.0, 47.0};  ///< RCRS wooden_*
  MaterialProperties steel{1.0, 800.0, 60.0};  ///< RCRS steel_capacity/energy; ignition: 2004 cfg
  MaterialProperties concrete{1.5, 350.0, 104.0};  ///< RCRS concrete_*; ignition: 2004 cfg
  double floor_height_m = 3.0;                     ///< RCRS FLOOR_HEIGHT
  double burn_rate_mean = 0.15;         ///< RCRS burn-rate-average (per building, drawn once)
  double burn_rate_sd = 0.02;           ///< RCRS burn-rate-variance
  double min_burn_fraction = 0.005;     ///< RCRS: a burning building uses >= 0.5% of its fuel/step
  double ignition_energy_factor = 1.5;  ///< RCRS ignite(): energy = capacity * ignition * 1.5
  double water_cooling_per_litre = 50.0;  ///< RCRS water_thermal_capacity is 20; see the doc
  double gamma = 0.2;  ///< RCRS gamma: water's effect on a building that is not on fire
  double air_loss_coefficient = 0.2;  ///< energy lost to air per m2 of ground, per degree, per step
  double radiation_coefficient = 0.011;  ///< RCRS radiation_coefficient (emissivity factor)
  double radiation_range_m = 45.0;  ///< buildings closer than this (centre to centre) exchange heat
  double max_radiated_share = 0.9;  ///< cap on the share of radiation that reaches neighbours
  double ambient_temperature_k = 293.0;  ///< for radiation only; temperatures are above ambient
};

/// Vehicles, robots and people.
struct UnitParams {
  int tank_capacity = 7500;                ///< RCRS fire.tank.maximum
  int max_water_per_step = 500;            ///< RCRS fire.extinguish.max-sum
  double extinguish_range_m = 50.0;        ///< RCRS fire.extinguish.max-distance (50,000 mm)
  int refill_per_step = 1000;              ///< RCRS resq-fire.water_refill_rate (at a refuge)
  double brigade_speed_m = 400.0;          ///< per step: 24 km/h for RCRS's one-minute step
  double robot_speed_m = 100.0;            ///< a ground robot at about 1.7 m/s
  double paramedic_speed_m = 400.0;        ///< an ambulance, as fast as a brigade
  double view_range_m = 100.0;             ///< units see fires this close ...
  double fire_visibility_growth_m = 10.0;  ///< ... plus this much per step the fire has burnt
                                           ///< (RCRS 2003 fire_cognition_spredding_speed)
  int search_steps = 2;                    ///< steps a robot needs to search a building
  int rescue_per_step = 1;  ///< buriedness removed per step of treatment (RCRS AKRescue)
  double capability_distance_scale_m = 1000.0;  ///< c = exp(-d / scale), seed 003 sec. 4.1.1
};

/// Buriedness of a trapped civilian by construction type and damage (RCRS misc.cfg).
struct BuriednessTable {
  int slight = 10;     ///< brokenness 25-49
  int moderate = 20;   ///< brokenness 50-74
  int severe = 30;     ///< brokenness 75-99
  int destroyed = 40;  ///< brokenness 100
};

/// A civilian placed by hand.
struct CivilianSpec {
  LotRef lot;  ///< the building the civilian is trapped in
  int hp = 10000;
  int damage = 0;                 ///< health lost per step before burial makes it grow
  std::optional<int> buriedness;  ///< default: from the building's material and brokenness
};

/// Trapped civilians and how they lose health (RCRS misc simulator).
struct CivilianParams {
  int count = 20;  ///< civilians placed at random in damaged buildings (besides listed ones)
  std::vector<CivilianSpec> listed;
  int max_hp = 10000;  ///< RCRS HP of a healthy person; the health score divides by it
  int initial_damage_min = 0;
  int initial_damage_max = 30;
  double damage_mean = 0.02;  ///< damage += max(0, N(mean, sd) * buriedness) per step (RCRS's
  double damage_sd = 0.2;     ///< form; its 0.1 and 1 kill within 30-60 steps: see the doc)
  int fire_damage = 10;  ///< RCRS misc.damage.fire: extra damage per step in a burning building
  BuriednessTable wood{10, 20, 30, 40};
  BuriednessTable steel{15, 30, 45, 60};
  BuriednessTable concrete{20, 40, 60, 80};
};

/// A fire that starts at a given lot at a given step (before that step's physics).
struct Ignition {
  int step = 0;
  LotRef lot;
};

/// What a unit is.
enum class UnitKind : std::uint8_t { FireBrigade, SearchRobot, Paramedic };

/// A unit's starting intersection, by the unit's name ("brigade-1", "robot-2", "paramedic-1").
struct StartPosition {
  std::string unit;
  IntersectionRef at;
};

/// The team on the ground. Units are named "<kind>-<n>" (brigade-1 .. brigade-N, robot-1 ..,
/// paramedic-1 ..) and start at the listed intersection or at a random one.
struct TeamComposition {
  int brigades = 3;  ///< seed 003 Table 1: 3 or 10
  int robots = 1;
  int paramedics = 1;
  std::vector<StartPosition> starts;
};

/// A unit that breaks down at a step (it stops and ignores commands until repaired).
struct Breakdown {
  int step = 0;
  std::string unit;
};

/// The largest scenario validate() accepts: what a run on a 24 GB machine can hold and finish.
/// The command line's ranges (rapteam run/experiment --steps, --brigades, --robots,
/// --paramedics) are these same numbers, and plans/rescue/scenario.xsd states them too; see
/// docs/rescue-simulator.md, "Limits". Sizes derived from them (lots, lot indices) fit in an int.
struct ScenarioLimits {
  static constexpr int kMaxSteps = 100'000;
  static constexpr int kMaxBlocks = 1'000;          ///< per side (BlocksX, BlocksY)
  static constexpr int kMaxLotsPerBlock = 100;      ///< per side (LotsX, LotsY)
  static constexpr long long kMaxLots = 1'000'000;  ///< BlocksX x BlocksY x LotsX x LotsY
  static constexpr int kMaxBrigades = 100'000;
  static constexpr int kMaxRobots = 10'000;
  static constexpr int kMaxParamedics = 10'000;
  static constexpr int kMaxCivilians = 100'000;  ///< generated ones (Count) and listed ones
};

/// A complete scenario. Scenario files (XML) map onto this struct one to one.
struct Scenario {
  std::string name = "default";
  std::uint64_t seed = 1;
  int steps = 100;  ///< seed 003 section 5.2: 100 time steps
  CityParams city;
  FireParams fire;
  UnitParams units;
  CivilianParams civilians;
  TeamComposition team;
  std::vector<Ignition> ignitions;
  std::vector<Breakdown> breakdowns;
};

/// The embedded default scenario: the 50 x 20 city, two fires at fixed places at step 0 (seed 003
/// section 5.2: "two predetermined fire ignition locations"), 3 brigades, 1 robot, 1 paramedic,
/// 20 trapped civilians, 100 steps.
Scenario default_scenario();

/// Every problem found in a scenario, one message each naming the field ("ignitions[1].lot:
/// block (60, 3) is outside the 50 x 20 city"); empty when the scenario is valid.
std::vector<std::string> validate(const Scenario& scenario);

/// Changes the size of the team, dropping the starting positions and breakdowns of units that no
/// longer exist (so that "the default scenario with 10 brigades" or "with 1" stays valid).
void resize_team(Scenario& scenario, int brigades, int robots, int paramedics);

/// "brigade", "robot" or "paramedic": the name prefix of units of that kind.
std::string_view unit_name_prefix(UnitKind kind);

/// A unit name taken apart: "robot-2" is {SearchRobot, 2}.
struct UnitName {
  UnitKind kind = UnitKind::FireBrigade;
  int number = 0;  ///< 1-based
};

/// The kind and number in a unit name "<prefix>-<n>" (n >= 1, no leading zeros), if it is one.
std::optional<UnitName> parse_unit_name(std::string_view name);

/// True if a team of this composition has a unit of that name.
bool team_has_unit(const TeamComposition& team, std::string_view name);

}  // namespace rapteam::rescue
