// Scenario files: read with the shared XML helper (Xerces-C, schema validation, positions), values
// converted by AttributeReader, then rescue::validate() for what only the whole scenario can say;
// its messages name the field ("ignitions[1].lot: ..."), which is mapped back to the place in the
// file where that field was written.
#include <cctype>
#include <charconv>
#include <climits>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include <rapteam/camera/lattice.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>
#include <rapteam/xml/attributes.hpp>
#include <rapteam/xml/parser.hpp>

namespace rapteam::rescue_team {

namespace embedded {
std::string_view scenario_xsd();  // generated from plans/rescue/scenario.xsd
}  // namespace embedded

std::string_view scenario_xsd() {
  return embedded::scenario_xsd();
}

namespace {

// Most people a <Crowd> may have, all kinds together (docs/rescue.md).
constexpr int kMaxCrowdPeople = 10000;

using rapteam::Diagnostic;
using rescue::CityParams;
using rescue::CivilianParams;
using rescue::FireParams;
using rescue::UnitParams;
using xml::AttributeReader;
using xml::Element;
using xml::Need;

const xml::Schema& schema() {
  static const xml::Schema compiled("scenario.xsd", embedded::scenario_xsd());
  return compiled;
}

template <typename S>
struct IntField {
  std::string_view attribute;
  std::string_view path;  // the member's name, as rescue::validate() names it
  int S::*member;
};

template <typename S>
struct RealField {
  std::string_view attribute;
  std::string_view path;
  double S::*member;
};

constexpr IntField<CityParams> kCityInts[] = {
    {"BlocksX", "blocks_x", &CityParams::blocks_x},
    {"BlocksY", "blocks_y", &CityParams::blocks_y},
    {"LotsX", "lots_x", &CityParams::lots_x},
    {"LotsY", "lots_y", &CityParams::lots_y},
    {"MinFloors", "min_floors", &CityParams::min_floors},
    {"MaxFloors", "max_floors", &CityParams::max_floors},
    {"HighImportance", "high_importance", &CityParams::high_importance},
    {"RefugeCount", "refuge_count", &CityParams::refuge_count},
};
constexpr RealField<CityParams> kCityReals[] = {
    {"BlockPitch", "block_pitch_m", &CityParams::block_pitch_m},
    {"StreetWidth", "street_width_m", &CityParams::street_width_m},
    {"MinSide", "min_side_m", &CityParams::min_side_m},
    {"MaxSide", "max_side_m", &CityParams::max_side_m},
    {"WoodShare", "wood_share", &CityParams::wood_share},
    {"SteelShare", "steel_share", &CityParams::steel_share},
    {"HighImportanceShare", "high_importance_share", &CityParams::high_importance_share},
    {"DamagedShare", "damaged_share", &CityParams::damaged_share},
};
constexpr RealField<FireParams> kFireReals[] = {
    {"FloorHeight", "floor_height_m", &FireParams::floor_height_m},
    {"BurnRateMean", "burn_rate_mean", &FireParams::burn_rate_mean},
    {"BurnRateSd", "burn_rate_sd", &FireParams::burn_rate_sd},
    {"MinBurnFraction", "min_burn_fraction", &FireParams::min_burn_fraction},
    {"IgnitionEnergyFactor", "ignition_energy_factor", &FireParams::ignition_energy_factor},
    {"WaterCoolingPerLitre", "water_cooling_per_litre", &FireParams::water_cooling_per_litre},
    {"Gamma", "gamma", &FireParams::gamma},
    {"AirLossCoefficient", "air_loss_coefficient", &FireParams::air_loss_coefficient},
    {"RadiationCoefficient", "radiation_coefficient", &FireParams::radiation_coefficient},
    {"RadiationRange", "radiation_range_m", &FireParams::radiation_range_m},
    {"MaxRadiatedShare", "max_radiated_share", &FireParams::max_radiated_share},
    {"AmbientTemperature", "ambient_temperature_k", &FireParams::ambient_temperature_k},
};
constexpr IntField<UnitParams> kUnitInts[] = {
    {"TankCapacity", "tank_capacity", &UnitParams::tank_capacity},
    {"MaxWaterPerStep", "max_water_per_step", &UnitParams::max_water_per_step},
    {"RefillPerStep", "refill_per_step", &UnitParams::refill_per_step},
    {"SearchSteps", "search_steps", &UnitParams::search_steps},
    {"RescuePerStep", "rescue_per_step", &UnitParams::rescue_per_step},
};
constexpr RealField<UnitParams> kUnitReals[] = {
    {"ExtinguishRange", "extinguish_range_m", &UnitParams::extinguish_range_m},
    {"BrigadeSpeed", "brigade_speed_m", &UnitParams::brigade_speed_m},
    {"RobotSpeed", "robot_speed_m", &UnitParams::robot_speed_m},
    {"ParamedicSpeed", "paramedic_speed_m", &UnitParams::paramedic_speed_m},
    {"ViewRange", "view_range_m", &UnitParams::view_range_m},
    {"FireVisibilityGrowth", "fire_visibility_growth_m", &UnitParams::fire_visibility_growth_m},
    {"CapabilityDistanceScale", "capability_distance_scale_m",
     &UnitParams::capability_distance_scale_m},
};
constexpr IntField<CivilianParams> kCivilianInts[] = {
    {"Count", "count", &CivilianParams::count},
    {"MaxHp", "max_hp", &CivilianParams::max_hp},
    {"InitialDamageMin", "initial_damage_min", &CivilianParams::initial_damage_min},
    {"InitialDamageMax", "initial_damage_max", &CivilianParams::initial_damage_max},
    {"FireDamage", "fire_damage", &CivilianParams::fire_damage},
};
constexpr RealField<CivilianParams> kCivilianReals[] = {
    {"DamageMean", "damage_mean", &CivilianParams::damage_mean},
    {"DamageSd", "damage_sd", &CivilianParams::damage_sd},
};

constexpr xml::IntegerRange kAnyInt{INT_MIN, INT_MAX};

class ScenarioReader {
 public:
  ScenarioReader(std::vector<Diagnostic>& errors) : errors_(errors) {}

  std::optional<ScenarioFile> read(const Element& root) {
    ScenarioFile f;
    f.scenario = rescue::default_scenario();
    rescue::Scenario& s = f.scenario;
    where_["scenario"] = root.where;
    AttributeReader a(root, errors_);
    if (auto name = a.string("Name")) {
      s.name = *name;
    }
    if (auto seed = a.integer("Seed", {.min = 0})) {
      s.seed = static_cast<std::uint64_t>(*seed);
      note(root, "Seed", "seed");
    }
    if (auto steps = a.integer("Steps", kAnyInt)) {
      s.steps = static_cast<int>(*steps);
      note(root, "Steps", "steps");
    }
    a.reject_unread();
    bool ignitions = false;
    bool starts = false;
    for (const Element& e : root.children) {
      if (e.name == "City") {
        // A city of the file's own: the default's hand-placed buildings (its two fires' houses)
        // belong to the default city.
        s.city.buildings.clear();
        city(e, s.city);
      } else if (e.name == "Fire") {
        fire(e, s.fire);
      } else if (e.name == "Units") {
        fields(e, "units", s.units, kUnitInts, kUnitReals);
      } else if (e.name == "Civilians") {
        civilians(e, s.civilians);
      } else if (e.name == "Team") {
        if (!starts) {
          s.team.starts.clear();
          starts = true;
        }
        team(e, s.team);
      } else if (e.name == "Ignition") {
        if (!ignitions) {
          s.ignitions.clear();
          ignitions = true;
        }
        ignition(e, s);
      } else if (e.name == "Breakdown") {
        breakdown(e, s);
      } else if (e.name == "Coordination") {
        coordination(e, f.team);
      } else if (e.name == "Crowd") {
        crowd(e, f.team.crowd);
      } else if (e.name == "Camera") {
        camera(e, f.team.camera);
      }
    }
    if (!errors_.empty()) {
      return std::nullopt;
    }
    for (const std::string& problem : rescue::validate(s)) {
      errors_.push_back({locate(problem), problem});
    }
    if (!errors_.empty()) {
      return std::nullopt;
    }
    camera_lattice(f.team.camera, s.city);
    if (!errors_.empty()) {
      return std::nullopt;
    }
    return f;
  }

 private:
  // Where each field was written, by the path rescue::validate() gives it.
  void note(const Element& e, std::string_view attribute, std::string path) {
    const auto* at = e.attribute(attribute);
    where_[std::move(path)] = at != nullptr ? at->value_where : e.where;
  }

  // The longest recorded path that the message's field starts with. When the file did not write
  // that field itself (a check about a derived value, such as the extinguish range against the
  // lot size the city's attributes make), the first other field the message names that the file
  // did write; else the element of the longest match, else the root element.
  xml::SourceLocation locate(const std::string& message) const {
    const std::string fieldname = message.substr(0, message.find(':'));
    std::string best;
    xml::SourceLocation at = where_.at("scenario");
    for (const auto& [path, where] : where_) {
      if (fieldname.compare(0, path.size(), path) == 0 && path.size() > best.size() &&
          (fieldname.size() == path.size() || fieldname[path.size()] == '.' ||
           fieldname[path.size()] == '[')) {
        best = path;
        at = where;
      }
    }
    if (best == fieldname) {
      return at;
    }
    const auto is_name_char = [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_' || ch == '.' ||
             ch == '[' || ch == ']';
    };
    std::size_t first = std::string::npos;
    for (const auto& [path, where] : where_) {
      if (path.find('.') == std::string::npos) {
        continue;  // a section ("city"), not a field
      }
      for (std::size_t pos = message.find(path, fieldname.size()); pos != std::string::npos;
           pos = message.find(path, pos + 1)) {
        const std::size_t end = pos + path.size();
        const bool whole =
            (pos == 0 || !is_name_char(message[pos - 1])) &&
            (end == message.size() || !is_name_char(message[end]) ||
             (message[end] == '.' && (end + 1 == message.size() || message[end + 1] == ' ')));
        if (whole && pos < first) {
          first = pos;
          at = where;
        }
      }
    }
    return at;
  }

  template <typename S, std::size_t NI, std::size_t NR>
  void fields(const Element& e, std::string_view prefix, S& target, const IntField<S> (&ints)[NI],
              const RealField<S> (&reals)[NR], bool reject = true) {
    AttributeReader a(e, errors_);
    fields_into(a, e, prefix, target, ints, reals);
    if (reject) {
      a.reject_unread();
    }
  }

  template <typename S, std::size_t NI, std::size_t NR>
  void fields_into(AttributeReader& a, const Element& e, std::string_view prefix, S& target,
                   const IntField<S> (&ints)[NI], const RealField<S> (&reals)[NR]) {
    where_[std::string(prefix)] = e.where;
    for (const auto& f : ints) {
      if (auto v = a.integer(f.attribute, kAnyInt)) {
        target.*f.member = static_cast<int>(*v);
        note(e, f.attribute, fmt::format("{}.{}", prefix, f.path));
      }
    }
    for (const auto& f : reals) {
      if (auto v = a.real(f.attribute)) {
        target.*f.member = *v;
        note(e, f.attribute, fmt::format("{}.{}", prefix, f.path));
      }
    }
  }

  template <typename S, std::size_t NR>
  void fields_into(AttributeReader& a, const Element& e, std::string_view prefix, S& target,
                   const RealField<S> (&reals)[NR]) {
    where_[std::string(prefix)] = e.where;
    for (const auto& f : reals) {
      if (auto v = a.real(f.attribute)) {
        target.*f.member = *v;
        note(e, f.attribute, fmt::format("{}.{}", prefix, f.path));
      }
    }
  }

  // "x y" as two whole numbers.
  std::optional<std::pair<int, int>> pair(AttributeReader& a, const Element& e,
                                          std::string_view name, Need need) {
    const auto text = a.string(name, need);
    if (!text) {
      return std::nullopt;
    }
    // Two whole numbers separated by blanks, each within int (std::from_chars: no overflow).
    std::vector<int> numbers;
    const char* p = text->data();
    const char* end = p + text->size();
    bool bad = false;
    while (p != end && !bad) {
      while (p != end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) {
        ++p;
      }
      if (p == end) {
        break;
      }
      int v = 0;
      const auto [next, ec] = std::from_chars(p, end, v);
      bad = ec != std::errc() ||
            (next != end && *next != ' ' && *next != '\t' && *next != '\n' && *next != '\r');
      numbers.push_back(v);
      p = next;
    }
    if (bad || numbers.size() != 2) {
      errors_.push_back({e.attribute(name)->value_where,
                         fmt::format("attribute '{}' of <{}> must be two whole numbers \"x y\"; "
                                     "found '{}'",
                                     name, e.name, *text)});
      return std::nullopt;
    }
    return std::pair{numbers[0], numbers[1]};
  }

  std::optional<rescue::LotRef> lot(AttributeReader& a, const Element& e) {
    auto block = pair(a, e, "Block", Need::Required);
    auto in_block = pair(a, e, "Lot", Need::Optional);
    if (!block) {
      return std::nullopt;
    }
    const auto [lx, ly] = in_block.value_or(std::pair{0, 0});
    return rescue::LotRef{block->first, block->second, lx, ly};
  }

  std::optional<rescue::Material> material(AttributeReader& a, std::string_view name, Need need) {
    return a.one_of<rescue::Material>(name,
                                      {{"wood", rescue::Material::Wood},
                                       {"steel", rescue::Material::Steel},
                                       {"concrete", rescue::Material::Concrete}},
                                      need);
  }

  void city(const Element& e, CityParams& c) {
    AttributeReader a(e, errors_);
    fields_into(a, e, "city", c, kCityInts, kCityReals);
    if (auto g = a.boolean("Generate")) {
      c.generate = *g;
      note(e, "Generate", "city.generate");
    }
    a.reject_unread();
    bool refuges = false;
    for (const Element& child : e.children) {
      AttributeReader ca(child, errors_);
      if (child.name == "Building") {
        rescue::BuildingSpec b;
        if (auto l = lot(ca, child)) {
          b.lot = *l;
        }
        b.ground_area_m2 = ca.real("Area").value_or(b.ground_area_m2);
        b.floors = static_cast<int>(ca.integer("Floors", kAnyInt).value_or(b.floors));
        b.material = material(ca, "Material", Need::Optional).value_or(b.material);
        b.importance = static_cast<int>(ca.integer("Importance", kAnyInt).value_or(b.importance));
        b.brokenness = static_cast<int>(ca.integer("Brokenness", kAnyInt).value_or(b.brokenness));
        b.refuge = ca.boolean("Refuge").value_or(b.refuge);
        if (auto r = ca.real("BurnRate")) {
          b.burn_rate = *r;
        }
        where_[fmt::format("city.buildings[{}]", c.buildings.size())] = child.where;
        c.buildings.push_back(b);
      } else if (child.name == "Refuge") {
        if (!refuges) {
          c.refuge_lots.clear();
          refuges = true;
        }
        if (auto l = lot(ca, child)) {
          where_[fmt::format("city.refuge_lots[{}]", c.refuge_lots.size())] = child.where;
          c.refuge_lots.push_back(*l);
        }
      }
      ca.reject_unread();
    }
  }

  void fire(const Element& e, FireParams& f) {
    AttributeReader a(e, errors_);
    fields_into(a, e, "fire", f, kFireReals);
    a.reject_unread();
    for (const Element& child : e.children) {
      AttributeReader ca(child, errors_);
      const auto m = material(ca, "Name", Need::Required);
      rescue::MaterialProperties* p = nullptr;
      std::string path;
      if (m == rescue::Material::Wood) {
        p = &f.wood;
        path = "fire.wood";
      } else if (m == rescue::Material::Steel) {
        p = &f.steel;
        path = "fire.steel";
      } else if (m == rescue::Material::Concrete) {
        p = &f.concrete;
        path = "fire.concrete";
      }
      if (p != nullptr) {
        where_[path] = child.where;
        p->heat_capacity = ca.real("HeatCapacity").value_or(p->heat_capacity);
        p->fuel_density = ca.real("FuelDensity").value_or(p->fuel_density);
        p->ignition_point = ca.real("IgnitionPoint").value_or(p->ignition_point);
      }
      ca.reject_unread();
    }
  }

  void civilians(const Element& e, CivilianParams& c) {
    AttributeReader a(e, errors_);
    fields_into(a, e, "civilians", c, kCivilianInts, kCivilianReals);
    a.reject_unread();
    for (const Element& child : e.children) {
      AttributeReader ca(child, errors_);
      if (child.name == "Civilian") {
        rescue::CivilianSpec spec;
        if (auto l = lot(ca, child)) {
          spec.lot = *l;
        }
        spec.hp = static_cast<int>(ca.integer("Hp", kAnyInt).value_or(spec.hp));
        spec.damage = static_cast<int>(ca.integer("Damage", kAnyInt).value_or(spec.damage));
        if (auto b = ca.integer("Buriedness", kAnyInt)) {
          spec.buriedness = static_cast<int>(*b);
        }
        where_[fmt::format("civilians.listed[{}]", c.listed.size())] = child.where;
        c.listed.push_back(spec);
      } else if (child.name == "Buriedness") {
        const auto m = material(ca, "Material", Need::Required);
        rescue::BuriednessTable* t = m == rescue::Material::Wood    ? &c.wood
                                     : m == rescue::Material::Steel ? &c.steel
                                     : m                            ? &c.concrete
                                                                    : nullptr;
        if (t != nullptr) {
          where_[fmt::format("civilians.{}", rescue::to_string(*m))] = child.where;
          t->slight = static_cast<int>(ca.integer("Slight", kAnyInt).value_or(t->slight));
          t->moderate = static_cast<int>(ca.integer("Moderate", kAnyInt).value_or(t->moderate));
          t->severe = static_cast<int>(ca.integer("Severe", kAnyInt).value_or(t->severe));
          t->destroyed = static_cast<int>(ca.integer("Destroyed", kAnyInt).value_or(t->destroyed));
        }
      }
      ca.reject_unread();
    }
  }

  void team(const Element& e, rescue::TeamComposition& t) {
    AttributeReader a(e, errors_);
    where_["team"] = e.where;
    if (auto n = a.integer("Brigades", kAnyInt)) {
      t.brigades = static_cast<int>(*n);
      note(e, "Brigades", "team.brigades");
    }
    if (auto n = a.integer("Robots", kAnyInt)) {
      t.robots = static_cast<int>(*n);
      note(e, "Robots", "team.robots");
    }
    if (auto n = a.integer("Paramedics", kAnyInt)) {
      t.paramedics = static_cast<int>(*n);
      note(e, "Paramedics", "team.paramedics");
    }
    a.reject_unread();
    for (const Element& child : e.children) {
      AttributeReader ca(child, errors_);
      rescue::StartPosition p;
      p.unit = ca.string("Unit", Need::Required).value_or("");
      if (auto at = pair(ca, child, "At", Need::Required)) {
        p.at = {at->first, at->second};
      }
      ca.reject_unread();
      where_[fmt::format("team.starts[{}]", t.starts.size())] = child.where;
      t.starts.push_back(p);
    }
  }

  void ignition(const Element& e, rescue::Scenario& s) {
    AttributeReader a(e, errors_);
    rescue::Ignition ig;
    ig.step = static_cast<int>(a.integer("Step", kAnyInt).value_or(0));
    if (auto l = lot(a, e)) {
      ig.lot = *l;
    }
    a.reject_unread();
    where_[fmt::format("ignitions[{}]", s.ignitions.size())] = e.where;
    s.ignitions.push_back(ig);
  }

  void breakdown(const Element& e, rescue::Scenario& s) {
    AttributeReader a(e, errors_);
    rescue::Breakdown b;
    b.step = static_cast<int>(a.integer("Step", kAnyInt, Need::Required).value_or(0));
    b.unit = a.string("Unit", Need::Required).value_or("");
    a.reject_unread();
    where_[fmt::format("breakdowns[{}]", s.breakdowns.size())] = e.where;
    s.breakdowns.push_back(b);
  }

  void coordination(const Element& e, TeamParameters& t) {
    AttributeReader a(e, errors_);
    t.step_seconds = a.real("StepSeconds", {.min = 0, .max = 86400, .min_exclusive = true})
                         .value_or(t.step_seconds);
    if (auto text = a.string("MaxAsked")) {
      const auto parsed = top::MaxAsked::parse(*text);
      if (!parsed) {
        errors_.push_back({e.attribute("MaxAsked")->value_where,
                           fmt::format("attribute 'MaxAsked' of <Coordination> must be a count "
                                       "(\"3\"), a percentage from 0% to 100% (\"50%\") or "
                                       "\"infinite\"; found '{}'",
                                       *text)});
      } else {
        t.max_asked = *parsed;
      }
    }
    if (auto text = a.string("Chief")) {
      if (auto chief = ChiefSpec::parse(*text)) {
        t.chief = *chief;
      } else {
        errors_.push_back({e.attribute("Chief")->value_where,
                           fmt::format("attribute 'Chief' of <Coordination> must be one of "
                                       "simulated-a, simulated-b, simulated-c, terminal, "
                                       "autonomous, none; found '{}'",
                                       *text)});
      }
    }
    if (auto file = a.string("ChiefTokenFile")) {
      // A relative path is taken from the scenario file's folder, as the roster takes its files.
      const std::filesystem::path path(*file);
      const auto& in = e.where.file;
      t.chief.token_file =
          path.is_absolute() || in.empty() || in.front() == '<'
              ? *file
              : (std::filesystem::path(in).parent_path() / path).lexically_normal().string();
      t.chief.token_where = e.attribute("ChiefTokenFile")->value_where;
    }
    const xml::RealRange unit{.min = 0, .max = 1};
    auto& p = t.chief.profile;
    p.response_probability = a.real("ResponseProbability", unit).value_or(p.response_probability);
    p.response_delay_s =
        a.real("ResponseDelay", {.min = 0, .max = 86400}).value_or(p.response_delay_s);
    p.decision_quality = a.real("DecisionQuality", unit).value_or(p.decision_quality);
    t.fires_reported = static_cast<int>(
        a.integer("FiresReported", {.min = 0, .max = 1000}).value_or(t.fires_reported));
    t.refill_below = a.real("RefillBelow", unit).value_or(t.refill_below);
    t.alarm_delay_steps = static_cast<int>(
        a.integer("AlarmDelay", {.min = -1, .max = 100000}).value_or(t.alarm_delay_steps));
    t.link_latency_ms =
        a.real("LinkLatencyMs", {.min = 0, .max = 60000}).value_or(t.link_latency_ms);
    t.cost_of_miscoordination =
        a.real("CostOfMiscoordination", {.min = 0}).value_or(t.cost_of_miscoordination);
    t.recirculation_delay_s =
        a.real("RecirculationDelay", {.min = 0, .max = 86400, .min_exclusive = true})
            .value_or(t.recirculation_delay_s);
    t.capability.empty_tank_floor =
        a.real("EmptyTankFloor", unit).value_or(t.capability.empty_tank_floor);
    t.capability.full_enough_litres =
        static_cast<int>(a.integer("FullEnough", {.min = 0, .max = 1'000'000})
                             .value_or(t.capability.full_enough_litres));
    if (auto d = a.real("DistanceScale", {.min = 0, .min_exclusive = true})) {
      t.capability.distance_scale_m = *d;
    }
    if (auto seed = a.integer("TeamSeed", {.min = 0})) {
      t.team_seed = static_cast<std::uint64_t>(*seed);
    }
    a.reject_unread();
  }

  // <Crowd>: the crowd that determines fire priorities (docs/sdv.md); being there turns it on.
  void crowd(const Element& e, CrowdParams& c) {
    AttributeReader a(e, errors_);
    c.enabled = true;
    c.where = e.where;
    c.every_steps =
        static_cast<int>(a.integer("Every", {.min = 1, .max = 100000}).value_or(c.every_steps));
    c.period_s =
        a.real("Period", {.min = 0, .max = 86400, .min_exclusive = true}).value_or(c.period_s);
    c.priority = a.real("Priority", {.min = 0, .max = 1}).value_or(c.priority);
    // Every person votes in every round, through the crowd RAP's simulated people: at 300,000
    // people a round took some 15 s (issue 10), so a crowd is bounded to what a run of many
    // rounds can afford.
    const xml::IntegerRange people{.min = 0, .max = kMaxCrowdPeople};
    c.leaders = static_cast<int>(a.integer("Leaders", people).value_or(c.leaders));
    c.followers = static_cast<int>(a.integer("Followers", people).value_or(c.followers));
    c.noise = static_cast<int>(a.integer("Noise", people).value_or(c.noise));
    a.reject_unread();
    if (c.leaders + c.followers + c.noise == 0) {
      errors_.push_back(
          {e.where, "<Crowd> has nobody to vote: give it Leaders, Followers or Noise above 0"});
    } else if (c.leaders + c.followers + c.noise > kMaxCrowdPeople) {
      errors_.push_back({e.where, "<Crowd> has " +
                                      std::to_string(c.leaders + c.followers + c.noise) +
                                      " people; Leaders + Followers + Noise must be at most " +
                                      std::to_string(kMaxCrowdPeople)});
    }
  }

  // <Camera>: the camera over the city (docs/rescue.md); being there turns it on.
  void camera(const Element& e, CameraParams& c) {
    AttributeReader a(e, errors_);
    c.enabled = true;
    c.where = e.where;
    const xml::RealRange positive{.min = 0, .max = 1e6, .min_exclusive = true};
    c.zmin = a.real("ZMin", positive).value_or(c.zmin);
    c.zmax = a.real("ZMax", positive).value_or(c.zmax);
    c.period_s =
        a.real("Period", {.min = 0, .max = 86400, .min_exclusive = true}).value_or(c.period_s);
    c.servo_s = a.real("Servo", {.min = 0, .max = 86400}).value_or(c.servo_s);
    c.eps = a.real("Eps", {.min = 0, .max = 1, .min_exclusive = true, .max_exclusive = true})
                .value_or(c.eps);
    c.request_width_m = a.real("RequestWidth", positive).value_or(c.request_width_m);
    c.request_height_m = a.real("RequestHeight", positive).value_or(c.request_height_m);
    a.reject_unread();
    if (c.zmin > c.zmax) {
      errors_.push_back({e.where, "<Camera> ZMin must not be above ZMax"});
    }
  }

  // The camera's search lattice over this city (seed 002, eq. 19) must fit the frame selector's
  // limits; checked here, where the <Camera> is, rather than found by the director at run time.
  void camera_lattice(const CameraParams& c, const rescue::CityParams& city) {
    if (!c.enabled) {
      return;
    }
    const camera::Camera cam{.w = city.blocks_x * city.block_pitch_m,
                             .h = city.blocks_y * city.block_pitch_m,
                             .zmin = c.zmin,
                             .zmax = c.zmax};
    try {
      (void)camera::Lattice::for_bound(cam, c.eps);
    } catch (const rapteam::InputError& e) {
      errors_.push_back(
          {c.where, fmt::format("<Camera> over this {} x {} m city: {}", cam.w, cam.h, e.what())});
    }
  }

  std::vector<Diagnostic>& errors_;
  std::map<std::string, xml::SourceLocation> where_;
};

rapteam::Loaded<ScenarioFile> read_document(rapteam::Loaded<xml::Document> parsed) {
  rapteam::Loaded<ScenarioFile> out;
  if (!parsed.ok()) {
    out.errors = std::move(parsed.errors);
    return out;
  }
  ScenarioReader reader(out.errors);
  out.value = reader.read(parsed.value->root);
  if (!out.errors.empty()) {
    out.value.reset();
  }
  return out;
}

}  // namespace

rapteam::Loaded<ScenarioFile> load_scenario(const std::filesystem::path& file) {
  xml::ParseOptions options;
  options.schema = &schema();
  return read_document(xml::parse_file(file, options));
}

rapteam::Loaded<ScenarioFile> load_scenario_from_text(std::string_view text,
                                                      std::string_view name) {
  xml::ParseOptions options;
  options.schema = &schema();
  return read_document(xml::parse_text(text, name, options));
}

}  // namespace rapteam::rescue_team

namespace rapteam::rescue_team {

std::size_t check_scenario_files(const std::vector<std::filesystem::path>& files,
                                 std::vector<rapteam::Diagnostic>& errors) {
  std::size_t good = 0;
  for (const auto& file : files) {
    auto loaded = load_scenario(file);
    if (loaded.ok()) {
      ++good;
    } else {
      errors.insert(errors.end(), loaded.errors.begin(), loaded.errors.end());
    }
  }
  return good;
}

}  // namespace rapteam::rescue_team
