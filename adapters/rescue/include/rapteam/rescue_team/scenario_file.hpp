// Scenario files: XML (plans/rescue/scenario.xsd) for the city, its fires, the team on the ground
// and the team's coordination parameters. Loading validates against the schema, reads every
// value with its range, runs the simulator's own checks (rescue::validate) and reports every
// mistake as FILE:LINE:COL: error: MESSAGE; nothing is loaded from a file with any mistake.
// Writing gives the same format back, so a run stores its scenario as a loadable file.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/rescue_team/parameters.hpp>
#include <rapteam/core/diagnostic.hpp>

namespace rapteam::rescue_team {

/// Loads a scenario file. It starts from the default scenario (rescue::default_scenario(),
/// TeamParameters{}): attributes left out keep its values, a <City> replaces its hand-placed
/// buildings, any <Ignition> replaces its ignitions and a <Team> its starting positions.
rapteam::Loaded<ScenarioFile> load_scenario(const std::filesystem::path& file);
/// The same from text; `name` stands for the file name in diagnostics.
rapteam::Loaded<ScenarioFile> load_scenario_from_text(std::string_view xml,
                                                  std::string_view name = "<inline>");

/// For `rapteam validate`: loads each scenario file, appends every error to `errors`, and
/// returns how many files loaded without one.
std::size_t check_scenario_files(const std::vector<std::filesystem::path>& files,
                                 std::vector<rapteam::Diagnostic>& errors);

/// The scenario as a file that load_scenario reads back to an equal scenario.
std::string to_scenario_xml(const ScenarioFile& file);

/// The XSD, as compiled into the library.
std::string_view scenario_xsd();

}  // namespace rapteam::rescue_team
