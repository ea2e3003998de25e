// `rapteam test FILE...`: runs declarative plan tests (docs/testing-plans.md), one line per test,
// then "N passed, N failed". Exits 0 only if every test of every file passed. --trace prints every
// step, message and RAP call of each test with its simulated time; --filter TEXT runs only the
// tests whose name contains TEXT.
#include <cstdio>
#include <string>
#include <vector>

#include <rapteam/testing/plan_test_runner.hpp>

#include "commands.hpp"

namespace rapteam::cli {

void add_test_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("test", "Run declarative plan tests (<PlanTests> files)");
  auto files = std::make_shared<std::vector<std::string>>();
  // Not CLI::ExistingFile: a missing file is reported as `rapteam validate` reports it.
  cmd->add_option("files", *files, "plan test files")->required();
  auto options = std::make_shared<testing::PlanTestRunOptions>();
  cmd->add_flag("--trace", options->trace,
                "print every step, message and RAP call of each test, with the simulated time");
  cmd->add_option("--filter", options->filter, "run only the tests whose name contains this text");
  cmd->footer(
      "Exit status: 0 if every test passed, 1 if a test failed or a file did not load, 2 for bad "
      "usage (an unknown option, no file, a file that does not exist).");
  cmd->callback([files, options] {
    command::require_readable_files(*files);
    std::size_t filtered_out = 0;
    std::size_t passed = 0;
    std::size_t failed = 0;
    for (const auto& file : *files) {
      const auto report = testing::run_plan_test_file(file, *options);
      filtered_out += report.filtered_out;
      for (const auto& error : report.errors) {
        std::fprintf(stderr, "%s\n", error.str().c_str());
      }
      if (!report.errors.empty()) {
        std::printf("FAIL %s: the file did not load\n", file.c_str());
        ++failed;
        continue;
      }
      for (const auto& test : report.tests) {
        std::printf("%s %s: %s\n", test.passed() ? "ok  " : "FAIL", file.c_str(),
                    test.name.c_str());
        for (const auto& line : test.trace) {
          std::printf("     | %s\n", line.c_str());
        }
        for (const auto& failure : test.failures) {
          std::printf("     %s\n", failure.c_str());
        }
      }
      passed += report.passed();
      failed += report.failed();
    }
    if (filtered_out > 0) {
      std::printf("%zu passed, %zu failed, %zu not matching --filter\n", passed, failed,
                  filtered_out);
    } else {
      std::printf("%zu passed, %zu failed\n", passed, failed);
    }
    if (failed > 0) {
      throw CLI::RuntimeError(command::kExitFailed);
    }
  });
}

}  // namespace rapteam::cli
