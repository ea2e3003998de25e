#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/rescue_team/experiment.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>
#include <rapteam/rescue_team/summary_json.hpp>

namespace rapteam::rescue_team {

namespace embedded {
std::string_view seed_regime_xml();  // plans/rescue/scenarios/seed-regime.xml
}  // namespace embedded

ScenarioFile seed_regime_scenario() {
  auto loaded = load_scenario_from_text(embedded::seed_regime_xml(), "seed-regime.xml");
  if (!loaded.ok()) {
    throw std::logic_error("the embedded seed-regime.xml does not load: " +
                           loaded.errors.front().str());
  }
  return std::move(*loaded.value);
}

ExperimentOptions default_experiment() {
  ExperimentOptions o;
  o.base = seed_regime_scenario();
  return o;
}

std::optional<SeedCell> seed_table1(int brigades, const std::string& max_asked) {
  // Seed 003, Table 1: "Domain-level performance scores".
  if (brigades == 3) {
    if (max_asked == "0%")
      return SeedCell{58, 3.56};
    if (max_asked == "100%")
      return SeedCell{73, 16.97};
    if (max_asked == "infinite")
      return SeedCell{74, 0.71};
  } else if (brigades == 10) {
    if (max_asked == "0%")
      return SeedCell{52, 19.09};
    if (max_asked == "100%")
      return SeedCell{42, 14.00};
    if (max_asked == "infinite")
      return SeedCell{73, 4.24};
  }
  return std::nullopt;
}

std::optional<SeedTable2Row> seed_table2(int brigades, const std::string& max_asked) {
  // Seed 003, Table 2 (its first, unlabelled column is left out: 116, 146, 103, 98).
  if (brigades == 3) {
    if (max_asked == "0%")
      return SeedTable2Row{{401, 51.81}, {27, 6.55}, {23.29, 6.51}};
    if (max_asked == "100%")
      return SeedTable2Row{{407, 54.45}, {24, 6.36}, {16.02, 0.63}};
  } else if (brigades == 10) {
    if (max_asked == "0%")
      return SeedTable2Row{{864, 79.90}, {67, 2.83}, {14.49, 2.13}};
    if (max_asked == "100%")
      return SeedTable2Row{{563, 182.95}, {41, 8.38}, {48.06, 19.32}};
  }
  return std::nullopt;
}

std::optional<SeedTable3Row> seed_table3(const std::string& chief) {
  if (chief == "A")
    return SeedTable3Row{0.61, 25, 28};
  if (chief == "B")
    return SeedTable3Row{0.59, 40, 56};
  if (chief == "C")
    return SeedTable3Row{0.31, 42, 32};
  return std::nullopt;
}

Verdict compare(const Stat& a, const Stat& b) {
  if (a.n == 0 || b.n == 0) {
    return Verdict::WithinNoise;
  }
  const double se = std::sqrt(a.sd * a.sd / a.n + b.sd * b.sd / b.n);
  const double d = a.mean - b.mean;
  if (std::abs(d) <= 2.0 * se) {
    return Verdict::WithinNoise;
  }
  return d < 0 ? Verdict::Below : Verdict::Above;
}

Stat stat_of(const std::vector<double>& values) {
  Stat s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) {
    return s;
  }
  double sum = 0.0;
  for (double v : values) {
    sum += v;
  }
  s.mean = sum / s.n;
  if (s.n > 1) {
    double sq = 0.0;
    for (double v : values) {
      sq += (v - s.mean) * (v - s.mean);
    }
    s.sd = std::sqrt(sq / (s.n - 1));
  }
  return s;
}

std::vector<ScenarioFile> experiment_scenarios(const ExperimentOptions& options) {
  std::vector<ChiefSpec> chiefs = options.chiefs;
  if (chiefs.empty()) {
    chiefs = {ChiefSpec{ChiefMode::Simulated, chief_a()},
              ChiefSpec{ChiefMode::Simulated, chief_b()},
              ChiefSpec{ChiefMode::Simulated, chief_c()}};
  }
  std::vector<ScenarioFile> out;
  for (int brigades : options.brigades) {
    for (const auto& max_asked : options.max_asked) {
      for (int i = 0; i < options.seeds; ++i) {
        for (const auto& chief : chiefs) {
          ScenarioFile f = options.base;
          rescue::resize_team(f.scenario, brigades, options.robots, options.paramedics);
          f.scenario.steps = options.steps;
          f.scenario.seed = options.first_seed + static_cast<std::uint64_t>(i);
          f.team.max_asked = max_asked;
          f.team.chief = chief;
          f.team.team_seed.reset();
          out.push_back(std::move(f));
        }
      }
    }
    for (int i = 0; options.without_chief && i < options.seeds; ++i) {
      ScenarioFile f = options.base;
      rescue::resize_team(f.scenario, brigades, options.robots, options.paramedics);
      f.scenario.steps = options.steps;
      f.scenario.seed = options.first_seed + static_cast<std::uint64_t>(i);
      f.team.max_asked = top::MaxAsked::infinite();
      f.team.chief = ChiefSpec{ChiefMode::None, {}};
      f.team.team_seed.reset();
      out.push_back(std::move(f));
    }
  }
  return out;
}

ExperimentResult run_experiment(
    const ExperimentOptions& options,
    const std::function<void(std::size_t, std::size_t, const ExperimentRun&, const TeamRun&)>&
        each) {
  const auto scenarios = experiment_scenarios(options);
  std::vector<ExperimentRun> runs;
  runs.reserve(scenarios.size());
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    TeamRunOptions run_options;
    TeamRun run(scenarios[i], run_options);
    run.run_to_end();
    ExperimentRun r;
    r.brigades = scenarios[i].scenario.team.brigades;
    const bool no_chief = scenarios[i].team.chief.mode == ChiefMode::None;
    r.max_asked = no_chief ? std::string(kNoChiefColumn) : scenarios[i].team.max_asked->str();
    r.seed = scenarios[i].scenario.seed;
    r.chief = no_chief ? "none" : scenarios[i].team.chief.profile.name;
    r.summary = run.summary();
    if (each) {
      each(i + 1, scenarios.size(), r, run);
    }
    runs.push_back(std::move(r));
  }
  return tabulate(std::move(runs));
}

ExperimentResult tabulate(std::vector<ExperimentRun> runs) {
  ExperimentResult result;
  // Configurations and chiefs in the order they first appear.
  std::vector<std::pair<int, std::string>> configs;
  std::vector<std::string> chiefs;
  for (const auto& r : runs) {
    if (std::find(configs.begin(), configs.end(), std::pair{r.brigades, r.max_asked}) ==
        configs.end()) {
      configs.emplace_back(r.brigades, r.max_asked);
    }
    if (r.chief != "none" && std::find(chiefs.begin(), chiefs.end(), r.chief) == chiefs.end()) {
      chiefs.push_back(r.chief);
    }
  }
  for (const auto& [brigades, max_asked] : configs) {
    std::vector<double> destroyed, roles, performed, percent;
    for (const auto& r : runs) {
      if (r.brigades != brigades || r.max_asked != max_asked) {
        continue;
      }
      destroyed.push_back(100.0 * r.summary.destroyed_share);
      roles.push_back(static_cast<double>(r.summary.chief_roles));
      performed.push_back(static_cast<double>(r.summary.chief_performed));
      if (r.summary.chief_roles > 0) {
        percent.push_back(100.0 * r.summary.chief_performed_share);
      }
    }
    result.configurations.push_back({brigades, max_asked, stat_of(destroyed), stat_of(roles),
                                     stat_of(performed), stat_of(percent)});
  }
  for (const auto& chief : chiefs) {
    std::vector<double> destroyed, performed, percent;
    for (const auto& r : runs) {
      // Table 3 is about the chief's behaviour: runs where he was never asked (maxAsked
      // infinite) say nothing about him.
      if (r.chief != chief || r.summary.chief_roles == 0) {
        continue;
      }
      destroyed.push_back(100.0 * r.summary.destroyed_share);
      performed.push_back(static_cast<double>(r.summary.chief_performed));
      percent.push_back(100.0 * r.summary.chief_performed_share);
    }
    result.chiefs.push_back({chief, stat_of(destroyed), stat_of(performed), stat_of(percent)});
  }
  result.runs = std::move(runs);
  return result;
}

namespace {

std::string cell(const Stat& s, int decimals = 1) {
  if (s.n == 0) {
    return "-";
  }
  return fmt::format("{:.{}f} ({:.{}f})", s.mean, decimals, s.sd, decimals);
}

}  // namespace

namespace {

std::string seed_cell(const std::optional<SeedCell>& c, int decimals = 0) {
  if (!c) {
    return "-";
  }
  return fmt::format("{:.{}f} ({:.2f})", c->mean, decimals, c->sd);
}

const char* verdict_text(Verdict v, Verdict expected) {
  if (v == Verdict::WithinNoise) {
    return "within the noise";
  }
  return v == expected ? "reproduces" : "reversed, outside the noise";
}

}  // namespace

std::string format_tables(const ExperimentResult& result) {
  std::string out;
  std::vector<std::string> columns;
  std::vector<int> rows;
  for (const auto& c : result.configurations) {
    if (std::find(columns.begin(), columns.end(), c.max_asked) == columns.end()) {
      columns.push_back(c.max_asked);
    }
    if (std::find(rows.begin(), rows.end(), c.brigades) == rows.end()) {
      rows.push_back(c.brigades);
    }
  }
  auto find = [&](int brigades, const std::string& max_asked) -> const ConfigurationRow* {
    for (const auto& c : result.configurations) {
      if (c.brigades == brigades && c.max_asked == max_asked) {
        return &c;
      }
    }
    return nullptr;
  };
  const int runs_per_cell =
      result.configurations.empty() ? 0 : result.configurations.front().destroyed_percent.n;
  out += fmt::format(
      "Table 1: share of the city destroyed by fire, 0-100 (higher is worse); mean (sd) of {} "
      "runs here, the seed's beside\n",
      runs_per_cell);
  out += fmt::format("{:>10}", "# brigades");
  for (const auto& c : columns) {
    out += fmt::format("  {:>16}  {:>13}", "maxAsked=" + c, "seed");
  }
  out += "\n";
  for (int b : rows) {
    out += fmt::format("{:>10}", b);
    for (const auto& c : columns) {
      const auto* row = find(b, c);
      out += fmt::format("  {:>16}  {:>13}", row != nullptr ? cell(row->destroyed_percent, 2) : "-",
                         seed_cell(seed_table1(b, c)));
    }
    out += "\n";
  }
  out += "\nTable 2: role and fire-chief task metrics; mean (sd), the seed's in brackets\n";
  out += fmt::format("{:>10}  {:>10}  {:>16}  {:>16}  {:>16}  {:>16}  {:>16}  {:>16}\n",
                     "# brigades", "maxAsked", "fire chief roles", "[seed]", "tasks performed",
                     "[seed]", "% performed", "[seed]");
  for (int b : rows) {
    for (const auto& c : columns) {
      const auto* row = find(b, c);
      if (row == nullptr || c == kNoChiefColumn) {
        continue;
      }
      const auto seed = seed_table2(b, c);
      out += fmt::format("{:>10}  {:>10}  {:>16}  {:>16}  {:>16}  {:>16}  {:>16}  {:>16}\n", b, c,
                         cell(row->chief_roles), seed ? seed_cell(seed->chief_roles) : "-",
                         cell(row->chief_performed), seed ? seed_cell(seed->performed) : "-",
                         cell(row->performed_percent),
                         seed ? seed_cell(seed->performed_percent, 2) : "-");
    }
  }
  out +=
      "\nTable 3: statistics for each fire chief (runs in which he was given tasks); mean (sd); "
      "score = 1 - destroyed share (higher is better), the seed's in brackets\n";
  out +=
      fmt::format("{:>10}  {:>5}  {:>14}  {:>7}  {:>16}  {:>7}  {:>14}  {:>7}\n", "fire chief",
                  "runs", "score", "[seed]", "tasks performed", "[seed]", "% performed", "[seed]");
  for (const auto& c : result.chiefs) {
    Stat score = c.destroyed_percent;
    score.mean = 1.0 - score.mean / 100.0;
    score.sd /= 100.0;
    const auto seed = seed_table3(c.chief);
    out += fmt::format(
        "{:>10}  {:>5}  {:>14}  {:>7}  {:>16}  {:>7}  {:>14}  {:>7}\n", c.chief,
        c.destroyed_percent.n, cell(score, 2), seed ? fmt::format("{:.2f}", seed->score) : "-",
        cell(c.chief_performed), seed ? fmt::format("{:.0f}", seed->performed) : "-",
        cell(c.performed_percent), seed ? fmt::format("{:.0f}%", seed->performed_percent) : "-");
  }
  // The seed's findings, each against the noise (twice the standard error of the difference).
  const auto* b3_0 = find(3, "0%");
  const auto* b3_100 = find(3, "100%");
  const auto* b3_inf = find(3, "infinite");
  const auto* b10_0 = find(10, "0%");
  const auto* b10_100 = find(10, "100%");
  std::string findings;
  if (b3_0 != nullptr && b3_100 != nullptr && b3_inf != nullptr) {
    findings += fmt::format(
        "  3 brigades, asking early best: 0% below 100%: {}; 0% below infinite: {}\n",
        verdict_text(compare(b3_0->destroyed_percent, b3_100->destroyed_percent), Verdict::Below),
        verdict_text(compare(b3_0->destroyed_percent, b3_inf->destroyed_percent), Verdict::Below));
    findings +=
        fmt::format("  3 brigades, never asking worst: infinite above 100%: {}\n",
                    verdict_text(compare(b3_inf->destroyed_percent, b3_100->destroyed_percent),
                                 Verdict::Above));
  }
  for (int b : rows) {
    const auto* none = find(b, std::string(kNoChiefColumn));
    const auto* inf = find(b, "infinite");
    if (none != nullptr && inf != nullptr) {
      findings += fmt::format(
          "  {} brigades, the team without a chief (no headquarters) against maxAsked infinite "
          "(headquarters' alarms, never asked): no chief above infinite: {}\n",
          b,
          verdict_text(compare(none->destroyed_percent, inf->destroyed_percent), Verdict::Above));
    }
  }
  if (b10_0 != nullptr && b10_100 != nullptr) {
    findings +=
        fmt::format("  10 brigades, asking early worse than late: 0% above 100%: {}\n",
                    verdict_text(compare(b10_0->destroyed_percent, b10_100->destroyed_percent),
                                 Verdict::Above));
    findings += fmt::format(
        "  10 brigades, the chief's load rises when asked early: roles at 0% above 100%: {}\n",
        verdict_text(compare(b10_0->chief_roles, b10_100->chief_roles), Verdict::Above));
  }
  if (!findings.empty()) {
    out +=
        "\nThe seed's findings (a difference counts when it exceeds twice its standard "
        "error):\n" +
        findings;
  }
  return out;
}

namespace {

nlohmann::json stat_json(const Stat& s) {
  return {{"mean", s.mean}, {"sd", s.sd}, {"n", s.n}};
}

}  // namespace

std::string experiment_json(const ExperimentResult& result, int indent) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : result.runs) {
    runs.push_back({{"brigades", r.brigades},
                    {"max_asked", r.max_asked},
                    {"seed", r.seed},
                    {"chief", r.chief},
                    {"summary", nlohmann::json::parse(summary_to_json(r.summary))}});
  }
  nlohmann::json configurations = nlohmann::json::array();
  for (const auto& c : result.configurations) {
    configurations.push_back({{"brigades", c.brigades},
                              {"max_asked", c.max_asked},
                              {"destroyed_percent", stat_json(c.destroyed_percent)},
                              {"chief_roles", stat_json(c.chief_roles)},
                              {"chief_performed", stat_json(c.chief_performed)},
                              {"performed_percent", stat_json(c.performed_percent)}});
  }
  nlohmann::json chiefs = nlohmann::json::array();
  for (const auto& c : result.chiefs) {
    chiefs.push_back({{"chief", c.chief},
                      {"destroyed_percent", stat_json(c.destroyed_percent)},
                      {"chief_performed", stat_json(c.chief_performed)},
                      {"performed_percent", stat_json(c.performed_percent)}});
  }
  nlohmann::json j = {{"runs", runs}, {"table1_2", configurations}, {"table3", chiefs}};
  return j.dump(indent);
}

}  // namespace rapteam::rescue_team
