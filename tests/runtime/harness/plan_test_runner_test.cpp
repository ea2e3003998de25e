// The plan-test runner reads its numbers as plans are read: bounded, with FILE:LINE:COL errors.
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <rapteam/testing/plan_test_runner.hpp>

namespace rapteam::testing {
namespace {

using ::testing::HasSubstr;

const std::string kTests = std::string(RAPTEAM_SOURCE_DIR) + "/plans/rescue/tests/";

std::string tests_file(const std::string& name, const std::string& test_body) {
  const std::string path =
      ::testing::TempDir() + "/runner_" + std::to_string(::getpid()) + "_" + name + ".tests.xml";
  std::ofstream(path) << "<PlanTests>\n"
                      << "  <Roster File=\"" << kTests << "team.xml\"/>\n"
                      << "  <Plans File=\"" << kTests << "../fight-fire.xml\"/>\n"
                      << "  <Test Name=\"t\">\n"
                      << test_body << "\n"
                      << "  </Test>\n"
                      << "</PlanTests>\n";
  return path;
}

std::string first_error(const PlanTestFileReport& report) {
  return report.errors.empty() ? std::string("no error") : report.errors.front().str();
}

TEST(PlanTestRunner, AcceptsAnOrdinarySetupAndDelay) {
  const auto file = tests_file("ordinary", R"(    <Setup Seed="7" Latency="0.01" Loss="0"/>
    <Rap Id="brigade-1" Answers="accept" Delay="2"/>
    <Advance Seconds="1"/>
    <ExpectMessages Type="allocation-pass" Min="0" Max="5"/>)");
  const PlanTestFileReport report = run_plan_test_file(file);
  EXPECT_TRUE(report.errors.empty()) << first_error(report);
  ASSERT_EQ(report.tests.size(), 1u);
  EXPECT_TRUE(report.tests[0].passed());
}

TEST(PlanTestRunner, AnOversizedSeedIsALocatedErrorNotAnException) {
  const auto file = tests_file("seed", R"(    <Setup Seed="99999999999999999999999"/>)");
  PlanTestFileReport report;
  ASSERT_NO_THROW(report = run_plan_test_file(file));
  ASSERT_FALSE(report.errors.empty());
  EXPECT_THAT(first_error(report), HasSubstr(file + ":5:"));
  EXPECT_THAT(first_error(report), HasSubstr("Seed"));
  EXPECT_TRUE(report.tests.empty());  // nothing ran
}

TEST(PlanTestRunner, ADelayOfTenTrillionSecondsIsALocatedError) {
  const auto file =
      tests_file("delay", R"(    <Rap Id="brigade-1" Answers="accept" Delay="1e13"/>)");
  PlanTestFileReport report;
  ASSERT_NO_THROW(report = run_plan_test_file(file));
  ASSERT_FALSE(report.errors.empty());
  EXPECT_THAT(first_error(report), HasSubstr(file + ":5:"));
  EXPECT_THAT(first_error(report), HasSubstr("1e13"));
  EXPECT_TRUE(report.tests.empty());
}

TEST(PlanTestRunner, ValidateSeesAnOversizedCountToo) {
  const auto file = tests_file(
      "count", R"(    <ExpectMessages Type="allocation-pass" Count="18446744073709551616"/>)");
  const PlanTestFileCheck check = check_plan_test_file(file);
  ASSERT_FALSE(check.errors.empty());
  EXPECT_THAT(check.errors.front().str(), HasSubstr(file + ":5:"));
}

}  // namespace
}  // namespace rapteam::testing
