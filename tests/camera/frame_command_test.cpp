// `rapteam frame` end to end through its CLI11 command: files in, JSON out, exit codes.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <rapteam/camera_cli/commands.hpp>

namespace {

using ::testing::HasSubstr;

class FrameCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("rapteam_frame_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  // Runs `rapteam frame ARGS...`; returns the exit code (0, or the CLI::RuntimeError's).
  int run(std::vector<std::string> args) {
    CLI::App app{"rapteam"};
    rapteam::cli::add_frame_command(app);
    args.insert(args.begin(), {"rapteam", "frame"});
    std::vector<char*> argv;
    for (std::string& a : args) {
      argv.push_back(a.data());
    }
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    int code = 0;
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::RuntimeError& e) {
      code = e.get_exit_code();
    } catch (const CLI::ParseError& e) {
      code = app.exit(e);
    }
    out_ = ::testing::internal::GetCapturedStdout();
    err_ = ::testing::internal::GetCapturedStderr();
    return code;
  }

  std::filesystem::path dir_;
  std::string out_, err_;
};

constexpr const char* kProblem = R"({
  "w": 500, "h": 500, "zmin": 40, "zmax": 80, "eps": 0.1,
  "requests": [
    {"polygon": [[100, 100], [180, 110], [120, 170]], "z": 40},
    {"polygon": [[130, 120], [200, 140], [150, 190]], "z": 60}
  ]})";

TEST_F(FrameCommand, PrintsTheAnswerAsJson) {
  ASSERT_EQ(run({"--input", write("problem.json", kProblem)}), 0) << err_;
  const auto answer = nlohmann::json::parse(out_);
  std::vector<std::string> keys;
  for (const auto& [key, value] : answer.items()) {
    keys.push_back(key);
  }
  EXPECT_THAT(keys, ::testing::UnorderedElementsAre("frame", "satisfaction", "evaluated",
                                                    "lattice_points", "elapsed_us"));
  const auto frame = answer["frame"].get<std::vector<double>>();
  ASSERT_EQ(frame.size(), 3U);
  EXPECT_TRUE(frame[0] >= 0 && frame[0] <= 500 && frame[1] >= 0 && frame[1] <= 500);
  EXPECT_TRUE(frame[2] >= 40 && frame[2] <= 80);
  EXPECT_GT(answer["satisfaction"].get<double>(), 1);
  EXPECT_LE(answer["evaluated"].get<std::uint64_t>(),
            answer["lattice_points"].get<std::uint64_t>());
}

TEST_F(FrameCommand, ReadsStandardInputForADash) {
  std::istringstream in(kProblem);
  auto* old = std::cin.rdbuf(in.rdbuf());
  const int code = run({"--input", "-"});
  std::cin.rdbuf(old);
  ASSERT_EQ(code, 0) << err_;
  EXPECT_THAT(out_, HasSubstr("\"frame\""));
}

TEST_F(FrameCommand, DrawsAnSvg) {
  const std::string svg = (dir_ / "frame.svg").string();
  ASSERT_EQ(run({"--input", write("problem.json", kProblem), "--svg", svg}), 0) << err_;
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("<svg"));
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n') > 3, true);
  EXPECT_THAT(text, HasSubstr("<polygon"));
  EXPECT_THAT(text, HasSubstr("chosen frame"));
}

TEST_F(FrameCommand, BadInputIsAClearErrorAndExitCodeOne) {
  const std::string file = write("bad.json", R"({"w": 500, "h": 500, "zmin": 40, "zmax": 80,
      "requests": [{"polygon": [[0, 0], [2, 2], [2, 0], [0, 2]], "z": 40}]})");
  EXPECT_EQ(run({"--input", file}), 1);
  EXPECT_THAT(err_, HasSubstr("rapteam frame: error: " + file +
                              ": requests[0].polygon: polygon is self-intersecting"));
  EXPECT_EQ(out_, "");
}

TEST_F(FrameCommand, AnEpsilonTooSmallForTheLimitsIsAnInputError) {
  const std::string file = write("tiny.json", R"({"w": 500, "h": 500, "zmin": 40, "zmax": 80,
      "eps": 1e-7, "requests": []})");
  EXPECT_EQ(run({"--input", file}), 1);
  EXPECT_THAT(err_, HasSubstr("use a larger epsilon"));
}

TEST_F(FrameCommand, AMissingFileIsExitCodeTwo) {
  EXPECT_EQ(run({"--input", (dir_ / "nowhere.json").string()}), 2);
  EXPECT_THAT(err_, HasSubstr("cannot open"));
}

TEST_F(FrameCommand, TheInputOptionIsRequired) {
  EXPECT_NE(run({}), 0);
  EXPECT_THAT(err_, HasSubstr("--input"));
}

// Issue 10, item 19: a directory printed a raw libstdc++ exception.
TEST_F(FrameCommand, ADirectoryAsInputIsAClearError) {
  EXPECT_EQ(run({"--input", dir_.string()}), 2);
  EXPECT_THAT(err_, HasSubstr("is a directory, not a file"));
  EXPECT_EQ(out_, "");
}

// Issue 10, item 6: /dev/zero was read until memory ran out.
TEST_F(FrameCommand, AnEndlessInputIsRefusedAtTheSizeLimit) {
  EXPECT_EQ(run({"--input", "/dev/zero"}), 1);
  EXPECT_THAT(err_, HasSubstr("rapteam frame: error: /dev/zero: larger than the input limit of "
                              "16 MiB"));
  EXPECT_EQ(out_, "");
}

// Issue 10, item 2: --threads 100000 started threads until the system refused, then hung.
TEST_F(FrameCommand, MoreThreadsThanTheCapAreRefusedBeforeAnyStart) {
  const std::string file = write("p.json", R"({"w": 500, "h": 500, "zmin": 40, "zmax": 80,
      "requests": []})");
  EXPECT_NE(run({"--input", file, "--threads", "100000"}), 0);
  EXPECT_THAT(err_, HasSubstr("--threads"));
  EXPECT_EQ(out_, "");
  EXPECT_EQ(run({"--input", file, "--threads", "256"}), 0);
}

}  // namespace
