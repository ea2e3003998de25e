// Seed 003's experiment (section 5.2, Tables 1-3): teams of 3 and 10 fire brigades with one fire
// chief, maxAsked 0%, 100% and infinite, several seeds, 100 steps of 30 s, robots left out as in
// the seed. Every configuration is run with each simulated chief (A, B, C), so Tables 1 and 2
// average over the three chiefs as the seed's did over its three people, and Table 3 groups the
// same runs by chief.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <rapteam/rescue_team/parameters.hpp>
#include <rapteam/rescue_team/team_run.hpp>

namespace rapteam::rescue_team {

struct ExperimentOptions {
  /// The scenario every run starts from (its team size, maxAsked, chief and seed are replaced).
  ScenarioFile base;
  std::vector<int> brigades = {3, 10};
  std::vector<top::MaxAsked> max_asked = {top::MaxAsked::percent(0), top::MaxAsked::percent(100),
                                          top::MaxAsked::infinite()};
  std::vector<ChiefSpec> chiefs;  ///< default (empty): chiefs A, B and C
  int seeds = 5;
  std::uint64_t first_seed = 1;
  int steps = 100;
  /// A baseline per team size and seed: the team without a chief (and so without headquarters),
  /// its own column of Table 1 (kNoChiefColumn).
  bool without_chief = true;
  int robots = 0;  ///< seed 003, 5.2: "we have omitted robots from the team"
  int paramedics = 0;
};

/// The base scenario of the experiment: the seed's regime (seed_regime_scenario(): a small
/// wooden city, two predetermined fires, fixed starts, trapped civilians), robots left out.
ExperimentOptions default_experiment();

/// plans/rescue/scenarios/seed-regime.xml, compiled into the library (docs/rescue.md, "The
/// seed's experiment in the seed's regime").
ScenarioFile seed_regime_scenario();

/// The max_asked label of the baseline runs without a chief.
inline constexpr std::string_view kNoChiefColumn = "no chief";

struct ExperimentRun {
  int brigades = 0;
  std::string max_asked;
  std::uint64_t seed = 0;
  std::string chief;
  RunSummary summary;
};

/// Mean and sample standard deviation.
struct Stat {
  double mean = 0.0;
  double sd = 0.0;
  int n = 0;
};
Stat stat_of(const std::vector<double>& values);

/// One configuration (Tables 1 and 2).
struct ConfigurationRow {
  int brigades = 0;
  std::string max_asked;
  Stat destroyed_percent;  ///< Table 1: share of the city destroyed, in percent
  Stat chief_roles;        ///< Table 2: fire chief roles
  Stat chief_performed;    ///< Table 2: tasks performed
  Stat performed_percent;  ///< Table 2: % tasks performed (runs where he had roles)
};

/// One chief (Table 3), over every configuration in which he was asked anything.
struct ChiefRow {
  std::string chief;
  Stat destroyed_percent;
  Stat chief_performed;
  Stat performed_percent;
};

struct ExperimentResult {
  std::vector<ExperimentRun> runs;
  std::vector<ConfigurationRow> configurations;
  std::vector<ChiefRow> chiefs;
};

/// The runs of an experiment in the order they are made.
std::vector<ScenarioFile> experiment_scenarios(const ExperimentOptions& options);

/// Runs every configuration; `each(index, total, run, team_run)` after each run (to store it and
/// show progress).
ExperimentResult run_experiment(
    const ExperimentOptions& options,
    const std::function<void(std::size_t, std::size_t, const ExperimentRun&, const TeamRun&)>&
        each = {});

/// Builds the tables from runs (also used by `rapteam report` on stored runs).
ExperimentResult tabulate(std::vector<ExperimentRun> runs);

/// Seed 003's published values, for the tables beside ours (mean and sd; Table 3: mean only).
struct SeedCell {
  double mean = 0.0;
  double sd = 0.0;
};
/// Table 1 (destroyed, 0-100): brigades 3 or 10, max_asked "0%", "100%", "infinite".
std::optional<SeedCell> seed_table1(int brigades, const std::string& max_asked);
/// Table 2 (fire chief roles, tasks performed, % tasks performed); maxAsked infinite is not in it.
struct SeedTable2Row {
  SeedCell chief_roles;
  SeedCell performed;
  SeedCell performed_percent;
};
std::optional<SeedTable2Row> seed_table2(int brigades, const std::string& max_asked);
/// Table 3 (score, higher better; tasks performed; % performed) for chiefs "A", "B", "C".
struct SeedTable3Row {
  double score = 0.0;
  double performed = 0.0;
  double performed_percent = 0.0;
};
std::optional<SeedTable3Row> seed_table3(const std::string& chief);

/// Whether `a` is below `b` by more than the noise: the difference of the means against twice
/// its standard error, sqrt(sd_a^2 / n_a + sd_b^2 / n_b).
enum class Verdict { Below, Above, WithinNoise };
Verdict compare(const Stat& a, const Stat& b);

/// Tables 1-3 as text, ours beside the seed's ("mean (sd)"), then the seed's three findings
/// (3 brigades: 0% best and infinite worst; 10 brigades: 0% worse than 100%; 10 brigades: more
/// chief roles at 0% than at 100%), each said to reproduce, to be reversed, or to be within the
/// noise.
std::string format_tables(const ExperimentResult& result);
/// The rows as JSON: {"runs": [...], "table1_2": [...], "table3": [...]}.
std::string experiment_json(const ExperimentResult& result, int indent = 2);
/// A chart of Tables 1 and 2: destroyed share and fire chief roles per configuration, with
/// standard deviation bars.
std::string experiment_svg(const ExperimentResult& result);

}  // namespace rapteam::rescue_team
