// One exit-status convention for every command (README.md, `rapteam --help`): 0 success, 1 a
// failed check or test, 2 bad usage (an unknown option, a missing argument, a value out of range,
// a file that does not exist). CLI11's own codes (105, 106, 109, ...) never reach the user.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace rapteam::cli_test;

const std::string kSource = RAPTEAM_SOURCE_DIR;

TEST(ExitStatus, AnUnknownOptionIsBadUsageInEveryCommand) {
  for (const char* command : {"validate x.xml", "test x.tests.xml", "bench allocate", "adapters"}) {
    const Result r = run_cli(std::string(command) + " --bogus");
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("rapteam: error: The following argument"));
    EXPECT_THAT(r.err, HasSubstr("--bogus")) << command;
  }
#if RAPTEAM_WITH_RESCUE
  EXPECT_EQ(run_cli("run --bogus").status, 2);
  EXPECT_EQ(run_cli("experiment --bogus").status, 2);
#endif
  EXPECT_EQ(run_cli("no-such-command").status, 2);
  EXPECT_EQ(run_cli("").status, 2);  // a command is required
}

TEST(ExitStatus, AMissingArgumentIsBadUsage) {
  const Result r = run_cli("validate");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("rapteam: error: files is required"));
  EXPECT_EQ(run_cli("test").status, 2);
}

TEST(ExitStatus, AMissingFileIsBadUsageAndReportedAlikeByValidateAndTest) {
  const Result test = run_cli("test nothere.tests.xml");
  EXPECT_EQ(test.status, 2);
  EXPECT_EQ(test.err,
            "nothere.tests.xml:1:1: error: cannot read the file: No such file or "
            "directory\n");
  const Result validate = run_cli("validate nothere.xml");
  EXPECT_EQ(validate.status, 2);
  EXPECT_THAT(validate.err,
              HasSubstr("nothere.xml:1:1: error: cannot read the file: No such file or directory"));
}

TEST(ExitStatus, AFailedCheckOrTestIsOne) {
  const std::string bad = temp_file("bad-plan.xml", "<TeamPlanTemplate/>");
  EXPECT_EQ(run_cli("validate '" + bad + "'").status, 1);
  const std::string failing = temp_file("failing.tests.xml", R"(<PlanTests>
  <Roster File=")" + kSource + R"(/plans/rescue/tests/team.xml"/>
  <Plans File=")" + kSource + R"(/plans/rescue/fight-fire.xml"/>
  <Test Name="nothing happens, yet a plan is expected"><Settle/>
    <ExpectPlans Template="Fight Fire" Active="1"/></Test>
</PlanTests>)");
  const Result r = run_cli("test '" + failing + "'");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("0 passed, 1 failed"));
}

TEST(ExitStatus, ARosterATestNamesThatIsNotThereIsReportedAtTheLineThatNamesIt) {
  const std::string tests = temp_file("missing-roster.tests.xml", R"(<PlanTests>
  <Roster File="no-such-roster.xml"/>
  <Plans File="no-such-plans.xml"/>
  <Test Name="t"><Settle/></Test>
</PlanTests>)");
  const Result r = run_cli("test '" + tests + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr(tests + ":2:11: error: File: cannot read 'no-such-roster.xml'"));
  EXPECT_THAT(r.err, HasSubstr(tests + ":3:10: error: File: cannot read 'no-such-plans.xml'"));
  EXPECT_THAT(r.err, Not(HasSubstr("no-such-roster.xml:1:1")));
}

TEST(ExitStatus, HelpAndVersionAreZeroAndHelpStatesTheConvention) {
  const Result help = run_cli("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_THAT(help.out, HasSubstr("Exit status: 0 success, 1 a failed check or test"));
  EXPECT_THAT(help.out, HasSubstr("2 bad usage"));
  for (const char* command : {"validate", "test", "bench allocate", "adapters"}) {
    const Result r = run_cli(std::string(command) + " --help");
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_THAT(r.out, HasSubstr("Exit status: 0")) << command;
    EXPECT_THAT(r.out, HasSubstr("2 ")) << command;
  }
  EXPECT_EQ(run_cli("--version").status, 0);
}

TEST(OptionRanges, AValueOutOfRangeIsBadUsageNotCli11sCode) {
  EXPECT_EQ(run_cli("bench allocate --proxies 0").status, 2);
  EXPECT_EQ(run_cli("bench allocate --capacity 99999999999999999999").status, 2);
#if RAPTEAM_WITH_RESCUE
  EXPECT_EQ(run_cli("run --steps 0 --no-db").status, 2);
  EXPECT_EQ(run_cli("run --brigades -1 --no-db").status, 2);
#endif
}

TEST(OptionRanges, ASeedOutsideSixtyFourBitsIsRefusedNotWrapped) {
  for (const char* seed : {"99999999999999999999999", "-1", "1.5", "x"}) {
    const Result r = run_cli(std::string("bench allocate --quiet --roles 1 --seed ") + seed);
    EXPECT_EQ(r.status, 2) << seed;
    EXPECT_THAT(r.err, HasSubstr("a seed is a whole number from 0 to 18446744073709551615"))
        << seed;
  }
  EXPECT_EQ(
      run_cli("bench allocate --quiet --proxies 2 --roles 1 --seed 18446744073709551615").status,
      0);
#if RAPTEAM_WITH_RESCUE
  EXPECT_EQ(run_cli("run --no-db --seed -1").status, 2);
  EXPECT_EQ(run_cli("run --no-db --seed 99999999999999999999999").status, 2);
  EXPECT_EQ(run_cli("experiment --no-db --first-seed -1").status, 2);
#endif
}

TEST(OptionRanges, BenchMaxAskedIsBoundedAsRunIs) {
  const Result r = run_cli("bench allocate --quiet --roles 1 --max-asked 1000%");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("a percentage from 0% to 100%"));
  EXPECT_EQ(run_cli("bench allocate --quiet --proxies 2 --roles 1 --max-asked 100%").status, 0);
}

}  // namespace
