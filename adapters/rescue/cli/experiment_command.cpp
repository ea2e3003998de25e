// `rapteam experiment`: seed 003's experiment (section 5, Tables 1-3) on the simulated city, each
// run stored; prints the tables (or --json), writes a chart with --svg.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/rescue_cli/commands.hpp>
#include <rapteam/rescue_team/experiment.hpp>
#include <rapteam/rescue_team/run_store.hpp>

#include "cli_support.hpp"
#include "store_run.hpp"

namespace rapteam::cli {

namespace {

using namespace rapteam::cli::rescue;
namespace rt = rapteam::rescue_team;

struct ExperimentArgs {
  std::optional<std::string> scenario;
  int seeds = 5;
  std::uint64_t first_seed = 1;
  int steps = 100;
  std::vector<int> brigades = {3, 10};
  std::string db = std::string(kDefaultDb);
  bool no_db = false;
  double db_wait_s = 60.0;
  bool json = false;
  bool camera = false;
  bool crowd = false;
  std::optional<std::string> svg;
};

void experiment(const ExperimentArgs& args) {
  if (args.scenario) {
    command::require_readable_files({*args.scenario});
  }
  rt::ExperimentOptions options = rt::default_experiment();
  if (args.scenario) {
    options.base = read_scenario("experiment", args.scenario);
  }
  // The camera over the city and the crowd feed the chief's knowledge (docs/rescue.md).
  options.base.team.camera.enabled = options.base.team.camera.enabled || args.camera;
  options.base.team.crowd.enabled = options.base.team.crowd.enabled || args.crowd;
  options.seeds = args.seeds;
  options.first_seed = args.first_seed;
  options.steps = args.steps;
  options.brigades = args.brigades;

  std::unique_ptr<rt::RunStore> store;
  std::optional<std::int64_t> experiment_id;
  if (!args.no_db) {
    try {
      store = std::make_unique<rt::RunStore>(
          args.db, rt::RunStoreOptions{.read_only = false,
                                       .lock_wait = std::chrono::milliseconds(
                                           std::llround(args.db_wait_s * 1000.0))});
      const nlohmann::json parameters = {{"seeds", args.seeds},
                                         {"first_seed", args.first_seed},
                                         {"steps", args.steps},
                                         {"brigades", args.brigades},
                                         {"camera", options.base.team.camera.enabled},
                                         {"crowd", options.base.team.crowd.enabled},
                                         {"scenario", args.scenario.value_or("seed-regime")}};
      experiment_id = store->begin_experiment(parameters.dump(), now_stamp());
    } catch (const rt::StoreError& e) {
      fail("experiment", e.what());
    }
  }
  Progress progress("experiment");
  rt::ExperimentResult result;
  std::size_t runs_not_in_store = 0;
  try {
    result = rt::run_experiment(options, [&](std::size_t i, std::size_t n,
                                             const rt::ExperimentRun& r, const rt::TeamRun& run) {
      const std::string label =
          fmt::format("experiment {}: {} brigades, maxAsked {}, seed {}, chief {}",
                      experiment_id.value_or(0), r.brigades, r.max_asked, r.seed, r.chief);
      // A run the store cannot take goes to a side store, and the experiment goes on: a
      // computed run is never lost (issue 10, item 11).
      if (store) {
        const SavedRun saved = save_run_or_set_aside("experiment", *store, args.db, run, label,
                                                     now_stamp(), experiment_id);
        if (!saved.id || saved.set_aside) {
          ++runs_not_in_store;
        }
      }
      progress.update(
          i, n,
          fmt::format("runs ({} brigades, maxAsked {}, seed {}, chief {}: {:.2f}% "
                      "destroyed)",
                      r.brigades, r.max_asked, r.seed, r.chief, 100.0 * r.summary.destroyed_share));
    });
  } catch (const rt::StoreError& e) {
    progress.finish();
    fail("experiment", e.what());
  }
  progress.finish();
  const std::string json = rt::experiment_json(result);
  bool finished = true;
  if (store) {
    try {
      store->finish_experiment(*experiment_id, json);
    } catch (const rt::StoreError& e) {
      // The tables are printed below all the same; `rapteam report` recomputes them from the runs.
      std::fprintf(stderr, "rapteam experiment: could not store the tables in %s: %s\n",
                   args.db.c_str(), e.what());
      finished = false;
    }
  }
  if (args.svg) {
    write_file("experiment", *args.svg, rt::experiment_svg(result));
  }
  if (args.json) {
    std::printf("%s\n", json.c_str());
  } else {
    std::printf("%s", rt::format_tables(result).c_str());
    if (experiment_id) {
      std::printf("\nstored as experiment %lld in %s (rapteam report %s)\n",
                  static_cast<long long>(*experiment_id), args.db.c_str(), args.db.c_str());
    }
  }
  if (runs_not_in_store > 0 || !finished) {
    if (runs_not_in_store > 0) {
      std::fprintf(stderr, "rapteam experiment: %zu run(s) are not in %s (see above)\n",
                   runs_not_in_store, args.db.c_str());
    }
    throw CLI::RuntimeError(command::kExitFailed);
  }
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  auto args = std::make_shared<ExperimentArgs>();
  auto* cmd = app.add_subcommand(
      "experiment",
      "Seed 003's experiment: 3 and 10 brigades x maxAsked 0%, 100%, infinite x seeds x chiefs "
      "A, B, C; prints Tables 1-3");
  cmd->add_option("scenario", args->scenario,
                  "Scenario file to start from (default: the embedded seed-regime scenario, "
                  "plans/rescue/scenarios/seed-regime.xml)");
  cmd->add_option("--seeds", args->seeds, "Seeds per configuration and chief")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--first-seed", args->first_seed, "The first seed")
      ->check(command::seed_check())
      ->capture_default_str();
  cmd->add_option("--steps", args->steps, "Steps per run")
      ->check(CLI::Range(1, rapteam::rescue::ScenarioLimits::kMaxSteps))
      ->capture_default_str();
  cmd->add_option("--brigades", args->brigades, "Team sizes")
      ->check(CLI::Range(1, rapteam::rescue::ScenarioLimits::kMaxBrigades))
      ->capture_default_str();
  cmd->add_option("--db", args->db, "SQLite file the runs are stored in")->capture_default_str();
  cmd->add_flag("--no-db", args->no_db, "Do not store the runs");
  cmd->add_option("--db-wait", args->db_wait_s,
                  "Seconds each save waits for another program that holds --db before the run "
                  "is stored in a side file (DB.unsaved-STAMP.db) instead")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print every run and the tables as JSON");
  cmd->add_flag("--camera", args->camera,
                "A camera over the city: the chief sees the severity of the fires in frame");
  cmd->add_flag("--crowd", args->crowd,
                "A crowd determines priorities: the fires it agrees on get a higher priority");
  cmd->add_option("--svg", args->svg, "Write a chart of Tables 1 and 2 to this file");
  cmd->callback([args] { experiment(*args); });
}

}  // namespace rapteam::cli
