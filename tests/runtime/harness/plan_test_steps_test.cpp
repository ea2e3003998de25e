// The steps and expectations of declarative plan tests (docs/testing-plans.md), each run on the
// simulated team the way `rapteam test` runs it (issue 9, items 4 and 14).
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/testing/plan_test_runner.hpp>

#include "plan_test_files.hpp"

namespace rapteam::testing {
namespace {

using ::testing::HasSubstr;

/// Runs a file with one test of `body`: "passed", or every failure (or load error) on its line.
std::string run(const std::string& name, const std::string& body,
                const std::string& roster = files::roster()) {
  const auto report = run_plan_test_file(files::write(name, files::one_test(body), roster));
  std::string text;
  for (const auto& e : report.errors) {
    text += e.str() + "\n";
  }
  for (const auto& t : report.tests) {
    for (const auto& f : t.failures) {
      text += f + "\n";
    }
  }
  return text.empty() ? "passed" : text;
}

const std::string kSuspicious =
    R"(    <Sense Rap="observer" Class="Area" Id="a1"><Field Name="area" Value="a1"/><Field Name="suspicious" Value="true"/></Sense>
)";

// --- <Settle/> and timers (item 4) ---------------------------------------------------------------

TEST(PlanTestSettle, SettleDoesNotRunTheClockThroughAPlansTimeLimit) {
  EXPECT_EQ(run("settle-limit", kSuspicious + R"(    <Settle/>
    <ExpectPlan Proxy="observer" Plan="Watch[area=a1]" State="active"/>
    <ExpectHolder Proxy="observer" Plan="Watch[area=a1]" Role="Watcher" Rap="alice"/>
    <Settle/>
    <ExpectPlan Proxy="observer" Plan="Watch[area=a1]" State="active"/>)",
                files::roster("autonomous")),
            "passed");
}

TEST(PlanTestSettle, ATimeLimitFiresUnderAdvance) {
  EXPECT_EQ(run("advance-limit", kSuspicious + R"(    <Settle/>
    <Advance Seconds="29"/>
    <ExpectPlan Proxy="observer" Plan="Watch[area=a1]" State="active"/>
    <Advance Seconds="2"/>
    <Settle/>
    <ExpectPlan Proxy="observer" Plan="Watch[area=a1]" State="irrelevant"/>)",
                files::roster("autonomous")),
            "passed");
}

TEST(PlanTestSettle, SettleDeliversEveryMessageInFlightAndWhatFollowsFromIt) {
  EXPECT_EQ(run("settle-messages", files::fire("b3") + R"(    <Settle/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap="brigade-1"/>
    <ExpectTold Rap="brigade-1" Plan="Fight Fire[location=b3]" Role="Primary" Told="true"/>)"),
            "passed");
}

TEST(PlanTestSettle, ARapsDelayedAnswerWaitsForAdvance) {
  EXPECT_EQ(run("settle-delay", R"(    <Rap Id="alice" Answers="accept" Delay="5"/>
)" + kSuspicious + R"(    <Settle/>
    <ExpectOffers Rap="alice" Count="1"/>
    <ExpectHolder Proxy="observer" Plan="Watch[area=a1]" Role="Watcher" Rap=""/>
    <Advance Seconds="6"/>
    <ExpectHolder Proxy="observer" Plan="Watch[area=a1]" Role="Watcher" Rap="alice"/>)"),
            "passed");
}

// --- Steps that stop a test ----------------------------------------------------------------------

TEST(PlanTestRun, AStepThatCannotHappenStopsTheTestInsteadOfCausingKnockOnFailures) {
  const auto text = run("stops", R"(    <Answer Rap="alice" Accept="true"/>
    <ExpectOffers Rap="alice" Count="5"/>
    <ExpectOffers Rap="alice" Count="6"/>)");
  EXPECT_THAT(text, HasSubstr(":5:5: alice has no offer waiting for an answer"));
  EXPECT_THAT(text, HasSubstr(":5:5: the test stops here: 2 later step(s) not run"));
  EXPECT_THAT(text, ::testing::Not(HasSubstr(":6:")));
}

// --- ExpectOffers
// ---------------------------------------------------------------------------------

TEST(PlanTestExpectOffers, MinAndMaxBoundTheCount) {
  // Alice's proxy asks her (Policy="ask"); the brigades' proxies decide for them and never ask.
  EXPECT_EQ(run("offers-bounds", kSuspicious + R"(    <Settle/>
    <ExpectOffers Rap="alice" Min="1"/>
    <ExpectOffers Rap="alice" Max="1"/>
    <ExpectOffers Rap="alice" Min="0" Max="3"/>
    <ExpectAllocationRoles Rap="chief" Max="0"/>)"),
            "passed");
  EXPECT_THAT(
      run("offers-min", kSuspicious + R"(    <Settle/>
    <ExpectOffers Rap="alice" Min="2"/>)"),
      HasSubstr("expected alice to have been offered any role at least 2 time(s), found 1"));
}

TEST(PlanTestExpectOffers, AreFilteredByPlanRoleAndKind) {
  EXPECT_EQ(run("offers-filter", kSuspicious + R"(    <Settle/>
    <ExpectOffers Rap="alice" Plan="Watch[area=a1]" Role="Watcher" Kind="domain" Count="1"/>
    <ExpectOffers Rap="alice" Role="Watcher" Count="1"/>
    <ExpectOffers Rap="alice" Kind="allocation" Count="0"/>
    <ExpectOffers Rap="alice" Plan="Watch[area=a2]" Count="0"/>)"),
            "passed");
}

TEST(PlanTestExpectOffers, SeeAnOfferWithdrawnAndAnswerSaysSo) {
  // Alice is asked to watch and never answers; the plan's time limit ends it (the chief's proxy
  // decides, by Otherwise="irrelevant"), which withdraws the offer.
  EXPECT_EQ(run("withdrawn", R"(    <Rap Id="alice" Answers="silent"/>
)" + kSuspicious + R"(    <Settle/>
    <ExpectOffers Rap="alice" Role="Watcher" Withdrawn="false" Count="1"/>
    <ExpectOffers Rap="alice" Withdrawn="true" Count="0"/>
    <Advance Seconds="31"/>
    <ExpectPlan Proxy="alice" Plan="Watch[area=a1]" State="ended"/>
    <ExpectOffers Rap="alice" Withdrawn="true" Count="1"/>)",
                files::roster("autonomous")),
            "passed");
  EXPECT_THAT(run("answer-withdrawn", R"(    <Rap Id="alice" Answers="silent"/>
)" + kSuspicious + R"(    <Advance Seconds="31"/>
    <Answer Rap="alice" Accept="true"/>)",
                  files::roster("autonomous")),
              HasSubstr("alice has no offer waiting for an answer (1 offer(s), 1 withdrawn)"));
}

// --- Roles
// ----------------------------------------------------------------------------------------

TEST(PlanTestExpectExactlyOne, PassesWhenOneRoleOfAnXorIsHeld) {
  const std::string site =
      R"(    <Sense Rap="observer" Class="Site" Id="s1"><Field Name="site" Value="s1"/><Field Name="burning" Value="true"/></Sense>
    <Settle/>
)";
  EXPECT_EQ(
      run("xor", site + R"(    <ExpectExactlyOne Plan="Choose[site=s1]" Roles="Hose Foam"/>)"),
      "passed");
  EXPECT_THAT(
      run("xor-none", R"(    <ExpectExactlyOne Plan="Choose[site=s1]" Roles="Hose Foam"/>)"),
      HasSubstr("expected exactly one of Choose[site=s1]'s roles Hose Foam to be held, "
                "found 0"));
}

TEST(PlanTestExpectExactlyOne, ARoleLabelNotInThePlanIsAnErrorAtItsColumn) {
  const auto text =
      run("xor-label", R"(    <ExpectExactlyOne Plan="Choose[site=s1]" Roles="Hose Fom"/>)");
  EXPECT_THAT(text, HasSubstr(":5:58: error: Role: 'Choose' has no role labelled 'Fom'"));
  EXPECT_THAT(text, HasSubstr("did you mean 'Foam'?"));
}

TEST(PlanTestExpectTold, IsFalseAfterTheRapGaveTheRoleUpItself) {
  EXPECT_EQ(run("told-giveup", files::fire("b3") + R"(    <Settle/>
    <ExpectTold Rap="brigade-1" Plan="Fight Fire[location=b3]" Role="Primary" Told="true"/>
    <GiveUp Rap="brigade-1" Plan="Fight Fire[location=b3]" Role="Primary" Reason="out of water"/>
    <Settle/>
    <ExpectTold Rap="brigade-1" Plan="Fight Fire[location=b3]" Role="Primary" Told="false"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap="brigade-2"/>)"),
            "passed");
}

TEST(PlanTestExpectTold, IsFalseAfterTheRapFailed) {
  EXPECT_EQ(run("told-fail", files::fire("b3") + R"(    <Settle/>
    <Fail Rap="brigade-1" Reason="engine fire"/>
    <Settle/>
    <ExpectTold Rap="brigade-1" Plan="Fight Fire[location=b3]" Role="Primary" Told="false"/>
    <ExpectTold Rap="brigade-2" Plan="Fight Fire[location=b3]" Role="Primary" Told="true"/>)"),
            "passed");
}

TEST(PlanTestDone, FreesTheRapsCapacityAndKeepsItAsTheHolder) {
  EXPECT_EQ(run("done", files::fire("b3") + R"(    <Settle/>
    <Done Rap="brigade-1" Plan="Fight Fire[location=b3]" Role="Primary"/>
    <Settle/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap="brigade-1"/>
    <ExpectHolders Plan="Fight Fire[location=b3]" Role="Primary" Count="0"/>
    <ExpectTold Rap="brigade-1" Plan="Fight Fire[location=b3]" Role="Primary" Told="false"/>
)" + files::fire("b4") + R"(    <Settle/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b4]" Role="Primary" Rap="brigade-1"/>)"),
            "passed");
}

TEST(PlanTestProgress, ReportsPartialProgressToTheTeam) {
  EXPECT_EQ(run("progress", files::fire("b3") + R"(    <Settle/>
    <Progress Rap="brigade-1" Plan="Fight Fire[location=b3]" Role="Primary" Fraction="0.5"/>
    <Settle/>
    <ExpectMessages Type="role-progress" From="brigade-1" Min="1"/>
    <ExpectPlan Proxy="observer" Plan="Fight Fire[location=b3]" State="active"/>)"),
            "passed");
}

// --- An allocation expert
// -------------------------------------------------------------------------

/// Four fires for three brigades, every role escalated to the chief at once (MaxAsked 0%).
std::string four_fires() {
  return "    <Setup MaxAsked=\"0%\"/>\n" + files::fire("b1") + files::fire("b2") +
         files::fire("b3") + files::fire("b4") + "    <Settle/>\n";
}

TEST(PlanTestExpectAllocationRoles, SeesTheTasksAnAutonomousExpertsProxyPerforms) {
  // The fourth fire finds no free brigade: the chief's proxy holds its task without telling him.
  EXPECT_EQ(run("autonomous-expert",
                four_fires() + R"(    <ExpectAllocationRoles Rap="chief" Count="1"/>)",
                files::roster("autonomous")),
            "passed");
}

TEST(PlanTestExpectAllocationRoles, SeesTheTasksAnExpertWhoPerformsThemHimselfHolds) {
  EXPECT_EQ(run("asking-expert", four_fires() +
                                     R"(    <ExpectAllocationRoles Rap="chief" Count="4"/>
    <Assign Rap="chief" Plan="Fight Fire[location=b1]" Role="Primary" To="brigade-1"/>
    <Settle/>
    <ExpectAllocationRoles Rap="chief" Count="3"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b1]" Role="Primary" Rap="brigade-1"/>)"),
            "passed");
}

TEST(PlanTestDecide, AnswersAnExpertsTimeLimitQuestion) {
  EXPECT_EQ(run("decide", kSuspicious + R"(    <Settle/>
    <Advance Seconds="31"/>
    <Decide Rap="chief" Plan="Watch[area=a1]" End="achieved"/>
    <Settle/>
    <ExpectPlan Proxy="observer" Plan="Watch[area=a1]" State="achieved"/>
    <ExpectPlan Proxy="alice" Plan="Watch[area=a1]" State="ended"/>)"),
            "passed");
}

TEST(PlanTestDecide, ContinueStartsTheTimeLimitAgain) {
  EXPECT_EQ(run("decide-continue", kSuspicious + R"(    <Settle/>
    <Advance Seconds="31"/>
    <Decide Rap="chief" Plan="Watch[area=a1]" End="continue"/>
    <Advance Seconds="40"/>
    <ExpectPlan Proxy="observer" Plan="Watch[area=a1]" State="active"/>)"),
            "passed");
}

// --- Reports
// --------------------------------------------------------------------------------------

TEST(PlanTestReports, ACapabilityReportIsToldToTheTeam) {
  EXPECT_EQ(
      run("capability", R"(    <ReportCapability Rap="brigade-3" Capability="FightFire" Value="1"/>
    <Settle/>
    <ExpectMessages Type="capability-info" From="brigade-3" Min="1"/>
)" + files::fire("b3") + R"(    <Settle/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap="brigade-3"/>)"),
      "passed");
}

TEST(PlanTestReports, AStateReportIsAcceptedAndTypedLikeASensedBelief) {
  EXPECT_EQ(run("state",
                R"(    <ReportState Rap="brigade-2"><Field Name="water" Value="0.5"/></ReportState>
    <Settle/>
    <ExpectPlans Template="Fight Fire" Active="0"/>)"),
            "passed");
}

// --- The network
// ----------------------------------------------------------------------------------

TEST(PlanTestNetwork, AFailedProxyNeitherHearsNorAnswers) {
  EXPECT_EQ(run("fail-proxy", R"(    <FailProxy Proxy="brigade-1"/>
)" + files::fire("b3") + R"(    <Settle/>
    <ExpectOffers Rap="brigade-1" Count="0"/>
    <ExpectTold Rap="brigade-1" Plan="Fight Fire[location=b3]" Role="Primary" Told="false"/>
    <ExpectPlan Proxy="brigade-1" Plan="Fight Fire[location=b3]" State="unknown"/>)"),
            "passed");
}

TEST(PlanTestNetwork, AProxyItsTeammatesBelieveFailedIsPassedNoRoleAndLosesItsRoles) {
  EXPECT_EQ(run("peer-status", files::fire("b3") + R"(    <Settle/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap="brigade-1"/>
    <FailProxy Proxy="brigade-1"/>
    <PeerStatus Proxy="brigade-1" Status="failed"/>
    <Settle/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap="brigade-2"/>
    <ExpectHolder Proxy="chief" Plan="Fight Fire[location=b3]" Role="Primary" Rap="brigade-2"/>)"),
            "passed");
}

TEST(PlanTestNetwork, APeerStatusStepNamesAProxyOfTheRoster) {
  EXPECT_THAT(run("peer-status-bad", R"(    <PeerStatus Proxy="brigade-9" Status="failed"/>)"),
              HasSubstr("brigade-9"));
}

TEST(PlanTestNetwork, ALinkThatLosesEverythingCutsOneDirection) {
  EXPECT_EQ(run("link", R"(    <Link From="observer" To="brigade-1" Loss="1"/>
)" + files::fire("b3") + R"(    <Settle/>
    <ExpectOffers Rap="brigade-1" Count="0"/>
    <ExpectPlan Proxy="brigade-2" Plan="Fight Fire[location=b3]" State="active"/>)"),
            "passed");
}

TEST(PlanTestNetwork, APartitionLosesMessagesAcrossItUntilHealed) {
  EXPECT_EQ(run("partition", R"(    <Partition Raps="observer"/>
)" + files::fire("b3") + R"(    <Settle/>
    <ExpectPlan Proxy="brigade-1" Plan="Fight Fire[location=b3]" State="unknown"/>
    <Heal/>
)" + files::fire("b4") + R"(    <Settle/>
    <ExpectPlan Proxy="brigade-1" Plan="Fight Fire[location=b4]" State="active"/>)"),
            "passed");
}

TEST(PlanTestNetwork, APartitionNamingAnUnknownRapIsAnErrorAtItsColumn) {
  EXPECT_THAT(run("partition-name", R"(    <Partition Raps="observer brigade-9"/>)"),
              HasSubstr(":5:31: error: Raps: no RAP 'brigade-9'"));
}

// brigade-3 is told of the plan and of its end (a teammate a pass goes to right after the
// announcement hears of the plan from the pass alone: docs/communication.md).
TEST(PlanTestExpectOrder, PassesWhenTheMessagesBetweenTwoProxiesCameInThatOrder) {
  const std::string fire_then_out =
      files::fire("b3") + "    <Settle/>\n" + files::fire("b3", "true") + "    <Settle/>\n";
  EXPECT_EQ(run("order", fire_then_out + R"(    <ExpectOrder From="observer" To="brigade-3">
      <Message Type="plan-established"/>
      <Message Type="plan-ended"/>
    </ExpectOrder>)"),
            "passed");
  EXPECT_THAT(run("order-wrong", fire_then_out + R"(    <ExpectOrder From="observer" To="brigade-3">
      <Message Type="plan-ended"/>
      <Message Type="plan-established"/>
    </ExpectOrder>)"),
              HasSubstr("in that order; no plan-established after the first 1 of them"));
}

TEST(PlanTestExpectPlan, EndedMatchesEveryWayAPlanEnds) {
  EXPECT_EQ(run("ended", files::fire("b3") + R"(    <Settle/>
    <ExpectPlan Proxy="observer" Plan="Fight Fire[location=b3]" State="active"/>
)" + files::fire("b3", "true") +
                             R"(    <Settle/>
    <ExpectPlan Proxy="observer" Plan="Fight Fire[location=b3]" State="ended"/>
    <ExpectPlan Proxy="brigade-1" Plan="Fight Fire[location=b3]" State="achieved"/>)"),
            "passed");
}

TEST(PlanTestSetup, ChoosesTheInstantiationPolicy) {
  EXPECT_EQ(run("sensed-only", R"(    <Setup Instantiation="SensedOnly"/>
)" + files::fire("b3") + R"(    <Settle/>
    <ExpectPlans Template="Fight Fire" Active="1"/>)"),
            "passed");
}

// --- rapteam test --trace and --filter
// ------------------------------------------------------------

TEST(PlanTestRunOptions, TraceHasEveryStepMessageAndRapCallWithTheSimulatedTime) {
  const auto file = files::write("trace", files::one_test(kSuspicious + "    <Settle/>"));
  const auto report = run_plan_test_file(file, {.trace = true});
  ASSERT_EQ(report.tests.size(), 1u);
  std::string trace;
  for (const auto& line : report.tests[0].trace) {
    trace += line + "\n";
  }
  EXPECT_THAT(trace, HasSubstr("0.000000s --- "));
  EXPECT_THAT(trace, HasSubstr("<Settle>"));
  EXPECT_THAT(trace,
              HasSubstr("0.010000s observer -> alice allocation-pass Watch[area=a1]/Watcher"));
  EXPECT_THAT(trace, HasSubstr("0.010000s alice: offered Watch[area=a1]/Watcher (domain), offer "));
  EXPECT_THAT(trace, HasSubstr("0.010000s alice: accepts offer"));
  EXPECT_THAT(trace, HasSubstr("s alice: told it has Watch[area=a1]/Watcher (domain)"));
  EXPECT_TRUE(run_plan_test_file(file).tests[0].trace.empty()) << "no trace unless asked";
}

TEST(PlanTestRunOptions, FilterRunsOnlyTheTestsWhoseNameContainsIt) {
  const auto file = files::write("filter", R"(  <Test Name="one fire"><Settle/></Test>
  <Test Name="two fires"><Settle/></Test>
  <Test Name="a flood"><Settle/></Test>)");
  const auto report = run_plan_test_file(file, {.filter = "fire"});
  ASSERT_EQ(report.tests.size(), 2u);
  EXPECT_EQ(report.tests[0].name, "one fire");
  EXPECT_EQ(report.tests[1].name, "two fires");
  EXPECT_EQ(report.filtered_out, 1u);
}

}  // namespace
}  // namespace rapteam::testing
