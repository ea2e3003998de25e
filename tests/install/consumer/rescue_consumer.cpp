// The rescue team from an installed rapteam (built with the rescue component): the headers it
// installs come with their library, and the scenario schema is installed beside the others.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <rapteam/rescue_team/scenario_file.hpp>
#include <rapteam/rescue_team/team_run.hpp>

int main() {
  auto file = rapteam::rescue_team::load_scenario_from_text(R"(
<Scenario Name="one fire" Seed="1" Steps="3">
  <City BlocksX="4" BlocksY="2" Generate="false" RefugeCount="0">
    <Building Block="1 0" Lot="0 0" Area="144" Floors="1" Material="wood" BurnRate="0.15"/>
  </City>
  <Civilians Count="0"/>
  <Team Brigades="1" Robots="0" Paramedics="0"><Start Unit="brigade-1" At="1 0"/></Team>
  <Ignition Step="0" Block="1 0" Lot="0 0"/>
  <Coordination Chief="none"/>
</Scenario>)");
  if (!file.ok()) {
    std::fprintf(stderr, "the scenario did not load: %s\n", file.errors.front().str().c_str());
    return 1;
  }
  rapteam::rescue_team::TeamRun run(std::move(*file.value));
  run.run_to_end();
  const auto summary = run.summary();
  std::printf("rescue run: %d steps, %.3f destroyed\n", summary.steps, summary.destroyed_share);

  std::ifstream xsd(std::filesystem::path(SCHEMA_DIR) / "scenario.xsd", std::ios::binary);
  std::stringstream text;
  text << xsd.rdbuf();
  const bool schema = xsd && text.str() == rapteam::rescue_team::scenario_xsd();
  std::printf("scenario schema installed: %s\n", schema ? "yes" : "no");
  return summary.steps == 3 && schema ? 0 : 1;
}
