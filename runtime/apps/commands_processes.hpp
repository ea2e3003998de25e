// The rescue team as many processes (issue 13, item 4): `rapteam sim` (sim_command.cpp) and
// `rapteam run --processes` (run_processes.cpp). Built when the rescue component is.
#pragma once

#include <memory>
#include <string>

#include <rapteam/allocation/capability_model.hpp>
#include <rapteam/command/command.hpp>
#include <rapteam/rescue_cli/commands.hpp>

namespace rapteam::cli {

/// Wall-clock seconds per scenario step unless --step-seconds says otherwise.
inline constexpr double kDefaultStepSeconds = 0.05;

/// `rapteam sim`.
void add_sim_command(CLI::App& app);
/// `rapteam proxy --rescue-scenario FILE`: the rescue team's capability model on the city of the
/// scenario FILE, as a TeamRun gives its proxies (sim_command.cpp).
std::shared_ptr<const allocation::CapabilityModel> rescue_capability_model(const std::string& file);

/// The options `rapteam run --processes` adds to the run command.
struct ProcessRunOptions {
  bool processes = false;
  std::string transport = "tcp";
  double step_seconds = kDefaultStepSeconds;
  int proxies_per_process = 1;
  std::string keep;  ///< --keep-files DIR: the generated files stay there

  void add_to(CLI::App& run);
  /// What `add_run_command` calls: asked when --processes was given.
  ProcessRun hook(const std::shared_ptr<ProcessRunOptions>& self) const;
};

}  // namespace rapteam::cli
