// The SQLite store of sessions, requests and frames.
#include <filesystem>
#include <latch>
#include <random>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <rapteam/camera/frame_store.hpp>

namespace {

using namespace rapteam::camera;
using ::testing::HasSubstr;

const Camera kCamera{500, 500, 40, 80, 4, 3};

class Store : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() /
             ("rapteam_camera_store_" +
              std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".db"))
                .string();
    remove_files();
  }
  void TearDown() override { remove_files(); }
  void remove_files() {
    for (const char* suffix : {"", "-wal", "-shm"}) {
      std::filesystem::remove(path_ + suffix);
    }
  }
  std::string path_;
};

TEST_F(Store, KeepsSessionsRequestsAndFramesAcrossReopening) {
  std::mt19937_64 random(4);
  BurstWorkloadOptions workload;
  workload.periods = 30;
  workload.requests = 40;
  const Timeline timeline = burst_workload(kCamera, workload, random);
  SearchOptions options;
  options.epsilon = 0.05;
  std::int64_t id = 0;
  {
    FrameStore store(path_);
    EXPECT_EQ(store.schema_version(), FrameStore::kSchemaVersion);
    id = store.begin_session("sharecam test", kCamera, options);
    store.add_requests(id, timeline.requests);
    store.add_frames(id, std::vector<PeriodFrame>{
                             {0, Frame{1, 2, 40}, 0.5, 10, 100, 7, 3},
                             {1, Frame{3, 4, 50}, 1.5, 20, 100, 8, 4},
                         });
    store.add_frame(id, PeriodFrame{2, Frame{5, 6, 60}, 2.5, 30, 100, 9, 5});
  }
  FrameStore store(path_);
  const auto session = store.session(id);
  ASSERT_TRUE(session);
  EXPECT_EQ(session->label, "sharecam test");
  EXPECT_EQ(session->camera.zmax, 80);
  EXPECT_EQ(session->epsilon, 0.05);
  EXPECT_EQ(session->algorithm, Algorithm::branch_and_bound);

  const auto requests = store.requests(id);
  ASSERT_EQ(requests.size(), timeline.requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    EXPECT_EQ(requests[i].id, timeline.requests[i].id);
    EXPECT_EQ(requests[i].source, timeline.requests[i].source);
    EXPECT_EQ(requests[i].arrival, timeline.requests[i].arrival);
    EXPECT_EQ(requests[i].departure, timeline.requests[i].departure);
    EXPECT_EQ(requests[i].request.z, timeline.requests[i].request.z);
    EXPECT_EQ(requests[i].request.region.vertices(),
              timeline.requests[i].request.region.vertices());
  }
  const auto frames = store.frames(id);
  ASSERT_EQ(frames.size(), 3U);
  EXPECT_EQ(frames[1].frame, (Frame{3, 4, 50}));
  EXPECT_EQ(frames[2].satisfaction, 2.5);
  EXPECT_EQ(frames[2].active_requests, 5U);
  EXPECT_FALSE(store.session(id + 1));
}

TEST_F(Store, RecordsDeparturesOfOpenEndedRequests) {
  FrameStore store(path_);
  const auto id = store.begin_session("live", kCamera, SearchOptions{});
  const TimedRequest r{7, RequestSource::motion_sensor, 3, 0,
                       Request{Polygon::rectangle({0, 0, 4, 3}), 50}};
  store.add_requests(id, std::span(&r, 1), /*open_ended=*/true);
  EXPECT_FALSE(store.requests(id).at(0).departure);
  store.set_departure(id, 7, 9);
  EXPECT_EQ(store.requests(id).at(0).departure, 9U);
  EXPECT_THROW(store.set_departure(id, 8, 9), StoreError);
}

TEST_F(Store, ABatchWithADuplicateIdLeavesNothingBehind) {
  FrameStore store(path_);
  const auto id = store.begin_session("dup", kCamera, SearchOptions{});
  const Request region{Polygon::rectangle({0, 0, 4, 3}), 50};
  const std::vector<TimedRequest> twice{{1, RequestSource::person, 0, 1, region},
                                        {1, RequestSource::person, 0, 1, region}};
  EXPECT_THROW(store.add_requests(id, twice), StoreError);
  EXPECT_TRUE(store.requests(id).empty());
  // And the store still works afterwards.
  store.add_requests(id, std::span(twice.data(), 1));
  EXPECT_EQ(store.requests(id).size(), 1U);
}

TEST_F(Store, RefusesAForeignDatabase) {
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
    sqlite3_exec(db, "CREATE TABLE other (x)", nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  try {
    FrameStore store(path_);
    FAIL() << "opened a foreign database";
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(), HasSubstr("not a rapteam camera store"));
  }
}

TEST_F(Store, RefusesANewerSchema) {
  { FrameStore store(path_); }
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
    sqlite3_exec(db, "PRAGMA user_version = 99", nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  try {
    FrameStore store(path_);
    FAIL() << "opened a newer schema";
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(), HasSubstr("newer than this rapteam"));
  }
}

// Issue 10, item 12: programs opening one new store at once all get it (the schema is created
// in one immediate transaction that looks again), none is refused as "not a camera store".
TEST_F(Store, FourProgramsOpeningANewStoreAtOnceAllGetTheStore) {
  constexpr int kRounds = 20;
  constexpr int kOpeners = 4;
  for (int round = 0; round < kRounds; ++round) {
    remove_files();
    std::latch start(kOpeners);
    std::vector<std::string> errors(kOpeners);
    std::vector<std::thread> openers;
    for (int i = 0; i < kOpeners; ++i) {
      openers.emplace_back([&, i] {
        start.arrive_and_wait();
        try {
          FrameStore store(path_);
        } catch (const std::exception& e) {
          errors[static_cast<std::size_t>(i)] = e.what();
        }
      });
    }
    for (auto& t : openers) {
      t.join();
    }
    for (const auto& e : errors) {
      ASSERT_EQ(e, "") << "round " << round;
    }
  }
}

TEST_F(Store, UsesWriteAheadLogging) {
  FrameStore store(path_);
  (void)store.begin_session("wal", kCamera, SearchOptions{});
  EXPECT_TRUE(std::filesystem::exists(path_ + "-wal"));
}

TEST(StoreInMemory, Works) {
  FrameStore store(":memory:");
  const auto id = store.begin_session("mem", kCamera, SearchOptions{});
  EXPECT_TRUE(store.session(id));
}

}  // namespace
