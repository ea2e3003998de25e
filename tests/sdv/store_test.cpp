// SQLite persistence: a restarted process keeps every score; votels and results are stored; the
// schema is versioned.
#include <filesystem>
#include <latch>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <rapteam/sdv/crowd.hpp>
#include <rapteam/sdv/store.hpp>

#include "temp_store.hpp"

namespace {

using namespace rapteam::sdv;

// A fresh database file per test, removed afterwards (with its WAL files).
class TempDatabase {
 public:
  TempDatabase() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("rapteam-sdv-" + std::string(info->name()) + "-" + std::to_string(::getpid()) + ".db");
    remove();
  }
  ~TempDatabase() { remove(); }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  void remove() const {
    for (const char* suffix : {"", "-wal", "-shm"}) {
      std::filesystem::remove(path_.string() + suffix);
    }
  }
  std::filesystem::path path_;
};

CrowdOptions crowd_options() {
  CrowdOptions o;
  o.session.grid = {.width = 320, .height = 240};
  o.session.covariance = Covariance::isotropic(10.0);
  o.leadership.window = 3;
  o.store_batch = 4;
  return o;
}

// One voting image with a fixed pattern: leaders vote early in the cluster, followers late,
// a loner elsewhere; image k moves the cluster so that nobody is always in it.
void run_image(Crowd& crowd, int k) {
  const double t0 = 100.0 * k;
  const double cx = 60.0 + 50.0 * (k % 4);
  crowd.open(t0, 30.0);
  crowd.cast("leader", {cx, 100}, t0 + 2);
  crowd.cast("follower1", {cx + 3, 102}, t0 + 12 + k);
  crowd.cast("follower2", {cx - 2, 98}, t0 + 20);
  if (k % 2 == 0) {
    crowd.cast("loner", {300, 220}, t0 + 1);
  }
  crowd.cast("follower2", {cx - 1, 99}, t0 + 25);  // moves within the cluster
  crowd.close(t0 + 30);
}

// Issue 10, item 12: programs opening one new store at once all get it (the schema is created
// in one immediate transaction that looks again); and another program's database is refused
// before anything is written to it.
TEST(SdvStore, FourProgramsOpeningANewStoreAtOnceAllGetTheStore) {
  constexpr int kRounds = 20;
  constexpr int kOpeners = 4;
  for (int round = 0; round < kRounds; ++round) {
    const auto file = rapteam::sdv_test::temp_store("sdv_concurrent_open");
    std::latch start(kOpeners);
    std::vector<std::string> errors(kOpeners);
    std::vector<std::thread> openers;
    for (int i = 0; i < kOpeners; ++i) {
      openers.emplace_back([&, i] {
        start.arrive_and_wait();
        try {
          SdvStore store(file);
        } catch (const std::exception& e) {
          errors[static_cast<std::size_t>(i)] = e.what();
        }
      });
    }
    for (auto& t : openers) {
      t.join();
    }
    rapteam::sdv_test::remove_store(file);
    for (const auto& e : errors) {
      ASSERT_EQ(e, "") << "round " << round;
    }
  }
}

TEST(SdvStore, AForeignDatabaseIsRefusedBeforeItsJournalModeIsChanged) {
  const auto file = rapteam::sdv_test::temp_store("sdv_foreign");
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(file.string().c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE mine (x INTEGER)", nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
  }
  EXPECT_THROW(SdvStore store(file), std::exception);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.string().c_str(), &db), SQLITE_OK);
  sqlite3_stmt* mode = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &mode, nullptr), SQLITE_OK);
  ASSERT_EQ(sqlite3_step(mode), SQLITE_ROW);
  EXPECT_STREQ(reinterpret_cast<const char*>(sqlite3_column_text(mode, 0)), "delete");
  sqlite3_finalize(mode);
  sqlite3_close(db);
  rapteam::sdv_test::remove_store(file);
}

TEST(SdvStore, ARestartedProcessKeepsEveryScore) {
  TempDatabase db;
  Crowd in_memory("team", crowd_options());
  {
    SdvStore store(db.path());
    Crowd persistent("team", crowd_options(), &store);
    for (int k = 0; k < 3; ++k) {
      run_image(persistent, k);
      run_image(in_memory, k);
    }
  }  // the process "stops"
  SdvStore store(db.path());
  Crowd restarted("team", crowd_options(), &store);
  EXPECT_EQ(restarted.leadership().images(), 3u);
  for (const char* id : {"leader", "follower1", "follower2", "loner"}) {
    EXPECT_DOUBLE_EQ(restarted.leadership().score(id).low_pass,
                     in_memory.leadership().score(id).low_pass)
        << id;
    EXPECT_DOUBLE_EQ(restarted.leadership().score(id).moving_average,
                     in_memory.leadership().score(id).moving_average)
        << id;
  }
  // ... and continues exactly as if it had never stopped.
  for (int k = 3; k < 6; ++k) {
    run_image(restarted, k);
    run_image(in_memory, k);
  }
  for (const char* id : {"leader", "follower1", "follower2", "loner"}) {
    EXPECT_DOUBLE_EQ(restarted.leadership().score(id).low_pass,
                     in_memory.leadership().score(id).low_pass)
        << id;
    EXPECT_DOUBLE_EQ(restarted.leadership().score(id).moving_average,
                     in_memory.leadership().score(id).moving_average)
        << id;
  }
  EXPECT_GT(restarted.leadership().score("leader").low_pass,
            restarted.leadership().score("follower1").low_pass);
  EXPECT_EQ(store.closed_images("team"), 6u);
}

TEST(SdvStore, KeepsVotelsAndResultsOfEveryImage) {
  TempDatabase db;
  SdvStore store(db.path());
  Crowd crowd("team", crowd_options(), &store);
  crowd.open(0.0, 30.0);
  for (int i = 0; i < 10; ++i) {  // more than one batch
    crowd.cast("v" + std::to_string(i % 7), {10.0 + i, 20.0}, 1.0 + i,
               i == 3 ? std::optional(Covariance{30, 5, 20}) : std::nullopt);
  }
  const ImageOutcome out = crowd.close(30.0);
  const ImageId image = 1;
  const std::vector<Votel> votels = store.votels(image);
  ASSERT_EQ(votels.size(), 10u);
  EXPECT_EQ(votels[9].voter, "v2");
  EXPECT_DOUBLE_EQ(votels[9].t, 10.0);
  ASSERT_TRUE(votels[3].covariance.has_value());
  EXPECT_DOUBLE_EQ(votels[3].covariance->xy, 5.0);
  EXPECT_FALSE(votels[4].covariance.has_value());
  EXPECT_EQ(store.image_state(image), "closed");
  const auto result = store.result(image);
  ASSERT_TRUE(result.has_value());
  EXPECT_NE(result->find("\"majority\":" + std::to_string(*out.consensus.majority)),
            std::string::npos);
  EXPECT_NE(result->find("\"voter\":\"v6\""), std::string::npos);
}

TEST(SdvStore, AnImageLeftOpenByAStoppedProcessIsAbandoned) {
  TempDatabase db;
  {
    SdvStore store(db.path());
    Crowd crowd("team", crowd_options(), &store);
    run_image(crowd, 0);
    crowd.open(500.0, 30.0);
    crowd.cast("leader", {100, 100}, 501.0);
  }  // stops mid-period
  SdvStore store(db.path());
  Crowd crowd("team", crowd_options(), &store);
  EXPECT_EQ(store.image_state(2), "abandoned");
  EXPECT_EQ(crowd.leadership().images(), 1u);
  run_image(crowd, 1);
  EXPECT_EQ(store.closed_images("team"), 2u);
}

TEST(SdvStore, CrowdsAreIndependent) {
  TempDatabase db;
  SdvStore store(db.path());
  Crowd red("red", crowd_options(), &store);
  Crowd blue("blue", crowd_options(), &store);
  run_image(red, 0);
  run_image(red, 1);
  run_image(blue, 0);
  EXPECT_EQ(store.closed_images("red"), 2u);
  EXPECT_EQ(store.closed_images("blue"), 1u);
  EXPECT_EQ(store.load_leadership("blue", {}).images(), 1u);
}

TEST(SdvStore, RefusesADatabaseFromANewerSchema) {
  TempDatabase db;
  { SdvStore store(db.path()); }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(db.path().c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "PRAGMA user_version = 2", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  try {
    SdvStore store(db.path());
    FAIL() << "opened a newer schema";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("schema version 2"), std::string::npos) << e.what();
  }
}

TEST(SdvStore, RefusesAFileThatIsNotADatabase) {
  TempDatabase db;
  {
    FILE* f = std::fopen(db.path().c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("this is not an SQLite database, just some text that is long enough", f);
    std::fclose(f);
  }
  EXPECT_THROW(SdvStore store(db.path()), StoreError);
}

}  // namespace
