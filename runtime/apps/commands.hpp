// The subcommands that belong to the runtime itself (validate, test, bench). The components' own
// commands are declared in their cli headers (rapteam/sdv_cli/, rapteam/camera_cli/,
// rapteam/rescue_cli/); main.cpp gathers all of them.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rapteam/allocation/capability_model.hpp>
#include <rapteam/command/command.hpp>
#include <rapteam/proxy/adapter_registry.hpp>

namespace rapteam::cli {

/// `rapteam validate`; `more` are the document types the components of this build load, and
/// `adapters` the adapters they register (rosters are checked against their manifests).
void add_validate_command(CLI::App& app, std::vector<command::DocumentType> more,
                          std::shared_ptr<const proxy::AdapterRegistry> adapters);
/// `rapteam adapters`: lists `registry` (adapters_command.cpp).
void add_adapters_command(CLI::App& app, std::shared_ptr<const proxy::AdapterRegistry> registry);
void add_test_command(CLI::App& app);   // test_command.cpp
void add_bench_command(CLI::App& app);  // bench_command.cpp
/// A capability model read from a file (the rescue team's, from a scenario); throws
/// std::exception with the reason.
using CapabilityModelMaker =
    std::function<std::shared_ptr<const allocation::CapabilityModel>(const std::string& file)>;
/// `rapteam proxy`: proxies on the real clock, their RAPs made through `adapters`
/// (proxy_command.cpp); with `capability_models`, --rescue-scenario FILE gives them that model.
void add_proxy_command(CLI::App& app, std::shared_ptr<const proxy::AdapterRegistry> adapters,
                       CapabilityModelMaker capability_models = {});
/// `rapteam keys`: the team CA and a TLS certificate per proxy (keys_command.cpp).
void add_keys_command(CLI::App& app);
/// `rapteam journal inspect|check FILE`: a proxy's journal (journal_command.cpp; builds with
/// SQLite only, RAPTEAM_WITH_JOURNAL).
void add_journal_command(CLI::App& app);

/// The options of `rapteam run` for a team of one's own (--roster, --plans, --script;
/// run_team_command.cpp), on the run subcommand of whichever component owns it (the rescue
/// scenario run) or on one of their own (add_team_run_command).
struct TeamRunOptions {
  std::optional<std::string> roster;
  std::vector<std::string> plans;
  std::optional<std::string> script;

  /// Adds --roster, --plans, --script, and --json and --seed unless `run` has them already (then
  /// they mean the same here).
  void add_to(CLI::App& run);
  /// Runs the team when --roster, --plans or --script was given and returns true (throws
  /// CLI::RuntimeError with the exit status on failure); false to leave the run to its owner.
  bool run_if_asked() const;

 private:
  CLI::App* run_ = nullptr;
  // --json and --seed when `run` has none of its own (read through run_ either way).
  bool json_ = false;
  std::uint64_t seed_ = 0;
};

/// <TeamScript> files, for `rapteam validate` (run_team_command.cpp).
command::DocumentType team_script_document_type();

/// `rapteam run` in a build without the rescue component: a team of one's own only.
CLI::App* add_team_run_command(CLI::App& app, const std::shared_ptr<TeamRunOptions>& team);

/// Appends command::kExitStatusHelp to the footer of `cmd` and its subcommands, unless it has
/// one (exit_status.cpp).
void add_exit_status_help(CLI::App& cmd);
/// What `rapteam` exits with for a parse error, after printing it: help and version 0, a
/// command's own failure (CLI::RuntimeError) its status, and every other parse error of CLI11
/// (whose own codes are 105 to 114) command::kExitUsage.
int exit_status(CLI::App& app, const CLI::ParseError& error);

}  // namespace rapteam::cli
