// The rescue domain's subcommands of `rapteam` (adapters/rescue/cli/), and the scenario files it
// lends to `rapteam validate`.
#pragma once

#include <functional>
#include <string>

#include <rapteam/command/command.hpp>
#include <rapteam/rescue_team/run_record.hpp>

namespace rapteam::cli {

/// `rapteam run --processes`: the scenario run across processes by whoever can start them (the
/// rapteam program, runtime/apps/run_processes.cpp), printed and stored here as any run.
struct ProcessRun {
  /// Whether this run is asked to run across processes (--processes).
  std::function<bool()> asked;
  /// Runs `file` to the end and returns its record; `progress(done, total, what)` after each
  /// step. Throws std::exception with the reason when the run cannot be done.
  std::function<rescue_team::RunRecord(
      const rescue_team::ScenarioFile& file,
      const std::function<void(int, int, const std::string&)>& progress)>
      run;
};

/// `rapteam run` (docs/rescue.md); `first`, if given, runs before the scenario and returns true
/// when it did the run instead (a team of one's own, --roster), so the scenario does not run;
/// `processes`, if given and asked, runs the scenario across processes instead of in this one.
CLI::App* add_run_command(CLI::App& app, std::function<bool()> first = {},
                          ProcessRun processes = {});
void add_experiment_command(CLI::App& app);  ///< `rapteam experiment`
void add_report_command(CLI::App& app);      ///< `rapteam report`

/// <Scenario> files, checked exactly as `rapteam run` loads them.
command::DocumentType scenario_document_type();

}  // namespace rapteam::cli
