// to_scenario_xml: every field written out, so that a stored run's scenario reads back exactly
// (numbers in shortest round-trip form) and documents itself.
#include <fmt/format.h>

#include <rapteam/core/xml_escape.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>

namespace rapteam::rescue_team {

namespace {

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
  out += fmt::format("<Scenario Name=\"{}\" Seed=\"{}\" Steps=\"{}\">\n",
                     rapteam::xml_escape(s.name), s.seed, s.steps);
  const auto& c = s.city;
  out += fmt::format(
      "  <City BlocksX=\"{}\" BlocksY=\"{}\" LotsX=\"{}\" LotsY=\"{}\" BlockPitch=\"{}\" "
      "StreetWidth=\"{}\" MinSide=\"{}\" MaxSide=\"{}\" MinFloors=\"{}\" MaxFloors=\"{}\" "
      "WoodShare=\"{}\" SteelShare=\"{}\" HighImportanceShare=\"{}\" HighImportance=\"{}\" "
      "DamagedShare=\"{}\" RefugeCount=\"{}\" Generate=\"{}\">\n",
      c.blocks_x, c.blocks_y, c.lots_x, c.lots_y, c.block_pitch_m, c.street_width_m, c.min_side_m,
      c.max_side_m, c.min_floors, c.max_floors, c.wood_share, c.steel_share,
      c.high_importance_share, c.high_importance, c.damaged_share, c.refuge_count,
      flag(c.generate));
  for (const auto& b : c.buildings) {
    out += fmt::format(
        "    <Building {} Area=\"{}\" Floors=\"{}\" Material=\"{}\" Importance=\"{}\" "
        "Brokenness=\"{}\" Refuge=\"{}\"{}/>\n",
        lot_attributes(b.lot), b.ground_area_m2, b.floors, rescue::to_string(b.material),
        b.importance, b.brokenness, flag(b.refuge),
        b.burn_rate ? fmt::format(" BurnRate=\"{}\"", *b.burn_rate) : std::string());
  }
  for (const auto& l : c.refuge_lots) {
    out += fmt::format("    <Refuge {}/>\n", lot_attributes(l));
  }
  out += "  </City>\n";
  const auto& f = s.fire;
  out += fmt::format(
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
    out += fmt::format(
        "    <Material Name=\"{}\" HeatCapacity=\"{}\" FuelDensity=\"{}\" IgnitionPoint=\"{}\"/>\n",
        name, m->heat_capacity, m->fuel_density, m->ignition_point);
  }
  out += "  </Fire>\n";
  const auto& u = s.units;
  out += fmt::format(
      "  <Units TankCapacity=\"{}\" MaxWaterPerStep=\"{}\" ExtinguishRange=\"{}\" "
      "RefillPerStep=\"{}\" BrigadeSpeed=\"{}\" RobotSpeed=\"{}\" ParamedicSpeed=\"{}\" "
      "ViewRange=\"{}\" FireVisibilityGrowth=\"{}\" SearchSteps=\"{}\" RescuePerStep=\"{}\" "
      "CapabilityDistanceScale=\"{}\"/>\n",
      u.tank_capacity, u.max_water_per_step, u.extinguish_range_m, u.refill_per_step,
      u.brigade_speed_m, u.robot_speed_m, u.paramedic_speed_m, u.view_range_m,
      u.fire_visibility_growth_m, u.search_steps, u.rescue_per_step, u.capability_distance_scale_m);
  const auto& v = s.civilians;
  out += fmt::format(
      "  <Civilians Count=\"{}\" MaxHp=\"{}\" InitialDamageMin=\"{}\" InitialDamageMax=\"{}\" "
      "DamageMean=\"{}\" DamageSd=\"{}\" FireDamage=\"{}\">\n",
      v.count, v.max_hp, v.initial_damage_min, v.initial_damage_max, v.damage_mean, v.damage_sd,
      v.fire_damage);
  for (const auto& civ : v.listed) {
    out += fmt::format(
        "    <Civilian {} Hp=\"{}\" Damage=\"{}\"{}/>\n", lot_attributes(civ.lot), civ.hp,
        civ.damage,
        civ.buriedness ? fmt::format(" Buriedness=\"{}\"", *civ.buriedness) : std::string());
  }
  const std::pair<const char*, const rescue::BuriednessTable*> tables[] = {
      {"wood", &v.wood}, {"steel", &v.steel}, {"concrete", &v.concrete}};
  for (const auto& [name, b] : tables) {
    out += fmt::format(
        "    <Buriedness Material=\"{}\" Slight=\"{}\" Moderate=\"{}\" Severe=\"{}\" "
        "Destroyed=\"{}\"/>\n",
        name, b->slight, b->moderate, b->severe, b->destroyed);
  }
  out += "  </Civilians>\n";
  out += fmt::format("  <Team Brigades=\"{}\" Robots=\"{}\" Paramedics=\"{}\">\n", s.team.brigades,
                     s.team.robots, s.team.paramedics);
  for (const auto& p : s.team.starts) {
    out += fmt::format("    <Start Unit=\"{}\" At=\"{} {}\"/>\n", rapteam::xml_escape(p.unit),
                       p.at.x, p.at.y);
  }
  out += "  </Team>\n";
  for (const auto& ig : s.ignitions) {
    out += fmt::format("  <Ignition Step=\"{}\" {}/>\n", ig.step, lot_attributes(ig.lot));
  }
  for (const auto& b : s.breakdowns) {
    out += fmt::format("  <Breakdown Step=\"{}\" Unit=\"{}\"/>\n", b.step,
                       rapteam::xml_escape(b.unit));
  }
  const auto& p = t.chief.profile;
  out += fmt::format(
      "  <Coordination StepSeconds=\"{}\"{} Chief=\"{}\" ResponseProbability=\"{}\" "
      "ResponseDelay=\"{}\" DecisionQuality=\"{}\" FiresReported=\"{}\" AlarmDelay=\"{}\" "
      "RefillBelow=\"{}\" "
      "LinkLatencyMs=\"{}\" CostOfMiscoordination=\"{}\" RecirculationDelay=\"{}\" "
      "EmptyTankFloor=\"{}\" FullEnough=\"{}\"{}{}/>\n",
      t.step_seconds, t.max_asked ? fmt::format(" MaxAsked=\"{}\"", t.max_asked->str()) : "",
      t.chief.str(), p.response_probability, p.response_delay_s, p.decision_quality,
      t.fires_reported, t.alarm_delay_steps, t.refill_below, t.link_latency_ms,
      t.cost_of_miscoordination, t.recirculation_delay_s, t.capability.empty_tank_floor,
      t.capability.full_enough_litres,
      t.capability.distance_scale_m
          ? fmt::format(" DistanceScale=\"{}\"", *t.capability.distance_scale_m)
          : "",
      t.team_seed ? fmt::format(" TeamSeed=\"{}\"", *t.team_seed) : "");
  if (t.crowd.enabled) {
    const auto& crowd = t.crowd;
    out += fmt::format(
        "  <Crowd Every=\"{}\" Period=\"{}\" Priority=\"{}\" Leaders=\"{}\" Followers=\"{}\" "
        "Noise=\"{}\"/>\n",
        crowd.every_steps, crowd.period_s, crowd.priority, crowd.leaders, crowd.followers,
        crowd.noise);
  }
  if (t.camera.enabled) {
    const auto& cam = t.camera;
    out += fmt::format(
        "  <Camera ZMin=\"{}\" ZMax=\"{}\" Period=\"{}\" Servo=\"{}\" Eps=\"{}\" "
        "RequestWidth=\"{}\" RequestHeight=\"{}\"/>\n",
        cam.zmin, cam.zmax, cam.period_s, cam.servo_s, cam.eps, cam.request_width_m,
        cam.request_height_m);
  }
  out += "</Scenario>\n";
  return out;
}

}  // namespace rapteam::rescue_team
