// rapteam: the command-line tool. One subcommand per job; see `rapteam --help`. This file is the
// composition root: each component of this build adds its own commands here.
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <rapteam/proxy/adapter_registry.hpp>
#include <rapteam/testing/scripted_rap.hpp>

#include "commands.hpp"

#if RAPTEAM_WITH_SDV
#include <rapteam/sdv_adapter/roster_options.hpp>
#include <rapteam/sdv_cli/commands.hpp>
#endif
#if RAPTEAM_WITH_CAMERA
#include <rapteam/camera_adapter/roster_options.hpp>
#include <rapteam/camera_cli/commands.hpp>
#endif
#if RAPTEAM_WITH_RESCUE
#include <rapteam/rescue_cli/commands.hpp>
#include <rapteam/rescue_team/adapters.hpp>

#include "commands_processes.hpp"
#endif

namespace {

// The adapters of this build, each component registering its own: what `validate` checks
// rosters against and `adapters` lists. (`rapteam run` builds its team through a registry of its
// own, bound to the city it simulates.)
std::shared_ptr<const rapteam::proxy::AdapterRegistry> adapters_of_this_build() {
  auto registry = std::make_shared<rapteam::proxy::AdapterRegistry>();
  rapteam::testing::register_adapters(*registry);  // Adapter="scripted", for plan tests
#if RAPTEAM_WITH_SDV
  rapteam::sdv_adapter::register_adapters(*registry);
#endif
#if RAPTEAM_WITH_CAMERA
  rapteam::camera_adapter::register_adapters(*registry);
#endif
#if RAPTEAM_WITH_RESCUE
  rapteam::rescue_team::register_adapters(*registry);
#endif
  return registry;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rapteam: a runtime for teams of robots, agents and people"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "rapteam " RAPTEAM_VERSION);

  std::vector<rapteam::command::DocumentType> documents;
  // `rapteam run`: a team of one's own (--roster, --plans, --script) in every build, and the
  // rescue scenario when this build has the rescue component.
  auto team_run = std::make_shared<rapteam::cli::TeamRunOptions>();
#if RAPTEAM_WITH_RESCUE
  // --processes: the scenario across processes (run_processes.cpp).
  auto processes = std::make_shared<rapteam::cli::ProcessRunOptions>();
  CLI::App* run = rapteam::cli::add_run_command(
      app, [team_run] { return team_run->run_if_asked(); }, processes->hook(processes));
  team_run->add_to(*run);
  processes->add_to(*run);
  rapteam::cli::add_sim_command(app);
  rapteam::cli::add_experiment_command(app);
  rapteam::cli::add_report_command(app);
  documents.push_back(rapteam::cli::scenario_document_type());
#else
  rapteam::cli::add_team_run_command(app, team_run);
#endif
  documents.push_back(rapteam::cli::team_script_document_type());
  const auto adapters = adapters_of_this_build();
  rapteam::cli::add_validate_command(app, std::move(documents), adapters);
  rapteam::cli::add_adapters_command(app, adapters);
#if RAPTEAM_WITH_RESCUE
  rapteam::cli::add_proxy_command(app, adapters, rapteam::cli::rescue_capability_model);
#else
  rapteam::cli::add_proxy_command(app, adapters);
#endif
  rapteam::cli::add_test_command(app);
  rapteam::cli::add_bench_command(app);
  rapteam::cli::add_keys_command(app);
#if RAPTEAM_WITH_JOURNAL
  rapteam::cli::add_journal_command(app);
#endif
#if RAPTEAM_WITH_SDV
  rapteam::cli::add_sdv_command(app);
  rapteam::cli::add_vote_command(app);
#endif
#if RAPTEAM_WITH_CAMERA
  rapteam::cli::add_frame_command(app);
#endif

  // One exit-status convention for every command, said in every --help.
  app.footer(rapteam::command::kExitStatusHelp);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    rapteam::cli::add_exit_status_help(*sub);
  }
  app.failure_message([](const CLI::App* /*app*/, const CLI::Error& e) {
    return std::string("rapteam: error: ") + e.what() + "\nRun with --help for more information.\n";
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return rapteam::cli::exit_status(app, e);
  } catch (const std::exception& e) {
    // Commands handle their own expected failures; this is the last line against a crash.
    std::fprintf(stderr, "rapteam: error: %s\n", e.what());
    return rapteam::command::kExitUsage;
  }
  return 0;
}
