// rapteam::read_secret_line(s): the one reader of the token, key and credentials files.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include <rapteam/core/secret_file.hpp>

namespace rapteam {
namespace {

using Problem = SecretFileError::Problem;

class SecretFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("rapteam-secret-file-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string file(const std::string& contents) {
    const auto path = (dir_ / "secret").string();
    std::ofstream(path, std::ios::binary) << contents;
    return path;
  }

  /// The problem read_secret_line reports for `path`, checking that the message names the file.
  static Problem problem_of(const std::string& path, std::size_t max_bytes) {
    try {
      read_secret_line(path, max_bytes);
    } catch (const SecretFileError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + path + "'"), std::string::npos) << e.what();
      return e.problem();
    }
    ADD_FAILURE() << path << " was read";
    return Problem::Unreadable;
  }

  std::filesystem::path dir_;
};

TEST_F(SecretFile, TheSecretIsTheFirstLineWithoutItsLineEnd) {
  EXPECT_EQ(read_secret_line(file("s3cret\nignored\n"), 1024), "s3cret");
  EXPECT_EQ(read_secret_line(file("s3cret"), 1024), "s3cret");  // no line end at all
}

TEST_F(SecretFile, ACarriageReturnBeforeTheLineEndIsNotPartOfTheSecret) {
  EXPECT_EQ(read_secret_line(file("s3cret\r\n"), 1024), "s3cret");
  EXPECT_EQ(read_secret_lines(file("user\r\npass\r\n"), 2, 1024),
            (std::vector<std::string>{"user", "pass"}));
  // Only one, only at the end: a '\r' inside is the secret's own.
  EXPECT_EQ(read_secret_line(file("a\rb\r\r\n"), 1024), "a\rb\r");
}

TEST_F(SecretFile, AMissingFileIsUnreadable) {
  EXPECT_EQ(problem_of((dir_ / "absent").string(), 1024), Problem::Unreadable);
}

TEST_F(SecretFile, AnEmptyFileHasNoFirstLine) {
  EXPECT_EQ(problem_of(file(""), 1024), Problem::TooFewLines);
}

TEST_F(SecretFile, AnEmptyFirstLineIsNoSecret) {
  EXPECT_EQ(problem_of(file("\nsecond\n"), 1024), Problem::EmptyLine);
  EXPECT_EQ(problem_of(file("\r\n"), 1024), Problem::EmptyLine);
}

TEST_F(SecretFile, ALineOverTheLimitIsRefusedAndOneAtTheLimitIsRead) {
  EXPECT_EQ(read_secret_line(file(std::string(16, 'k') + "\r\n"), 16), std::string(16, 'k'));
  EXPECT_EQ(problem_of(file(std::string(17, 'k') + "\n"), 16), Problem::TooLong);
  EXPECT_EQ(problem_of(file(std::string(17, 'k')), 16), Problem::TooLong);
  EXPECT_EQ(problem_of(file(std::string(1 << 20, 'k')), 16), Problem::TooLong);
}

TEST_F(SecretFile, AFileShorterThanTheLinesWantedSaysWhichLineIsMissing) {
  try {
    read_secret_lines(file("user\n"), 2, 1024);
    FAIL() << "read";
  } catch (const SecretFileError& e) {
    EXPECT_EQ(e.problem(), Problem::TooFewLines);
    EXPECT_EQ(e.line(), 2u);
  }
  // An empty line is a line (an empty password): the caller decides whether it may be.
  EXPECT_EQ(read_secret_lines(file("user\n\n"), 2, 1024), (std::vector<std::string>{"user", ""}));
  EXPECT_EQ(read_secret_lines(file("user\npass"), 2, 1024),
            (std::vector<std::string>{"user", "pass"}));
}

TEST_F(SecretFile, TheLineOverTheLimitIsNamed) {
  try {
    read_secret_lines(file("user\n" + std::string(40, 'p') + "\n"), 2, 32);
    FAIL() << "read";
  } catch (const SecretFileError& e) {
    EXPECT_EQ(e.problem(), Problem::TooLong);
    EXPECT_EQ(e.line(), 2u);
  }
}

}  // namespace
}  // namespace rapteam
