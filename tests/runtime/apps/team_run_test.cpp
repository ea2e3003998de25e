// `rapteam run --roster TEAM.xml --plans DIR --script EVENTS.xml`: a team that is not the rescue
// team, run from the command line on the simulated clock with scripted RAPs (examples/team-run).
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace rapteam::cli_test;

const std::string kExample = std::string(RAPTEAM_SOURCE_DIR) + "/examples/team-run/";

std::string team_args(const std::string& script = kExample + "events.xml") {
  return "run --roster '" + kExample + "roster.xml' --plans '" + kExample + "plans' --script '" +
         script + "'";
}

TEST(TeamRun, RunsAShippedTeamThatIsNotTheRescueTeamWithATrace) {
  const Result r = run_cli(team_args());
  ASSERT_EQ(r.status, 0) << r.err;
  // Plans, roles and messages, with the simulated time.
  EXPECT_THAT(r.out, HasSubstr("0.000s  plan Fulfil Order[order=o1] established"));
  EXPECT_THAT(r.out, HasSubstr("message supervisor -> picker-1: allocation-pass Fulfil "
                               "Order[order=o1]/Pick"));
  // picker-1 rejects at first (the script's <Rap Answers="reject">), so picker-2 picks o1.
  EXPECT_THAT(r.out, HasSubstr("role Fulfil Order[order=o1]/Pick held by picker-2"));
  EXPECT_THAT(r.out, HasSubstr("role Fulfil Order[order=o2]/Pick held by picker-1"));
  EXPECT_THAT(r.out, HasSubstr("role Fulfil Order[order=o1]/Pack held by packer"));
  EXPECT_THAT(r.out, HasSubstr("plan Fulfil Order[order=o1] ended: achieved"));
  EXPECT_THAT(r.out, HasSubstr("Fulfil Order[order=o2]                   active"));
}

TEST(TeamRun, JsonSummaryOnStdoutAndTheTraceOnStderr) {
  const Result r = run_cli(team_args() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["steps"], 11);
  EXPECT_DOUBLE_EQ(j["simulated_seconds"].get<double>(), 20.0);
  EXPECT_GT(j["messages"].get<int>(), 0);
  EXPECT_EQ(j["plans_known"].size(), 2u);
  EXPECT_EQ(j["plans_known"][0]["plan"], "Fulfil Order[order=o1]");
  EXPECT_EQ(j["plans_known"][0]["state"], "achieved");
  EXPECT_EQ(j["plans_known"][1]["state"], "active");
  EXPECT_EQ(j["raps"][0]["id"], "picker-1");
  EXPECT_EQ(j["raps"][0]["offers"], 2);
  EXPECT_EQ(j["raps"][0]["rejected"], 1);
  EXPECT_EQ(j["raps"][0]["holding"], nlohmann::json::array({"Fulfil Order[order=o2]/Pick"}));
  EXPECT_THAT(r.err, HasSubstr("plan Fulfil Order[order=o1] established"));
}

TEST(TeamRun, TheSameRunEveryTime) {
  const Result a = run_cli(team_args() + " --json");
  const Result b = run_cli(team_args() + " --json");
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(a.err, b.err);
}

TEST(TeamRun, ANameTheScriptGetsWrongIsLocatedWithDidYouMeanAndNothingRuns) {
  const std::string script = temp_file("typo-events.xml", R"(<TeamScript>
  <Rap Id="picker1" Answers="reject"/>
  <Done Rap="packer" Plan="Fulfil Ordr[order=o1]" Role="Pack"/>
  <Done Rap="packer" Plan="Fulfil Order[order=o1]" Role="Pak"/>
</TeamScript>)");
  const Result r = run_cli(team_args(script));
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr(script + ":2:12: error: no RAP 'picker1' in the roster; did you "
                                        "mean 'picker-1'?"));
  EXPECT_THAT(r.err, HasSubstr(script + ":3:28: error: no plan 'Fulfil Ordr' in the plans; did "
                                        "you mean 'Fulfil Order'?"));
  EXPECT_THAT(r.err, HasSubstr(script + ":4:58: error: plan 'Fulfil Order' has no role 'Pak'; "
                                        "did you mean 'Pack'?"));
  EXPECT_THAT(r.err, HasSubstr("nothing ran"));
  EXPECT_EQ(r.out, "");
}

TEST(TeamRun, TheScriptIsCheckedAgainstItsSchemaWithLocatedErrors) {
  const std::string script = temp_file("bad-events.xml", R"(<TeamScript>
  <Advance Seconds="-3"/>
  <Wait Seconds="3"/>
</TeamScript>)");
  const Result run = run_cli(team_args(script));
  EXPECT_EQ(run.status, 1);
  EXPECT_THAT(run.err, HasSubstr(script + ":2:"));
  const Result validate = run_cli("validate '" + script + "'");
  EXPECT_EQ(validate.status, 1);
  EXPECT_THAT(validate.err, HasSubstr(script + ":2:"));
  EXPECT_THAT(validate.err, HasSubstr(script + ":3:"));
}

TEST(TeamRun, ValidateRecognisesATeamScript) {
  const Result r = run_cli("validate '" + kExample + "events.xml' '" + kExample + "roster.xml' '" +
                           kExample + "plans/fulfil-order.xml'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("1 team script"));
}

TEST(TeamRun, AStepThatCannotBeDoneIsReportedAndExitsOne) {
  const std::string script = temp_file("no-offer-events.xml", R"(<TeamScript>
  <Answer Rap="packer" Accept="true"/>
</TeamScript>)");
  const Result r = run_cli(team_args(script));
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr(script + ":2:3: packer has no offer waiting for an answer"));
}

TEST(TeamRun, BadUsageIsTwo) {
  // Part of a team run only, a missing file, or an option of the rescue run with it.
  EXPECT_EQ(run_cli("run --roster '" + kExample + "roster.xml'").status, 2);
  const Result missing = run_cli(team_args(kExample + "nothere.xml"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_THAT(missing.err, HasSubstr("nothere.xml:1:1: error: cannot read the file"));
#if RAPTEAM_WITH_RESCUE
  const Result mixed = run_cli(team_args() + " --brigades 3");
  EXPECT_EQ(mixed.status, 2);
  EXPECT_THAT(mixed.err, HasSubstr("--brigades is not an option of a team run"));
#endif
  EXPECT_EQ(run_cli(team_args() + " --seed -1").status, 2);
}

TEST(TeamRun, TheSeedOptionReplacesTheScriptsSeed) {
  EXPECT_EQ(run_cli(team_args() + " --seed 3 --json").status, 0);
}

}  // namespace
