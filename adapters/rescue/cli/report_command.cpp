// `rapteam report [DB]`: what the store holds, printed and plotted again: every experiment's
// tables (recomputed from its stored runs), every run's summary, and for one run (--run) its
// score over time and, by replaying its stored scenario, its city map at chosen steps.
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/rescue/svg.hpp>
#include <rapteam/rescue_cli/commands.hpp>
#include <rapteam/rescue_team/experiment.hpp>
#include <rapteam/rescue_team/run_store.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>
#include <rapteam/rescue_team/summary_json.hpp>

#include "cli_support.hpp"

namespace rapteam::cli {

namespace {

using namespace rapteam::cli::rescue;
namespace rt = rapteam::rescue_team;

struct ReportArgs {
  std::string db = std::string(kDefaultDb);
  std::optional<std::int64_t> run;
  std::optional<std::string> svg;
  std::vector<int> map_steps;
  bool json = false;
};

// What the columns of the run list mean (the numbers a person reads there).
constexpr const char* kRunColumns =
    "\ndestroyed: share of the city destroyed by fire (seed 003's score; higher is worse)\n"
    "saved: civilians rescued\n"
    "chief roles: role-allocation roles escalated to the fire chief (Table 2's \"fire chief "
    "roles\"); every\n"
    "  escalation counts, so one role that comes back to him counts again\n";

void report_run(const rt::RunStore& store, const ReportArgs& args) {
  const auto stored = store.run(*args.run);
  if (!stored) {
    fail("report", fmt::format("{} has no run {}", args.db, *args.run));
  }
  const auto steps = store.steps(stored->id);
  if (args.json) {
    auto j = nlohmann::json::parse(rt::summary_to_json(stored->summary));
    j["run_id"] = stored->id;
    j["label"] = stored->label;
    j["created"] = stored->created;
    j["role_events"] = store.role_event_count(stored->id);
    nlohmann::json destroyed = nlohmann::json::array();
    for (const auto& s : steps) {
      destroyed.push_back(s.score.destroyed_share);
    }
    j["destroyed_share_by_step"] = destroyed;
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("run %lld: %s (stored %s)\n", static_cast<long long>(stored->id),
                stored->label.c_str(), stored->created.c_str());
    std::printf("%s", format_summary(stored->summary).c_str());
    std::printf("  role events                    %lld\n",
                static_cast<long long>(store.role_event_count(stored->id)));
  }
  if (!args.svg) {
    return;
  }
  std::vector<rapteam::rescue::ScoreSample> history;
  for (const auto& s : steps) {
    history.push_back(s.score);
  }
  std::ostringstream plot;
  rapteam::rescue::write_score_plot_svg(plot, history);
  write_file("report", fmt::format("{}-score.svg", *args.svg), plot.str());
  if (args.map_steps.empty()) {
    return;
  }
  if (!stored->replayable) {
    fail("report",
         "this run cannot be replayed for its maps: a person played the fire chief, or it ran "
         "across processes on the real clock (rapteam run --processes)");
  }
  // The city map at a step is the replay of the stored scenario to that step; the replay is
  // checked against the stored scores, so a map never shows a different run.
  auto file = rt::load_scenario_from_text(stored->scenario_xml, fmt::format("run {}", stored->id));
  if (!file.ok()) {
    for (const auto& e : file.errors) {
      std::fprintf(stderr, "%s\n", e.str().c_str());
    }
    fail("report", "the stored scenario does not load with this version of rapteam");
  }
  rt::TeamRun replay(*file.value);
  int last = 0;
  for (int m : args.map_steps) {
    last = std::max(last, m);
  }
  for (int step = 0; step <= last && step <= replay.file().scenario.steps; ++step) {
    if (step > 0) {
      replay.step();
    }
    const auto& now = replay.simulation().score();
    if (static_cast<std::size_t>(step) < steps.size() &&
        std::abs(now.destroyed_share -
                 steps[static_cast<std::size_t>(step)].score.destroyed_share) > 1e-12) {
      fail("report", fmt::format("the replay of run {} differs from the stored run at step {}: "
                                 "it was made with another version of rapteam",
                                 stored->id, step));
    }
    if (std::find(args.map_steps.begin(), args.map_steps.end(), step) != args.map_steps.end()) {
      std::ostringstream map;
      rapteam::rescue::write_city_map_svg(map, replay.simulation());
      write_file("report", fmt::format("{}-map-step{}.svg", *args.svg, step), map.str());
    }
  }
}

void report(const ReportArgs& args) {
  std::unique_ptr<rt::RunStore> store;
  try {
    // Reading never writes: a missing file is not created, an empty one not given a schema.
    store = std::make_unique<rt::RunStore>(args.db, rt::RunStoreOptions{.read_only = true});
  } catch (const rt::StoreError& e) {
    fail("report", e.what());
  }
  if (args.run) {
    report_run(*store, args);
    return;
  }
  const auto runs = store->runs();
  const auto experiments = store->experiments();
  if (args.json) {
    nlohmann::json j = {{"runs", nlohmann::json::array()},
                        {"experiments", nlohmann::json::array()}};
    for (const auto& r : runs) {
      j["runs"].push_back({{"id", r.id},
                           {"label", r.label},
                           {"created", r.created},
                           {"summary", nlohmann::json::parse(rt::summary_to_json(r.summary))}});
    }
    for (const auto& e : experiments) {
      j["experiments"].push_back(
          {{"id", e.id},
           {"created", e.created},
           {"parameters", nlohmann::json::parse(e.parameters_json, nullptr, false)}});
    }
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  if (runs.empty()) {
    std::printf("%s holds no runs yet\n", args.db.c_str());
    return;
  }
  for (const auto& e : experiments) {
    std::vector<rt::ExperimentRun> rows;
    for (const auto& r : runs) {
      if (r.experiment == e.id) {
        // The chief's name is the profile letter in experiment runs ("simulated-a" -> "A").
        std::string chief = r.summary.chief;
        if (chief.rfind("simulated-", 0) == 0) {
          chief = chief.substr(10);
          for (char& c : chief) {
            c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
          }
        }
        // The experiment's baseline runs have no chief: their own column, as the experiment
        // printed them.
        const std::string max_asked =
            chief == "none" ? std::string(rt::kNoChiefColumn) : r.summary.max_asked;
        rows.push_back({r.summary.brigades, max_asked, r.summary.seed, chief, r.summary});
      }
    }
    std::printf("experiment %lld (%s, %zu runs%s)\n", static_cast<long long>(e.id),
                e.created.c_str(), rows.size(), e.results_json.empty() ? ", unfinished" : "");
    const auto result = rt::tabulate(std::move(rows));
    std::printf("%s\n", rt::format_tables(result).c_str());
    if (args.svg) {
      write_file("report", fmt::format("{}-experiment{}.svg", *args.svg, e.id),
                 rt::experiment_svg(result));
    }
  }
  // The label comes last and whole: runs of one experiment differ only at its end (the chief).
  std::printf("%5s  %10s %6s %12s %9s  %s\n", "run", "destroyed", "saved", "chief roles",
              "messages", "label");
  for (const auto& r : runs) {
    std::printf("%5lld  %9.2f%% %6d %12llu %9llu  %s\n", static_cast<long long>(r.id),
                100.0 * r.summary.destroyed_share, r.summary.civilians_rescued,
                static_cast<unsigned long long>(r.summary.chief_roles),
                static_cast<unsigned long long>(r.summary.messages), r.label.c_str());
  }
  std::printf("%s", kRunColumns);
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  auto* cmd =
      app.add_subcommand("report",
                         "Print (and plot) the runs and experiments stored by `rapteam run` and "
                         "`rapteam experiment`");
  cmd->add_option("db", args->db, "The SQLite store")->capture_default_str();
  cmd->add_option("--run", args->run, "One run: its summary, and with --svg its plots");
  cmd->add_option("--svg", args->svg,
                  "Write PREFIX-score.svg (with --run) or PREFIX-experimentN.svg");
  cmd->add_option("--map-step", args->map_steps,
                  "With --run and --svg: replay the run and draw the city at these steps");
  cmd->add_flag("--json", args->json, "Print as JSON");
  cmd->callback([args] { report(*args); });
}

}  // namespace rapteam::cli
