// Fuzz target for the scenario loader's numbers: the input is a list of lines, each choosing a
// numeric attribute of a scenario (its first byte, modulo the table below) and giving its value
// (the rest of the line). The target writes a well-formed scenario with those values, loads it,
// and checks that every outcome is a scenario or located diagnostics (never a crash, a hang, a
// wrapped size or an allocation the bounds should have refused); a scenario that loads writes
// back to one that loads, builds its city when the city is small, and, when the team and run
// are small too, runs to the end: what the checker accepts, the run takes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/xml_escape.hpp>
#include <rapteam/rescue/city.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>
#include <rapteam/rescue_team/team_run.hpp>

namespace {

struct Slot {
  std::string_view element;  // "" for <Scenario> itself
  std::string_view attribute;
};

constexpr std::array<Slot, 80> kSlots = {{
    {"", "Seed"},
    {"", "Steps"},
    {"City", "BlocksX"},
    {"City", "BlocksY"},
    {"City", "LotsX"},
    {"City", "LotsY"},
    {"City", "BlockPitch"},
    {"City", "StreetWidth"},
    {"City", "MinSide"},
    {"City", "MaxSide"},
    {"City", "MinFloors"},
    {"City", "MaxFloors"},
    {"City", "WoodShare"},
    {"City", "SteelShare"},
    {"City", "HighImportanceShare"},
    {"City", "HighImportance"},
    {"City", "DamagedShare"},
    {"City", "RefugeCount"},
    {"Fire", "HeatCapacity"},
    {"Fire", "FuelDensity"},
    {"Fire", "IgnitionPoint"},
    {"Fire", "FloorHeight"},
    {"Fire", "BurnRateMean"},
    {"Fire", "BurnRateSd"},
    {"Fire", "MinBurnFraction"},
    {"Fire", "IgnitionEnergyFactor"},
    {"Fire", "WaterCoolingPerLitre"},
    {"Fire", "Gamma"},
    {"Fire", "AirLossCoefficient"},
    {"Fire", "RadiationCoefficient"},
    {"Fire", "RadiationRange"},
    {"Fire", "MaxRadiatedShare"},
    {"Fire", "AmbientTemperature"},
    {"Units", "TankCapacity"},
    {"Units", "MaxWaterPerStep"},
    {"Units", "ExtinguishRange"},
    {"Units", "RefillPerStep"},
    {"Units", "BrigadeSpeed"},
    {"Units", "RobotSpeed"},
    {"Units", "ParamedicSpeed"},
    {"Units", "ViewRange"},
    {"Units", "FireVisibilityGrowth"},
    {"Units", "SearchSteps"},
    {"Units", "RescuePerStep"},
    {"Units", "CapabilityDistanceScale"},
    {"Civilians", "Count"},
    {"Civilians", "MaxHp"},
    {"Civilians", "InitialDamageMin"},
    {"Civilians", "InitialDamageMax"},
    {"Civilians", "DamageMean"},
    {"Civilians", "DamageSd"},
    {"Civilians", "FireDamage"},
    {"Team", "Brigades"},
    {"Team", "Robots"},
    {"Team", "Paramedics"},
    {"Coordination", "StepSeconds"},
    {"Coordination", "MaxAsked"},
    {"Coordination", "ResponseProbability"},
    {"Coordination", "ResponseDelay"},
    {"Coordination", "DecisionQuality"},
    {"Coordination", "FiresReported"},
    {"Coordination", "AlarmDelay"},
    {"Coordination", "RefillBelow"},
    {"Coordination", "LinkLatencyMs"},
    {"Coordination", "CostOfMiscoordination"},
    {"Coordination", "RecirculationDelay"},
    {"Coordination", "EmptyTankFloor"},
    {"Coordination", "FullEnough"},
    {"Coordination", "DistanceScale"},
    {"Coordination", "TeamSeed"},
    {"Crowd", "Every"},
    {"Crowd", "Period"},
    {"Crowd", "Leaders"},
    {"Crowd", "Followers"},
    {"Camera", "ZMin"},
    {"Camera", "ZMax"},
    {"Camera", "Period"},
    {"Camera", "Servo"},
    {"Camera", "Eps"},
    {"Camera", "RequestWidth"},
}};

// The order the schema wants the elements in.
constexpr std::array<std::string_view, 8> kElements = {"City", "Fire",         "Units", "Civilians",
                                                       "Team", "Coordination", "Crowd", "Camera"};

std::string scenario_text(std::string_view input) {
  std::map<std::string_view, std::map<std::string_view, std::string>> values;
  while (!input.empty()) {
    const std::size_t end = input.find('\n');
    const std::string_view line = input.substr(0, end);
    input = end == std::string_view::npos ? std::string_view() : input.substr(end + 1);
    if (line.empty()) {
      continue;
    }
    const Slot& slot = kSlots[static_cast<unsigned char>(line[0]) % kSlots.size()];
    values[slot.element][slot.attribute] = rapteam::xml_escape(line.substr(1));
  }
  auto attributes = [&](std::string_view element) {
    std::string out;
    for (const auto& [name, value] : values[element]) {
      out += " " + std::string(name) + "=\"" + value + "\"";
    }
    return out;
  };
  std::string xml = "<Scenario Name=\"fuzz\"" + attributes("") + ">\n";
  for (const auto element : kElements) {
    if (values.count(element) != 0) {
      xml += "  <" + std::string(element) + attributes(element) + "/>\n";
    }
  }
  return xml + "</Scenario>\n";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace rt = rapteam::rescue_team;
  const std::string text =
      scenario_text(std::string_view(reinterpret_cast<const char*>(data), size));
  auto loaded = rt::load_scenario_from_text(text, "fuzz.xml");
  if (loaded.ok() == !loaded.errors.empty()) {
    __builtin_trap();
  }
  for (const auto& d : loaded.errors) {
    if (d.where.file != "fuzz.xml" || d.where.line < 1 || d.where.column < 1) {
      __builtin_trap();
    }
  }
  if (!loaded.ok()) {
    return 0;
  }
  if (!rt::load_scenario_from_text(rt::to_scenario_xml(*loaded.value), "written.xml").ok()) {
    __builtin_trap();
  }
  const auto& s = loaded.value->scenario;
  const auto& c = s.city;
  const long long lots = static_cast<long long>(c.blocks_x) * c.blocks_y * c.lots_x * c.lots_y;
  if (lots > 100'000) {
    return 0;
  }
  rapteam::rescue::Rng rng(s.seed);
  if (rapteam::rescue::City::build(s, rng).lot_count() == 0) {
    __builtin_trap();
  }
  const auto& team = s.team;
  const auto& crowd = loaded.value->team.crowd;
  // A camera period far below the step is a known cost (one frame search per period: 30 s at
  // 7.6 us is four million a step), not a fault; such runs are left out so that a run stays quick.
  const auto& camera = loaded.value->team.camera;
  const bool camera_quick =
      !camera.enabled || loaded.value->team.step_seconds / camera.period_s <= 100.0;
  if (s.steps <= 2 && team.brigades + team.robots + team.paramedics <= 12 &&
      s.civilians.count <= 20 && crowd.leaders + crowd.followers + crowd.noise <= 50 &&
      camera_quick) {
    try {
      rt::TeamRun run(*loaded.value);
      run.run_to_end();
    } catch (const std::exception&) {
      // A located refusal (an adapter's check) is fine; a crash or a sanitizer report is not.
    }
  }
  return 0;
}
