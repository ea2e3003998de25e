// `rapteam experiment`: seed 003's experiment (section 5, Tables 1-3) on the simulated city, each
// run stored; prints the tables (or --json), writes a chart with --svg.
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
  bool json = false;
  std::optional<std::string> svg;
};

void experiment(const ExperimentArgs& args) {
  if (args.scenario) {
    command::require_readable_files({*args.scenario});
  }
  rt::ExperimentOptions options = rt::default_experiment();
  options.base = read_scenario("experiment", args.scenario);
  options.seeds = args.seeds;
  options.first_seed = args.first_seed;
  options.steps = args.steps;
  options.brigades = args.brigades;

  std::unique_ptr<rt::RunStore> store;
  std::optional<std::int64_t> experiment_id;
  if (!args.no_db) {
    try {
      store = std::make_unique<rt::RunStore>(args.db);
      const nlohmann::json parameters = {{"seeds", args.seeds},
                                         {"first_seed", args.first_seed},
                                         {"steps", args.steps},
                                         {"brigades", args.brigades},
                                         {"scenario", args.scenario.value_or("default")}};
      experiment_id = store->begin_experiment(parameters.dump(), now_stamp());
    } catch (const rt::StoreError& e) {
      fail("experiment", e.what());
    }
  }
  Progress progress("experiment");
  rt::ExperimentResult result;
  try {
    result = rt::run_experiment(options, [&](std::size_t i, std::size_t n,
                                             const rt::ExperimentRun& r, const rt::TeamRun& run) {
      const std::string label =
          fmt::format("experiment {}: {} brigades, maxAsked {}, seed {}, chief {}",
                      experiment_id.value_or(0), r.brigades, r.max_asked, r.seed, r.chief);
      if (store) {
        store->save_run(run, label, now_stamp(), experiment_id);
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
  if (store) {
    store->finish_experiment(*experiment_id, json);
  }
  if (args.svg) {
    write_file("experiment", *args.svg, rt::experiment_svg(result));
  }
  if (args.json) {
    std::printf("%s\n", json.c_str());
    return;
  }
  std::printf("%s", rt::format_tables(result).c_str());
  if (experiment_id) {
    std::printf("\nstored as experiment %lld in %s (rapteam report %s)\n",
                static_cast<long long>(*experiment_id), args.db.c_str(), args.db.c_str());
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
                  "Scenario file to start from (default: the embedded default scenario)");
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
  cmd->add_flag("--json", args->json, "Print every run and the tables as JSON");
  cmd->add_option("--svg", args->svg, "Write a chart of Tables 1 and 2 to this file");
  cmd->callback([args] { experiment(*args); });
}

}  // namespace rapteam::cli
