// The rescue domain's subcommands of `rapteam` (adapters/rescue/cli/), and the scenario files it
// lends to `rapteam validate`.
#pragma once

#include <rapteam/command/command.hpp>

namespace rapteam::cli {

void add_run_command(CLI::App& app);         ///< `rapteam run` (docs/rescue.md)
void add_experiment_command(CLI::App& app);  ///< `rapteam experiment`
void add_report_command(CLI::App& app);      ///< `rapteam report`

/// <Scenario> files, checked exactly as `rapteam run` loads them.
command::DocumentType scenario_document_type();

}  // namespace rapteam::cli
