// The rescue domain's subcommands of `rapteam` (adapters/rescue/cli/), and the scenario files it
// lends to `rapteam validate`.
#pragma once

#include <functional>

#include <rapteam/command/command.hpp>

namespace rapteam::cli {

/// `rapteam run` (docs/rescue.md); `first`, if given, runs before the scenario and returns true
/// when it did the run instead (a team of one's own, --roster), so the scenario does not run.
CLI::App* add_run_command(CLI::App& app, std::function<bool()> first = {});
void add_experiment_command(CLI::App& app);  ///< `rapteam experiment`
void add_report_command(CLI::App& app);      ///< `rapteam report`

/// <Scenario> files, checked exactly as `rapteam run` loads them.
command::DocumentType scenario_document_type();

}  // namespace rapteam::cli
