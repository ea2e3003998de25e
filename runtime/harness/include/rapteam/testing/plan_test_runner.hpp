// Declarative plan tests (docs/testing-plans.md): a <PlanTests> file names a roster and plans and
// holds <Test>s, each a sequence of things that happen (a RAP senses a belief, time passes, a RAP
// fails, a chief assigns) and expectations about plans, roles and messages. Each test runs on a
// fresh simulated team. `rapteam test` prints what this returns. The file is read by
// plan_test_loader.hpp and checked by plan_test_checker.hpp first: a mistake anywhere in it, the
// roster or the plans is a FILE:LINE:COL error and nothing runs.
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
  /// With PlanTestRunOptions::trace: every step, message and RAP call, in the order they
  /// happened, each with the simulated time ("0.010000s brigade-1: offered ...").
  std::vector<std::string> trace;
  bool passed() const { return failures.empty(); }
};

struct PlanTestRunOptions {
  bool trace = false;
  /// Runs only the tests whose name contains this text (empty: every test).
  std::string filter;
};

struct PlanTestFileReport {
  std::string file;
  /// Mistakes in the test file or the files it names: nothing ran.
  std::vector<rapteam::Diagnostic> errors;
  std::vector<PlanTestOutcome> tests;
  std::size_t filtered_out = 0;  ///< tests not run because of PlanTestRunOptions::filter

  std::size_t passed() const;
  std::size_t failed() const;
};

/// Loads and runs every test of one file. Never throws for a bad file: its errors are returned.
PlanTestFileReport run_plan_test_file(const std::filesystem::path& file,
                                      const PlanTestRunOptions& options = {});

/// Loads one file and the roster and plans it names, without running anything (for
/// `rapteam validate`): the errors, and how many tests it holds.
struct PlanTestFileCheck {
  std::vector<rapteam::Diagnostic> errors;
  std::size_t tests = 0;
};
PlanTestFileCheck check_plan_test_file(const std::filesystem::path& file);

}  // namespace rapteam::testing
