// Runs the built `rapteam` binary as a user would, capturing its exit status and both outputs.
#pragma once

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace rapteam::cli_test {

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/cli_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// `rapteam ARGS` (ARGS as a shell would split them); the output files are per process and call,
/// since CTest runs several tests at once.
inline Result run_cli(const std::string& args) {
  static int run = 0;
  const std::string base =
      ::testing::TempDir() + "/cli_" + std::to_string(::getpid()) + "_" + std::to_string(++run);
  const std::string command =
      std::string("'") + RAPTEAM_CLI + "' " + args + " >'" + base + ".out' 2>'" + base + ".err'";
  const int raw = std::system(command.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  return r;
}

}  // namespace rapteam::cli_test
