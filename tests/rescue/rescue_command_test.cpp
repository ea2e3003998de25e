// `rapteam run`, `experiment` and `report` as a user runs them (issue 9, items 17 and 21): the
// text a person reads tells the runs apart and says what its numbers count.
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

namespace {

using ::testing::HasSubstr;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string base(const std::string& name) {
  return ::testing::TempDir() + "/rescue_cli_" + std::to_string(::getpid()) + "_" + name;
}

// Runs `rapteam ARGS` and returns its standard output; the test fails if it does not exit 0.
std::string run_cli(const std::string& args, const std::string& name) {
  const std::string out = base(name) + ".out";
  const std::string command =
      std::string("'") + RAPTEAM_CLI + "' " + args + " >'" + out + "' 2>/dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return slurp(out);
}

TEST(ReportCommand, EveryRunOfAnExperimentHasItsOwnWholeLabel) {
  const std::string db = base("experiment.db");
  std::remove(db.c_str());
  run_cli("experiment --seeds 1 --steps 1 --brigades 3 --db '" + db + "'", "experiment");
  const std::string report = run_cli("report '" + db + "'", "report");
  // 3 maxAsked x 3 chiefs and the baseline without a chief: ten runs, ten labels, each whole
  // (runs 7-9 differ only at the end).
  std::set<std::string> labels;
  std::istringstream lines(report);
  for (std::string line; std::getline(lines, line);) {
    if (const auto at = line.find("experiment 1: "); at != std::string::npos) {
      labels.insert(line.substr(at));
    }
  }
  EXPECT_EQ(labels.size(), 10u) << report;
  EXPECT_THAT(report,
              HasSubstr("experiment 1: 3 brigades, maxAsked no chief, seed 1, chief none\n"));
  EXPECT_THAT(report, HasSubstr("experiment 1: 3 brigades, maxAsked infinite, seed 1, chief C\n"));
  // The chief column is explained.
  EXPECT_THAT(report, HasSubstr("chief roles: role-allocation roles escalated to the fire chief"));
  std::remove(db.c_str());
}

TEST(RunCommand, TheSummarySaysTheChiefsRolesAreRoleAllocationRolesThatMayComeBack) {
  const std::string summary = run_cli("run --no-db --steps 2", "run");
  EXPECT_THAT(summary, HasSubstr("fire chief's roles"));
  EXPECT_THAT(summary, HasSubstr("role-allocation roles escalated to him (each escalation\n"));
  EXPECT_THAT(summary, HasSubstr("counts: one role may reach him many times)"));
  EXPECT_THAT(summary, HasSubstr("tasks he performed"));
}

}  // namespace
