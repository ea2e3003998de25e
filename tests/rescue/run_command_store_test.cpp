// `rapteam run` as a user runs it, with another program holding its store: the summary is printed
// first and the run is kept in a side store, never silently lost.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <rapteam/core/sqlite.hpp>
#include <rapteam/rescue_team/run_store.hpp>

namespace {

using ::testing::HasSubstr;

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(RunCommandStore, ARunTheLockedStoreCannotTakeIsPrintedAndKeptInASideStore) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("rapteam-run-store-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto db = dir / "runs.db";
  { rapteam::rescue_team::RunStore create(db); }
  rapteam::sqlite::Database other(db.string());
  rapteam::sqlite::Transaction holding(other);  // another program holds the store throughout
  const std::string command = std::string("'") + RAPTEAM_CLI + "' run --steps 2 --db '" +
                              db.string() + "' --db-wait 0.05 >'" + (dir / "out").string() +
                              "' 2>'" + (dir / "err").string() + "'";
  const int status = std::system(command.c_str());
  const std::string out = slurp(dir / "out");
  const std::string err = slurp(dir / "err");
  EXPECT_NE(status, 0) << "the store had an error";
  EXPECT_THAT(out, HasSubstr("share of city destroyed")) << "the summary is printed";
  EXPECT_THAT(err, HasSubstr("could not store the run in"));
  EXPECT_THAT(err, HasSubstr("database is locked"));
  EXPECT_THAT(err, HasSubstr("it is stored in"));
  std::filesystem::path side;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().filename().string().rfind("runs.db.unsaved-", 0) == 0 &&
        entry.path().extension() == ".db") {
      side = entry.path();
    }
  }
  ASSERT_FALSE(side.empty()) << err;
  rapteam::rescue_team::RunStore aside(side, {.read_only = true});
  ASSERT_EQ(aside.runs().size(), 1u);
  EXPECT_EQ(aside.runs()[0].summary.steps, 2);
  std::filesystem::remove_all(dir);
}

// Issue 10, item 11, for `rapteam experiment`: a run the store refuses (here a trigger stands for
// a full disk) went down with the whole experiment, and every run after it was never computed.
// Each such run goes to a side store, the experiment goes on, its tables are printed, exit 1.
TEST(ExperimentCommandStore, RunsTheStoreRefusesAreKeptInASideStoreAndTheTablesArePrinted) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rapteam-experiment-store-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto db = dir / "runs.db";
  { rapteam::rescue_team::RunStore create(db); }
  {
    rapteam::sqlite::Database store(db.string());
    store.exec(
        "CREATE TRIGGER no_room BEFORE INSERT ON runs BEGIN SELECT RAISE(FAIL, 'no room left "
        "(a test)'); END");
  }
  const std::string command =
      std::string("'") + RAPTEAM_CLI + "' experiment --seeds 1 --steps 2 --brigades 3 --db '" +
      db.string() + "' >'" + (dir / "out").string() + "' 2>'" + (dir / "err").string() + "'";
  const int status = std::system(command.c_str());
  const std::string out = slurp(dir / "out");
  const std::string err = slurp(dir / "err");
  EXPECT_NE(status, 0) << "runs are not where they were asked to be";
  EXPECT_THAT(out, HasSubstr("Table 1:")) << "the tables are printed";
  EXPECT_THAT(err, HasSubstr("no room left (a test)"));
  EXPECT_THAT(err, HasSubstr("run(s) are not in"));
  std::size_t aside = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().filename().string().rfind("runs.db.unsaved-", 0) == 0 &&
        entry.path().extension() == ".db") {
      aside += rapteam::rescue_team::RunStore(entry.path(), {.read_only = true}).runs().size();
    }
  }
  // Every run of the experiment: 3 maxAsked settings x the chiefs, one seed, all set aside.
  EXPECT_GE(aside, 3u) << err;
  EXPECT_EQ(rapteam::rescue_team::RunStore(db, {.read_only = true}).runs().size(), 0u);
  std::filesystem::remove_all(dir);
}

}  // namespace
