// The rescue component's part of `rapteam validate`: scenario files, loaded exactly as
// `rapteam run` loads them (schema, ranges, the simulator's own checks).
#include <rapteam/rescue_cli/commands.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>

namespace rapteam::cli {

command::DocumentType scenario_document_type() {
  return {.root_element = "Scenario",
          .one = "scenario",
          .many = "scenarios",
          .check = [](const std::vector<std::filesystem::path>& files,
                      std::vector<rapteam::Diagnostic>& errors) {
            return rescue_team::check_scenario_files(files, errors);
          }};
}

}  // namespace rapteam::cli
