// Reading a plan-test file (plans/schema/plan-tests.xsd) into its model, with every mistake the
// file shows by itself as a FILE:LINE:COL diagnostic: schema violations, numbers out of range, a
// field value that is not of its Type, Count written together with Min or Max, a MaxAsked or an
// instantiation policy that is none of the known ones, two tests with one name, a test with no
// steps. What needs the roster and plans (RAP, plan and role names) is plan_test_checker.hpp's.
// Safe on any input: never throws, never crashes (tests/runtime/harness/fuzz_plan_test_loader.cpp).
#pragma once

#include <filesystem>
#include <string_view>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/testing/plan_test_model.hpp>

namespace rapteam::testing {

/// Loads one <PlanTests> file; the path as given names it in diagnostics.
Loaded<PlanTestSuite> load_plan_tests(const std::filesystem::path& file);
/// The same from text; `name` stands for the file name in diagnostics.
Loaded<PlanTestSuite> load_plan_tests_from_text(std::string_view xml,
                                                std::string_view name = "<inline>");

}  // namespace rapteam::testing
