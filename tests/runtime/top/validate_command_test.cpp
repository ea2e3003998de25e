// `rapteam validate` as a user runs it: the built binary on good and bad files, its exit status,
// what it prints and where.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kRescue = std::string(RAPTEAM_SOURCE_DIR) + "/plans/rescue/";

struct Result {
  int status = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "/validate_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Runs `rapteam ARGS` (each argument quoted), capturing its exit status and both outputs.
Result run_cli(const std::string& args) {
  // CTest runs each test in its own process, several at once: the pid and a per-process count
  // keep their output files apart.
  static int run = 0;
  const std::string base = ::testing::TempDir() + "/validate_" + std::to_string(::getpid()) + "_" +
                           std::to_string(++run);
  const std::string command =
      std::string("'") + RAPTEAM_CLI + "' " + args + " >'" + base + ".out' 2>'" + base + ".err'";
  const int raw = std::system(command.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(base + ".out");
  r.err = slurp(base + ".err");
  return r;
}

Result validate(const std::vector<std::string>& files) {
  std::string args = "validate";
  for (const auto& f : files) {
    args += " '" + f + "'";
  }
  return run_cli(args);
}

TEST(ValidateCommand, AcceptsTheShippedPlanAndRoster) {
#if !RAPTEAM_WITH_RESCUE
  GTEST_SKIP() << "the shipped roster names the rescue component's adapters, not in this build";
#endif
  // Every shipped plan with the shipped roster: no error, and no capability unused.
  const Result r = validate({kRescue + "determine-priority.xml", kRescue + "fight-fire.xml",
                             kRescue + "rescue-civilian.xml", kRescue + "search-building.xml",
                             kRescue + "watch-fire.xml", kRescue + "roster.xml"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  // With only some of its plans, the capabilities the others need are warnings, exit status 0.
  const Result some = validate({kRescue + "fight-fire.xml", kRescue + "roster.xml"});
  EXPECT_EQ(some.status, 0) << some.err;
  EXPECT_EQ(some.out, "ok: 1 plan file (1 plan), 1 roster (1 team, 9 RAPs), checked together\n");
  EXPECT_THAT(some.err, HasSubstr("roster.xml:32:5: warning: RAP 'robot-1' lists capability "
                                  "'SearchBuilding', which no plan needs\n"));
}

TEST(ValidateCommand, AcceptsFilesInAnyOrderAndAlone) {
#if !RAPTEAM_WITH_RESCUE
  GTEST_SKIP() << "the shipped roster names the rescue component's adapters, not in this build";
#endif
  EXPECT_EQ(validate({kRescue + "roster.xml", kRescue + "fight-fire.xml"}).status, 0);
  const Result plans = validate({kRescue + "fight-fire.xml"});
  EXPECT_EQ(plans.status, 0);
  EXPECT_EQ(plans.out, "ok: 1 plan file (1 plan)\n");
}

TEST(ValidateCommand, PrintsEachErrorAsFileLineColumn) {
  const std::string bad = temp_file("typo.xml", R"(<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"/></Team>
  <Rol Name="FightFire" Label="Primary"/>
  <Role Name="FightFire" Priority="high"/>
</TeamPlanTemplate>)");
  const Result r = validate({bad});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, bad +
                       ":3:3: error: unknown element 'Rol' in <TeamPlanTemplate>; expected one "
                       "of Team, Precondition, Postcondition, Role, Constraint, SubPlan, "
                       "TimeLimit; did you mean 'Role'?\n" +
                       bad +
                       ":4:36: error: attribute 'Priority' of <Role> must be a number from "
                       "0 to 1; found 'high'\n"
                       "rapteam validate: 2 errors\n");
}

TEST(ValidateCommand, ChecksPlansAgainstTheRoster) {
#if !RAPTEAM_WITH_RESCUE
  GTEST_SKIP() << "the shipped roster names the rescue component's adapters, not in this build";
#endif
  const std::string plan = temp_file("needs-medic.xml", R"(<TeamPlanTemplate Name="Treat">
  <Team><Id Name="Response Team"/></Team>
  <Precondition><Key Name="patient" Type="Input"/></Precondition>
  <Role Name="Heal"/>
</TeamPlanTemplate>)");
  const Result r = validate({plan, kRescue + "roster.xml"});
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err,
              StartsWith(plan + ":4:3: error: role 'Heal' needs capability 'Heal', which no RAP "
                                "of team 'Response Team' has; the nearest capability team "
                                "'Response Team' has is 'FightFire'\n"));
  EXPECT_THAT(r.err,
              HasSubstr(kRescue + "roster.xml:16:5: warning: RAP 'brigade-1' lists capability "
                                  "'FightFire', which no plan needs\n"));
  EXPECT_THAT(r.err, EndsWith("rapteam validate: 1 error\n"));
}

TEST(ValidateCommand, ReportsDuplicatesAcrossFiles) {
  const std::string copy = temp_file("copy.xml", slurp(kRescue + "fight-fire.xml"));
  const Result r = validate({kRescue + "fight-fire.xml", copy});
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, StartsWith(copy +
                                ":1:1: error: duplicate plan 'Fight Fire'; first defined "
                                "at " +
                                kRescue + "fight-fire.xml:1:1\n"));
}

TEST(ValidateCommand, MissingBinaryAndUnknownFiles) {
  const std::string binary = temp_file("binary.bin", std::string("\x7f"
                                                                 "ELF\x02\x01\x01\0\0",
                                                                 9));
  const std::string other = temp_file("other.xml", "<Rostr/>");
  const Result r = validate({"/nonexistent/plans.xml", binary, other});
  EXPECT_EQ(r.status, 2);  // every file checked, but a missing one is bad usage
  EXPECT_THAT(r.err, HasSubstr("/nonexistent/plans.xml:1:1: error: cannot read the file"));
  EXPECT_THAT(r.err, HasSubstr(binary + ":1:8: error: a NUL byte"));
  // The kinds the runtime loads, then those of the components this build has.
#if RAPTEAM_WITH_RESCUE
  const std::string kinds = "Roster, PlanTests, Scenario or TeamScript";
#else
  const std::string kinds = "Roster, PlanTests or TeamScript";
#endif
  EXPECT_THAT(r.err, HasSubstr(other +
                               ":1:1: error: unknown document: root element <Rostr> is "
                               "none of TeamPlanTemplate, TeamPlans (plans), " +
                               kinds + "; did you mean <Roster>?"));
  EXPECT_THAT(r.err, HasSubstr("rapteam validate: 3 errors\n"));
}

TEST(ValidateCommand, ChecksPlanTestFilesAndWhatTheyName) {
  const std::string tests =
      std::string(RAPTEAM_SOURCE_DIR) + "/plans/rescue/tests/allocation.tests.xml";
  const Result ok = validate({tests});
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_THAT(ok.out, HasSubstr("1 plan test file (6 tests)"));
  const std::string broken = temp_file("broken.tests.xml", R"(<PlanTests>
  <Roster File="no-such-roster.xml"/>
  <Plans File="no-such-plans.xml"/>
  <Test Name="t"><Settle/></Test>
</PlanTests>)");
  const Result bad = validate({broken});
  EXPECT_EQ(bad.status, 1);
  // A missing file is reported where the test file names it (issue 9, item 16).
  EXPECT_THAT(bad.err,
              HasSubstr("broken.tests.xml:2:11: error: File: cannot read 'no-such-roster.xml'"));
}

// Issue 9, item 13: the names a plan test uses are checked by validate, not found at run time.
TEST(ValidateCommand, ReportsAPlanTestsUnknownNamesAtTheirAttributes) {
  const std::string dir = std::string(RAPTEAM_SOURCE_DIR) + "/plans/rescue/";
  const std::string file =
      temp_file("names.tests.xml", "<PlanTests>\n  <Roster File=\"" + dir +
                                       "tests/team.xml\"/>\n  <Plans File=\"" + dir +
                                       "fight-fire.xml\"/>\n" + R"(  <Test Name="t">
    <Sense Rap="obsrver" Class="Fire" Id="b3"><Field Name="location" Value="b3"/></Sense>
    <ExpectMessages Type="allocation-pas" Count="1"/>
  </Test>
</PlanTests>)");
  const Result r = validate({file});
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("names.tests.xml:5:12: error: Rap: no RAP 'obsrver' in the roster; "
                               "did you mean 'observer'?"));
  EXPECT_THAT(r.err, HasSubstr("names.tests.xml:6:21: error: Type: no message type "
                               "'allocation-pas'"));
}

#if RAPTEAM_WITH_RESCUE
// Scenarios are the rescue component's documents, lent to `rapteam validate`.
TEST(ValidateCommand, ChecksScenarioFilesAsRapteamRunLoadsThem) {
  const std::string scenarios = std::string(RAPTEAM_SOURCE_DIR) + "/plans/rescue/scenarios/";
  const Result ok = validate({scenarios + "single-fire.xml", scenarios + "city-camera.xml"});
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ok.out, "ok: 2 scenarios\n");
  const std::string bad = temp_file("bad-scenario.xml", R"(<Scenario Name="x" Steps="-4"/>)");
  const Result r = validate({bad});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(
      r.err,
      bad + ":1:27: error: steps: -4 must be between 1 and 100000\nrapteam validate: 1 error\n");
}
#endif

TEST(ValidateCommand, NeedsAtLeastOneFile) {
  const Result r = validate({});
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.err, HasSubstr("files"));
}

// A roster whose adapters are checked against the manifests of this build's adapters.
std::string roster_with(const std::string& name, const std::string& rap) {
  return temp_file(name, "<Roster>\n  <Team Name=\"T\"/>\n  <Rap Id=\"r1\" Kind=\"person\" " + rap +
                             "\n  </Rap>\n</Roster>\n");
}

TEST(ValidateCommand, AMisspeltAdapterNameIsLocatedWithDidYouMean) {
  const std::string file =
      roster_with("misspelt-adapter.xml", "Adapter=\"scriptd\">\n    <Member Team=\"T\"/>");
  const Result r = validate({file});
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr(file + ":3:3: error: RAP 'r1' names adapter 'scriptd', which this "
                                      "program does not register; did you mean 'scripted'?"));
}

#if RAPTEAM_TEST_COMPONENT_ADAPTERS
TEST(ValidateCommand, AMisspeltParameterIsLocatedWithDidYouMean) {
  const std::string file = roster_with("misspelt-parameter.xml",
                                       "Adapter=\"sdv.crowd\">\n    <Member Team=\"T\"/>\n    "
                                       "<Parameter Name=\"peroid\" Value=\"3\"/>");
  const Result r = validate({file});
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr(file + ":5:5: error: RAP 'r1': unknown parameter 'peroid'; did "
                                      "you mean 'period'?"));
}

TEST(ValidateCommand, AValueOutOfItsManifestsRangeIsLocated) {
  const std::string file = roster_with("out-of-range.xml",
                                       "Adapter=\"camera.director\">\n    <Member Team=\"T\"/>\n"
                                       "    <Parameter Name=\"eps\" Value=\"1.5\"/>\n"
                                       "    <Parameter Name=\"threads\" Value=\"many\"/>");
  const Result r = validate({file});
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr(file + ":5:5: error: RAP 'r1': parameter 'eps' must be a number "
                                      "between 0 and 1; found '1.5'"));
  EXPECT_THAT(r.err, HasSubstr(file + ":6:5: error: RAP 'r1': parameter 'threads' must be a "
                                      "whole number from 0 to 256; found 'many'"));
}

Result run_adapters(const std::string& flags) {
  return run_cli("adapters " + flags);
}

TEST(AdaptersCommand, ListsTheSdvAndCameraAdaptersWithTheirParameters) {
  const Result text = run_adapters("");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_THAT(text.out, HasSubstr("sdv.crowd: "));
  EXPECT_THAT(text.out, HasSubstr("camera.director: "));
  EXPECT_THAT(text.out, HasSubstr("camera.ptz: "));
  EXPECT_THAT(text.out, HasSubstr("scripted: "));
  EXPECT_THAT(text.out, HasSubstr("  period               number   a number of seconds greater "
                                  "than 0; default 30"));
  const Result json = run_adapters("--json");
  EXPECT_EQ(json.status, 0) << json.err;
  EXPECT_THAT(json.out, HasSubstr("\"name\": \"sdv.crowd\""));
  EXPECT_THAT(json.out, HasSubstr("\"name\": \"eps\""));
  EXPECT_THAT(json.out, HasSubstr("\"high_open\": true"));
}
#endif

}  // namespace
