// Declarative plan tests (docs/testing-plans.md): a <PlanTests> file names a roster and plans and
// holds <Test>s, each a sequence of things that happen (a RAP senses a belief, time passes, a RAP
// fails, a chief assigns) and expectations about plans, roles and messages. Each test runs on a
// fresh simulated team. `rapteam test` prints what this returns.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <rapteam/core/diagnostic.hpp>

namespace rapteam::testing {

struct PlanTestOutcome {
  std::string name;
  std::vector<std::string> failures;  ///< "FILE:LINE:COL: expected ..., found ..."
  bool passed() const { return failures.empty(); }
};

struct PlanTestFileReport {
  std::string file;
  /// Mistakes in the test file or the files it names: nothing ran.
  std::vector<rapteam::Diagnostic> errors;
  std::vector<PlanTestOutcome> tests;

  std::size_t passed() const;
  std::size_t failed() const;
};

/// Loads and runs every test of one file. Never throws for a bad file: its errors are returned.
PlanTestFileReport run_plan_test_file(const std::filesystem::path& file);

/// Loads one file and the roster and plans it names, without running anything (for
/// `rapteam validate`): the errors, and how many tests it holds.
struct PlanTestFileCheck {
  std::vector<rapteam::Diagnostic> errors;
  std::size_t tests = 0;
};
PlanTestFileCheck check_plan_test_file(const std::filesystem::path& file);

}  // namespace rapteam::testing
