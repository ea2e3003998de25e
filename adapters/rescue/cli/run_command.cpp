// `rapteam run [SCENARIO.xml]`: one run of the rescue team on the simulated city, to the end, with
// a progress line, then a summary (or --json); stored in SQLite (--db), with SVGs on request.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/rescue/svg.hpp>
#include <rapteam/rescue_cli/commands.hpp>
#include <rapteam/rescue_team/run_store.hpp>
#include <rapteam/rescue_team/summary_json.hpp>
#include <rapteam/rescue_team/web_chief.hpp>

#include "cli_support.hpp"
#include "store_run.hpp"

namespace rapteam::cli {

namespace {

using namespace rapteam::cli::rescue;
namespace rt = rapteam::rescue_team;

struct RunArgs {
  std::optional<std::string> scenario;
  std::optional<std::uint64_t> seed;
  std::optional<int> steps;
  std::optional<int> brigades;
  std::optional<int> robots;
  std::optional<int> paramedics;
  std::optional<std::string> max_asked;
  std::optional<std::string> chief;
  std::optional<double> pace;
  std::optional<double> chief_timeout;
  std::string web_address = "127.0.0.1";
  std::uint16_t web_port = 0;
  std::string web_token;
  std::string db = std::string(kDefaultDb);
  bool no_db = false;
  double db_wait_s = 60.0;
  bool json = false;
  std::optional<std::string> svg;
  std::vector<int> map_steps;
};

std::string svg_name(const std::string& prefix, const std::string& what) {
  return fmt::format("{}-{}.svg", prefix, what);
}

void run(const RunArgs& args, const ProcessRun& processes) {
  if (args.scenario) {
    command::require_readable_files({*args.scenario});
  }
  rt::ScenarioFile file = read_scenario("run", args.scenario);
  auto& s = file.scenario;
  if (args.seed) {
    s.seed = *args.seed;
  }
  if (args.steps) {
    s.steps = *args.steps;
  }
  if (args.brigades || args.robots || args.paramedics) {
    rapteam::rescue::resize_team(s, args.brigades.value_or(s.team.brigades),
                                 args.robots.value_or(s.team.robots),
                                 args.paramedics.value_or(s.team.paramedics));
  }
  if (args.max_asked) {
    const auto parsed = top::MaxAsked::parse(*args.max_asked);
    if (!parsed) {
      fail("run",
           fmt::format("--max-asked must be a count (3), a percentage from 0% to 100% "
                       "(50%) or infinite; found '{}'",
                       *args.max_asked),
           2);
    }
    file.team.max_asked = *parsed;
  }
  if (args.chief) {
    const auto chief = rt::ChiefSpec::parse(*args.chief);
    if (!chief) {
      fail("run",
           fmt::format("--chief must be simulated-a, simulated-b, simulated-c, terminal, web, "
                       "autonomous or none; found '{}'",
                       *args.chief),
           2);
    }
    // The scenario's ChiefTokenFile stays: --chief picks who he is, not how he signs in.
    auto token_file = std::move(file.team.chief.token_file);
    const auto token_where = file.team.chief.token_where;
    file.team.chief = *chief;
    file.team.chief.token_file = std::move(token_file);
    file.team.chief.token_where = token_where;
  }
  const bool web_chief = file.team.chief.mode == rt::ChiefMode::Web;
  if (!web_chief && (args.pace || args.chief_timeout)) {
    fail("run", "--pace and --chief-timeout are for --chief=web", 2);
  }
  if (args.chief_timeout) {
    file.team.chief.timeout_s = *args.chief_timeout;
  }
  if (const auto problems = rapteam::rescue::validate(s); !problems.empty()) {
    for (const auto& p : problems) {
      std::fprintf(stderr, "rapteam run: %s\n", p.c_str());
    }
    fail("run", "the scenario is not valid with these options", 2);
  }

  std::vector<int> map_steps = args.map_steps;
  if (args.svg && map_steps.empty()) {
    map_steps = {0, s.steps / 2, s.steps};
  }
  std::unique_ptr<rt::RunStore> store;
  if (!args.no_db) {
    try {
      store = std::make_unique<rt::RunStore>(
          args.db, rt::RunStoreOptions{.read_only = false,
                                       .lock_wait = std::chrono::milliseconds(
                                           std::llround(args.db_wait_s * 1000.0))});
    } catch (const rt::StoreError& e) {
      fail("run", e.what());
    }
  }

  // Printed, then stored where it can be (see below); `save` stores it.
  auto report = [&](const rt::RunSummary& summary, double elapsed,
                    const std::function<SavedRun()>& save, const std::string& extra) {
    if (args.json) {
      const SavedRun saved = store ? save() : SavedRun{};
      auto j = nlohmann::json::parse(rt::summary_to_json(summary));
      j["elapsed_s"] = elapsed;
      if (saved.id) {
        j["run_id"] = *saved.id;
        j["db"] = saved.db;
      }
      std::printf("%s\n", j.dump().c_str());
      if (store && (!saved.id || saved.set_aside)) {
        throw CLI::RuntimeError(1);
      }
      return;
    }
    std::printf("%s", format_summary(summary).c_str());
    std::printf("  wall time                      %.2f s\n", elapsed);
    std::printf("%s", extra.c_str());
    std::fflush(stdout);
    if (!store) {
      return;
    }
    const SavedRun saved = save();
    if (saved.id) {
      std::printf("  stored as run %lld in %s (rapteam report %s --run %lld)\n",
                  static_cast<long long>(*saved.id), saved.db.c_str(), saved.db.c_str(),
                  static_cast<long long>(*saved.id));
    }
    if (!saved.id || saved.set_aside) {
      throw CLI::RuntimeError(1);
    }
  };
  if (processes.asked && processes.asked()) {
    if (args.svg) {
      fail("run", "--svg draws an in-process run only; leave it out with --processes", 2);
    }
    const auto started = std::chrono::steady_clock::now();
    Progress progress("run");
    rt::RunRecord record;
    try {
      record = processes.run(file, [&](int done, int total, const std::string& what) {
        progress.update(static_cast<std::size_t>(done), static_cast<std::size_t>(total), what);
      });
    } catch (const CLI::RuntimeError&) {
      throw;
    } catch (const std::exception& e) {
      fail("run", e.what());
    }
    progress.finish();
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const rt::RunSummary summary = record.summary;
    report(
        summary, elapsed,
        [&] {
          return save_run_or_set_aside(
              "run", *store, args.db, record,
              fmt::format("run across processes: {} brigades, maxAsked {}, seed {}, chief {}",
                          summary.brigades, summary.max_asked, summary.seed, summary.chief),
              now_stamp());
        },
        "");
    return;
  }

  rt::TeamRunOptions options;
  options.terminal_in = &std::cin;
  options.terminal_out = &std::cerr;
  rt::WebChiefOptions web;
  if (web_chief) {
    web.server.address = args.web_address;
    web.server.port = args.web_port;
    web.server.token = args.web_token;
    web.pace_s = args.pace;
    web.announce = &std::cerr;
    options.web = &web;
  }
  const auto started = std::chrono::steady_clock::now();
  std::unique_ptr<rt::TeamRun> team_run;
  try {
    team_run = std::make_unique<rt::TeamRun>(file, options);
  } catch (const std::exception& e) {
    fail("run", e.what());
  }
  auto write_map = [&](int step) {
    if (args.svg && std::find(map_steps.begin(), map_steps.end(), step) != map_steps.end()) {
      std::ostringstream out;
      rapteam::rescue::write_city_map_svg(out, team_run->simulation());
      write_file("run", svg_name(*args.svg, fmt::format("map-step{}", step)), out.str());
    }
  };
  write_map(0);
  Progress progress("run");
  team_run->run_to_end([&](int done, int total) {
    const auto& score = team_run->simulation().score();
    progress.update(static_cast<std::size_t>(done), static_cast<std::size_t>(total),
                    fmt::format("steps, {:.2f}% destroyed, {} buildings on fire, {} messages",
                                100.0 * score.destroyed_share, score.buildings_on_fire,
                                team_run->team().transport().counters().total_sent()));
    write_map(done);
  });
  progress.finish();
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  const rt::RunSummary summary = team_run->summary();
  if (args.svg) {
    std::ostringstream out;
    rapteam::rescue::write_score_plot_svg(out, team_run->simulation().score_history());
    write_file("run", svg_name(*args.svg, "score"), out.str());
  }
  // The summary is printed before the run is saved (text), or saved where it can be (JSON, which
  // names where): a store that cannot take the run never loses what was computed.
  auto save = [&]() -> SavedRun {
    return save_run_or_set_aside(
        "run", *store, args.db, *team_run,
        fmt::format("run: {} brigades, maxAsked {}, seed {}, chief {}", summary.brigades,
                    summary.max_asked, summary.seed, summary.chief),
        now_stamp());
  };
  report(summary, elapsed, save,
         args.svg ? fmt::format("  SVGs: {}-score.svg and {}-map-step*.svg\n", *args.svg, *args.svg)
                  : std::string());
}

}  // namespace

CLI::App* add_run_command(CLI::App& app, std::function<bool()> first, ProcessRun processes) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand(
      "run",
      "Run the rescue team (fire brigades, robots, paramedics, a fire chief) on a simulated city "
      "to the end and print a summary; without SCENARIO the embedded default scenario. With "
      "--roster, --plans and --script: a team of your own instead");
  cmd->add_option("scenario", args->scenario,
                  "Scenario file (<Scenario>, plans/rescue/scenario.xsd)");
  cmd->add_option("--seed", args->seed, "The city's seed (and the team's, unless the file sets it)")
      ->check(command::seed_check());
  cmd->add_option("--steps", args->steps, "Steps to run (30 simulated seconds each)")
      ->check(CLI::Range(1, rapteam::rescue::ScenarioLimits::kMaxSteps));
  cmd->add_option("--brigades", args->brigades, "Number of fire brigades")
      ->check(CLI::Range(0, rapteam::rescue::ScenarioLimits::kMaxBrigades));
  cmd->add_option("--robots", args->robots, "Number of search robots")
      ->check(CLI::Range(0, rapteam::rescue::ScenarioLimits::kMaxRobots));
  cmd->add_option("--paramedics", args->paramedics, "Number of paramedics")
      ->check(CLI::Range(0, rapteam::rescue::ScenarioLimits::kMaxParamedics));
  cmd->add_option("--max-asked", args->max_asked,
                  "maxAsked (seed 003, Algorithm 3): 0%, 100%, a count, or infinite");
  cmd->add_option("--chief", args->chief,
                  "The fire chief: simulated-a|simulated-b|simulated-c (seed 003 Table 3), "
                  "terminal (you, at this terminal), web (you, at the console page this "
                  "prints the address of), autonomous (his proxy decides), none");
  cmd->add_option("--pace", args->pace,
                  "--chief=web: wall-clock seconds each step lasts at least (default: the run "
                  "waits for you while a task is unanswered and runs on otherwise)")
      ->check(CLI::Range(0.0, 3600.0));
  cmd->add_option("--chief-timeout", args->chief_timeout,
                  "--chief=web: seconds of team time you have for a task before your proxy "
                  "takes it back (Perform=\"ask-then-decide\"; default 30)")
      ->check(CLI::Range(0.001, 86400.0));
  cmd->add_option("--web-address", args->web_address,
                  "--chief=web: the address the console listens on (loopback unless told)")
      ->capture_default_str();
  cmd->add_option("--web-port", args->web_port, "--chief=web: its port (0: any free port)")
      ->capture_default_str();
  cmd->add_option("--web-token", args->web_token,
                  "--chief=web: the sign-in token (default: the one in the scenario's "
                  "ChiefTokenFile, else a new one, printed in the address)");
  cmd->add_option("--db", args->db, "SQLite file the run is stored in")->capture_default_str();
  cmd->add_flag("--no-db", args->no_db, "Do not store the run");
  cmd->add_option("--db-wait", args->db_wait_s,
                  "Seconds to wait for another program that holds --db before the run is "
                  "stored in a side file (DB.unsaved-STAMP.db) instead")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print the summary as one JSON object");
  cmd->add_option("--svg", args->svg,
                  "Write PREFIX-score.svg and PREFIX-map-stepN.svg (city maps at --map-step)");
  cmd->add_option("--map-step", args->map_steps,
                  "Steps to draw the city at (default with --svg: start, middle, end)");
  cmd->footer(
      "Exit status: 0 on success, 1 if the scenario (or the team's files) or the store has an "
      "error (a run the store did not take is printed and kept in a side file), 2 for bad usage "
      "(an unknown option, a value out of range, a missing file).\nSee docs/rescue.md; for a team "
      "of your own, docs/testing-plans.md.");
  cmd->callback([args, first = std::move(first), processes = std::move(processes)] {
    if (first && first()) {
      return;
    }
    run(*args, processes);
  });
  return cmd;
}

}  // namespace rapteam::cli
