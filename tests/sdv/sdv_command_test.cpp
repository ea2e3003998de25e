// `rapteam sdv` end to end: JSON in (file or stdin), JSON out, SVG, exit codes and messages.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <rapteam/sdv_cli/commands.hpp>

namespace {

struct CommandRun {
  int exit_code = 0;
  std::string out;
  std::string err;
};

// Runs `rapteam sdv ARGS...` in-process, as main() does, capturing what it prints.
CommandRun run(std::vector<std::string> args) {
  CLI::App app{"rapteam"};
  app.require_subcommand(1);
  rapteam::cli::add_sdv_command(app);
  args.insert(args.begin(), {"rapteam", "sdv"});
  std::vector<const char*> argv;
  for (const std::string& a : args) {
    argv.push_back(a.c_str());
  }
  CommandRun r;
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    r.exit_code = e.get_exit_code();
  }
  std::fflush(stdout);
  std::cout.flush();
  r.out = ::testing::internal::GetCapturedStdout();
  r.err = ::testing::internal::GetCapturedStderr();
  return r;
}

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("rapteam-sdv-cmd-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(SdvCommand, AnalysesAFileAndDrawsIt) {
  const auto input = write_temp("ok.json", R"({"width": 320, "height": 240, "sigma": 8, "votes": [
      {"voter": "a", "x": 100, "y": 100, "t": 1}, {"voter": "b", "x": 103, "y": 99, "t": 2},
      {"voter": "c", "x": 250, "y": 200, "t": 3}]})");
  const auto svg = write_temp("out.svg", "");
  const CommandRun r = run({"--input", input.string(), "--svg", svg.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out["majority"], 1);
  EXPECT_EQ(out["voters"][1]["in_majority"], true);
  EXPECT_EQ(out["voters"][2]["in_majority"], false);
  EXPECT_GE(out["elapsed_us"].get<double>(), 0.0);
  std::ifstream drawn(svg);
  const std::string text((std::istreambuf_iterator<char>(drawn)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  std::filesystem::remove(input);
  std::filesystem::remove(svg);
}

TEST(SdvCommand, BadInputFailsWithAMessage) {
  const auto input = write_temp("bad.json", R"({"width": 320, "height": 240, "sigma": 8,
      "votes": [{"voter": "a", "x": 400, "y": 100, "t": 1}]})");
  const CommandRun r = run({"--input", input.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("votes[0].x: 400 is outside the image width [0, 320]"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(input.string()), std::string::npos) << r.err;  // names the file
  std::filesystem::remove(input);
}

TEST(SdvCommand, MissingFileFails) {
  const CommandRun r = run({"--input", "/nonexistent/votes.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot read /nonexistent/votes.json"), std::string::npos) << r.err;
}

TEST(SdvCommand, InputIsRequired) {
  const CommandRun r = run({});
  EXPECT_NE(r.exit_code, 0);
}

}  // namespace

namespace {

// Issue 10, item 19: a directory printed libstdc++'s "basic_filebuf::underflow error reading the
// file: Is a directory".
TEST(SdvCommand, ADirectoryAsInputIsAClearErrorNotALibraryException) {
  const CommandRun r = run({"--input", std::filesystem::temp_directory_path().string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is a directory, not a file"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("basic_filebuf"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

// Issue 10, item 6: /dev/zero was read until 2 GB and bad_alloc.
TEST(SdvCommand, AnEndlessInputIsRefusedAtTheSizeLimit) {
  const CommandRun r = run({"--input", "/dev/zero"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("rapteam sdv: /dev/zero: larger than the input limit of 96 MiB"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
}

}  // namespace
