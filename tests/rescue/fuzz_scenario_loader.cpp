// Fuzz target: any bytes given to the scenario loader yield a scenario or diagnostics, never a
// crash, a hang or a sanitizer report; a scenario that loads writes back to a file that loads, and
// (when small enough to be quick) builds its city: what validate() accepts, the simulator takes.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <rapteam/rescue/city.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto loaded = rapteam::rescue_team::load_scenario_from_text(text, "fuzz.xml");
  if (loaded.ok() == !loaded.errors.empty()) {
    __builtin_trap();
  }
  for (const auto& d : loaded.errors) {
    if (d.where.file != "fuzz.xml" || d.where.line < 1 || d.where.column < 1) {
      __builtin_trap();
    }
  }
  if (loaded.ok()) {
    const auto again = rapteam::rescue_team::load_scenario_from_text(
        rapteam::rescue_team::to_scenario_xml(*loaded.value), "written.xml");
    if (!again.ok()) {
      __builtin_trap();
    }
    const auto& c = loaded.value->scenario.city;
    if (static_cast<long long>(c.blocks_x) * c.blocks_y * c.lots_x * c.lots_y <= 20'000) {
      rapteam::rescue::Rng rng(loaded.value->scenario.seed);
      const auto city = rapteam::rescue::City::build(loaded.value->scenario, rng);  // no throw
      if (city.lot_count() == 0) {
        __builtin_trap();
      }
    }
  }
  return 0;
}
