// to_scenario_xml: every field written out, so that a stored run's scenario reads back exactly
// (numbers in shortest round-trip form) and documents itself.
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include <rapteam/core/xml_escape.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>

#include "decimal_text.hpp"

namespace rapteam::rescue_team {

namespace {

// Every double written as a decimal without exponent (the reader takes xs:decimal); everything
// else as fmt writes it.
template <class T>
decltype(auto) plain(const T& v) {
  if constexpr (std::is_floating_point_v<T>) {
    return detail::decimal_text(v);
  } else {
    return (v);
  }
}

template <class... A>
std::string put(fmt::format_string<decltype(plain(std::declval<const A&>()))...> f, const A&... a) {
  return fmt::format(f, plain(a)...);
}

std::string lot_attributes(const rescue::LotRef& l) {
  return fmt::format("Block=\"{} {}\" Lot=\"{} {}\"", l.block_x, l.block_y, l.lot_x, l.lot_y);
}

const char* flag(bool b) {
  return b ? "true" : "false";
}

}  // namespace

std::string to_scenario_xml(const ScenarioFile& file) {
  const rescue::Scenario& s = file.scenario;
  const TeamParameters& t = file.team;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += put("<Scenario Name=\"{}\" Seed=\"{}\" Steps=\"{}\">\n", rapteam::xml_escape(s.name),
             s.seed, s.steps);
  const auto& c = s.city;
  out +=
      put("  <City BlocksX=\"{}\" BlocksY=\"{}\" LotsX=\"{}\" LotsY=\"{}\" BlockPitch=\"{}\" "
          "StreetWidth=\"{}\" MinSide=\"{}\" MaxSide=\"{}\" MinFloors=\"{}\" MaxFloors=\"{}\" "
          "WoodShare=\"{}\" SteelShare=\"{}\" HighImportanceShare=\"{}\" HighImportance=\"{}\" "
          "DamagedShare=\"{}\" RefugeCount=\"{}\" Generate=\"{}\">\n",
          c.blocks_x, c.blocks_y, c.lots_x, c.lots_y, c.block_pitch_m, c.street_width_m,
          c.min_side_m, c.max_side_m, c.min_floors, c.max_floors, c.wood_share, c.steel_share,
          c.high_importance_share, c.high_importance, c.damaged_share, c.refuge_count,
          flag(c.generate));
  for (const auto& b : c.buildings) {
    out +=
        put("    <Building {} Area=\"{}\" Floors=\"{}\" Material=\"{}\" Importance=\"{}\" "
            "Brokenness=\"{}\" Refuge=\"{}\"{}/>\n",
            lot_attributes(b.lot), b.ground_area_m2, b.floors, rescue::to_string(b.material),
            b.importance, b.brokenness, flag(b.refuge),
            b.burn_rate ? put(" BurnRate=\"{}\"", *b.burn_rate) : std::string());
  }
  for (const auto& l : c.refuge_lots) {
    out += put("    <Refuge {}/>\n", lot_attributes(l));
  }
  out += "  </City>\n";
  const auto& f = s.fire;
  out += put(
      "  <Fire FloorHeight=\"{}\" BurnRateMean=\"{}\" BurnRateSd=\"{}\" MinBurnFraction=\"{}\" "
      "IgnitionEnergyFactor=\"{}\" WaterCoolingPerLitre=\"{}\" Gamma=\"{}\" "
      "AirLossCoefficient=\"{}\" RadiationCoefficient=\"{}\" RadiationRange=\"{}\" "
      "MaxRadiatedShare=\"{}\" AmbientTemperature=\"{}\">\n",
      f.floor_height_m, f.burn_rate_mean, f.burn_rate_sd, f.min_burn_fraction,
      f.ignition_energy_factor, f.water_cooling_per_litre, f.gamma, f.air_loss_coefficient,
      f.radiation_coefficient, f.radiation_range_m, f.max_radiated_share, f.ambient_temperature_k);
  const std::pair<const char*, const rescue::MaterialProperties*> materials[] = {
      {"wood", &f.wood}, {"steel", &f.steel}, {"concrete", &f.concrete}};
  for (const auto& [name, m] : materials) {
    out += put(
        "    <Material Name=\"{}\" HeatCapacity=\"{}\" FuelDensity=\"{}\" IgnitionPoint=\"{}\"/>\n",
        name, m->heat_capacity, m->fuel_density, m->ignition_point);
  }
  out += "  </Fire>\n";
  const auto& u = s.units;
  out += put(
      "  <Units TankCapacity=\"{}\" MaxWaterPerStep=\"{}\" ExtinguishRange=\"{}\" "
      "RefillPerStep=\"{}\" BrigadeSpeed=\"{}\" RobotSpeed=\"{}\" ParamedicSpeed=\"{}\" "
      "ViewRange=\"{}\" FireVisibilityGrowth=\"{}\" SearchSteps=\"{}\" RescuePerStep=\"{}\" "
      "CapabilityDistanceScale=\"{}\"/>\n",
      u.tank_capacity, u.max_water_per_step, u.extinguish_range_m, u.refill_per_step,
      u.brigade_speed_m, u.robot_speed_m, u.paramedic_speed_m, u.view_range_m,
      u.fire_visibility_growth_m, u.search_steps, u.rescue_per_step, u.capability_distance_scale_m);
  const auto& v = s.civilians;
  out +=
      put("  <Civilians Count=\"{}\" MaxHp=\"{}\" InitialDamageMin=\"{}\" InitialDamageMax=\"{}\" "
          "DamageMean=\"{}\" DamageSd=\"{}\" FireDamage=\"{}\">\n",
          v.count, v.max_hp, v.initial_damage_min, v.initial_damage_max, v.damage_mean, v.damage_sd,
          v.fire_damage);
  for (const auto& civ : v.listed) {
    out += put("    <Civilian {} Hp=\"{}\" Damage=\"{}\"{}/>\n", lot_attributes(civ.lot), civ.hp,
               civ.damage,
               civ.buriedness ? put(" Buriedness=\"{}\"", *civ.buriedness) : std::string());
  }
  const std::pair<const char*, const rescue::BuriednessTable*> tables[] = {
      {"wood", &v.wood}, {"steel", &v.steel}, {"concrete", &v.concrete}};
  for (const auto& [name, b] : tables) {
    out +=
        put("    <Buriedness Material=\"{}\" Slight=\"{}\" Moderate=\"{}\" Severe=\"{}\" "
            "Destroyed=\"{}\"/>\n",
            name, b->slight, b->moderate, b->severe, b->destroyed);
  }
  out += "  </Civilians>\n";
  out += put("  <Team Brigades=\"{}\" Robots=\"{}\" Paramedics=\"{}\">\n", s.team.brigades,
             s.team.robots, s.team.paramedics);
  for (const auto& p : s.team.starts) {
    out +=
        put("    <Start Unit=\"{}\" At=\"{} {}\"/>\n", rapteam::xml_escape(p.unit), p.at.x, p.at.y);
  }
  out += "  </Team>\n";
  for (const auto& ig : s.ignitions) {
    out += put("  <Ignition Step=\"{}\" {}/>\n", ig.step, lot_attributes(ig.lot));
  }
  for (const auto& b : s.breakdowns) {
    out += put("  <Breakdown Step=\"{}\" Unit=\"{}\"/>\n", b.step, rapteam::xml_escape(b.unit));
  }
  const auto& p = t.chief.profile;
  out += put(
      "  <Coordination StepSeconds=\"{}\"{} Chief=\"{}\" ResponseProbability=\"{}\" "
      "ResponseDelay=\"{}\" DecisionQuality=\"{}\" FiresReported=\"{}\" AlarmDelay=\"{}\" "
      "RefillBelow=\"{}\" "
      "LinkLatencyMs=\"{}\" CostOfMiscoordination=\"{}\" RecirculationDelay=\"{}\" "
      "EmptyTankFloor=\"{}\" FullEnough=\"{}\"{}{}/>\n",
      t.step_seconds, t.max_asked ? put(" MaxAsked=\"{}\"", t.max_asked->str()) : "", t.chief.str(),
      p.response_probability, p.response_delay_s, p.decision_quality, t.fires_reported,
      t.alarm_delay_steps, t.refill_below, t.link_latency_ms, t.cost_of_miscoordination,
      t.recirculation_delay_s, t.capability.empty_tank_floor, t.capability.full_enough_litres,
      t.capability.distance_scale_m ? put(" DistanceScale=\"{}\"", *t.capability.distance_scale_m)
                                    : "",
      t.team_seed ? put(" TeamSeed=\"{}\"", *t.team_seed) : "");
  if (t.crowd.enabled) {
    const auto& crowd = t.crowd;
    out +=
        put("  <Crowd Every=\"{}\" Period=\"{}\" Priority=\"{}\" Leaders=\"{}\" Followers=\"{}\" "
            "Noise=\"{}\"/>\n",
            crowd.every_steps, crowd.period_s, crowd.priority, crowd.leaders, crowd.followers,
            crowd.noise);
  }
  if (t.camera.enabled) {
    const auto& cam = t.camera;
    out +=
        put("  <Camera ZMin=\"{}\" ZMax=\"{}\" Period=\"{}\" Servo=\"{}\" Eps=\"{}\" "
            "RequestWidth=\"{}\" RequestHeight=\"{}\"/>\n",
            cam.zmin, cam.zmax, cam.period_s, cam.servo_s, cam.eps, cam.request_width_m,
            cam.request_height_m);
  }
  out += "</Scenario>\n";
  return out;
}

}  // namespace rapteam::rescue_team
