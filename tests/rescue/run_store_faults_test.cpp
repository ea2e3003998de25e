// The store under faults: several processes opening a new store at once, another program
// holding it while a run is saved, and reading a store without ever writing to it.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <latch>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <rapteam/core/sqlite.hpp>
#include <rapteam/rescue_team/run_store.hpp>

namespace {

using rapteam::rescue_team::RunStore;
using rapteam::rescue_team::RunStoreOptions;
using rapteam::rescue_team::StoreError;
using ::testing::HasSubstr;
namespace sqlite = rapteam::sqlite;

class StoreDir {
 public:
  StoreDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("rapteam-store-faults-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~StoreDir() {
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all);
    std::filesystem::remove_all(path_);
  }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::string journal_mode(const std::filesystem::path& file) {
  sqlite::Database db(file.string(), {.access = sqlite::Access::ReadOnly});
  sqlite::Statement q(db, "PRAGMA journal_mode");
  const sqlite::ResetOnExit reset(q);
  return q.step() ? q.column_text(0) : std::string();
}

constexpr RunStoreOptions kReadOnly{.read_only = true};

TEST(RunStoreFaults, FourWritersOpeningANewStoreAtOnceAllGetTheStore) {
  StoreDir dir;
  constexpr int kRounds = 30;
  constexpr int kWriters = 4;
  for (int round = 0; round < kRounds; ++round) {
    const auto file = dir / ("round-" + std::to_string(round) + ".db");
    std::latch start(kWriters);
    std::vector<std::string> errors(kWriters);
    std::vector<std::thread> writers;
    for (int w = 0; w < kWriters; ++w) {
      writers.emplace_back([&, w] {
        start.arrive_and_wait();  // every writer opens the new file at the same moment
        try {
          RunStore store(file, {.read_only = false, .lock_wait = std::chrono::seconds(10)});
          static_cast<void>(store.begin_experiment("{}", "now"));
        } catch (const StoreError& e) {
          errors[static_cast<std::size_t>(w)] = e.what();
        }
      });
    }
    for (auto& t : writers) {
      t.join();
    }
    for (const auto& e : errors) {
      ASSERT_EQ(e, "") << "round " << round;
    }
    EXPECT_EQ(RunStore(file, kReadOnly).experiments().size(), std::size_t{kWriters});
  }
}

TEST(RunStoreFaults, AWriteWaitsForAnotherProgramsLockForItsStatedTimeThenFails) {
  StoreDir dir;
  const auto file = dir / "runs.db";
  RunStore store(file, {.read_only = false, .lock_wait = std::chrono::milliseconds(50)});
  {
    sqlite::Database other(file.string());
    sqlite::Transaction holding(other);  // another program holds the write lock
    try {
      static_cast<void>(store.begin_experiment("{}", "now"));
      FAIL() << "wrote while another connection held the store";
    } catch (const StoreError& e) {
      EXPECT_THAT(e.what(), HasSubstr("database is locked"));
    }
  }
  // The lock is gone: the same store writes again.
  EXPECT_NO_THROW(static_cast<void>(store.begin_experiment("{}", "now")));
  EXPECT_EQ(store.experiments().size(), 1u);
}

TEST(RunStoreFaults, AWriteHeldUpBrieflyGetsThroughWithinItsWait) {
  StoreDir dir;
  const auto file = dir / "runs.db";
  RunStore store(file, {.read_only = false, .lock_wait = std::chrono::seconds(30)});
  std::latch locked(1);
  std::thread other_program([&] {
    sqlite::Database other(file.string());
    sqlite::Transaction holding(other);
    locked.count_down();
    sqlite::sleep_for(std::chrono::milliseconds(100));
  });
  locked.wait();
  EXPECT_NO_THROW(static_cast<void>(store.begin_experiment("{}", "now")));
  other_program.join();
  EXPECT_EQ(store.experiments().size(), 1u);
}

TEST(RunStoreFaults, ReadingAMissingFileDoesNotCreateIt) {
  StoreDir dir;
  const auto file = dir / "missing.db";
  try {
    RunStore store(file, kReadOnly);
    FAIL() << "a missing store opened";
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no such file"));
  }
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(RunStoreFaults, ReadingAnEmptyFileLeavesItEmpty) {
  StoreDir dir;
  const auto file = dir / "empty.db";
  std::ofstream(file).close();
  {
    RunStore store(file, kReadOnly);
    EXPECT_TRUE(store.empty());
    EXPECT_TRUE(store.runs().empty());
    EXPECT_TRUE(store.experiments().empty());
  }
  EXPECT_EQ(std::filesystem::file_size(file), 0u);
}

TEST(RunStoreFaults, AForeignDatabaseIsRefusedBeforeItsJournalModeIsChanged) {
  StoreDir dir;
  const auto file = dir / "theirs.db";
  {
    sqlite::Database theirs(file.string());
    theirs.exec("CREATE TABLE notes(text TEXT)");
  }
  for (const bool read_only : {true, false}) {
    try {
      RunStore store(file, {.read_only = read_only});
      FAIL() << "another program's database opened as a store";
    } catch (const StoreError& e) {
      EXPECT_THAT(e.what(), HasSubstr("is not a rapteam rescue store"));
    }
    EXPECT_EQ(journal_mode(file), "delete") << (read_only ? "reading" : "writing");
  }
}

TEST(RunStoreFaults, AStoreInAFolderThatCannotBeWrittenIsRead) {
  StoreDir dir;
  const auto file = dir / "runs.db";
  {
    RunStore store(file);
    static_cast<void>(store.begin_experiment(R"({"seeds": 1})", "then"));
  }
  std::filesystem::permissions(
      dir.path(), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec |
                      std::filesystem::perms::others_read | std::filesystem::perms::others_exec);
  // In a child, as a user who may not write the folder (root may write anywhere).
  const pid_t child = ::fork();
  ASSERT_NE(child, -1);
  if (child == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) {
      ::_exit(3);
    }
    if (::access(dir.path().c_str(), W_OK) == 0) {
      ::_exit(4);  // the folder is writable after all: nothing to show
    }
    try {
      RunStore store(file, kReadOnly);
      ::_exit(store.experiments().size() == 1 ? 0 : 1);
    } catch (const StoreError&) {
      ::_exit(2);
    }
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 3 || WEXITSTATUS(status) == 4) {
    GTEST_SKIP() << "cannot make a folder this test may not write to";
  }
  EXPECT_EQ(WEXITSTATUS(status), 0) << "2: the store did not open read-only; 1: it read wrong";
}

}  // namespace
