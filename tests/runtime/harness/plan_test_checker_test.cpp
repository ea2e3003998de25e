// `rapteam validate` and `rapteam test` check a plan-test file whole before anything runs: every
// name a step uses, against the roster and plans, each mistake at its attribute with a
// did-you-mean (issue 9, item 13).
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/testing/plan_test_runner.hpp>

#include "plan_test_files.hpp"

namespace rapteam::testing {
namespace {

using ::testing::HasSubstr;

/// The errors `rapteam validate` prints for a file with one test of `body`.
std::string errors_of(const std::string& name, const std::string& body) {
  const auto check = check_plan_test_file(files::write(name, files::one_test(body)));
  std::string text;
  for (const auto& e : check.errors) {
    text += e.str() + "\n";
  }
  return text.empty() ? "no error" : text;
}

TEST(PlanTestChecker, AnUnknownRapInSenseIsLocatedAtItsAttributeWithADidYouMean) {
  const auto text = errors_of(
      "sense",
      R"(    <Sense Rap="obsrver" Class="Fire" Id="b3"><Field Name="location" Value="b3"/></Sense>)");
  EXPECT_THAT(text, HasSubstr("sense.tests.xml:5:12: error: Rap: no RAP 'obsrver' in the roster; "
                              "did you mean 'observer'?"));
}

TEST(PlanTestChecker, AnUnknownProxyInAnExpectationIsAnError) {
  const auto text = errors_of(
      "proxy",
      R"(    <ExpectPlan Proxy="brigade-9" Plan="Fight Fire[location=b3]" State="active"/>)");
  EXPECT_THAT(text, HasSubstr(":5:17: error: Proxy: no RAP 'brigade-9'"));
  EXPECT_THAT(text, HasSubstr("did you mean 'brigade-1'?"));
}

TEST(PlanTestChecker, AnUnknownRapInRapAndExpectOffersIsAnError) {
  const auto text = errors_of("raps", R"(    <Rap Id="alcie" Answers="reject"/>
    <ExpectOffers Rap="alcie" Count="0"/>)");
  EXPECT_THAT(text,
              HasSubstr(":5:10: error: Id: no RAP 'alcie' in the roster; did you mean 'alice'?"));
  EXPECT_THAT(text, HasSubstr(":6:19: error: Rap: no RAP 'alcie'"));
}

TEST(PlanTestChecker, AnUnknownMessageTypeIsAnErrorWithADidYouMean) {
  const auto text = errors_of("type", R"(    <ExpectMessages Type="allocation-pas" Count="1"/>)");
  EXPECT_THAT(text, HasSubstr(":5:21: error: Type: no message type 'allocation-pas'"));
  EXPECT_THAT(text, HasSubstr("did you mean 'allocation-pass'?"));
}

TEST(PlanTestChecker, AnUnknownMessageTypeInExpectOrderIsLocatedAtItsMessage) {
  const auto text = errors_of("order", R"(    <ExpectOrder From="observer" To="brigade-1">
      <Message Type="plan-establised"/>
    </ExpectOrder>)");
  EXPECT_THAT(text, HasSubstr(":6:16: error: Type: no message type 'plan-establised'"));
  EXPECT_THAT(text, HasSubstr("did you mean 'plan-established'?"));
}

TEST(PlanTestChecker, AnUnknownPlanTemplateIsAnErrorWithADidYouMean) {
  const auto text = errors_of(
      "plan",
      R"(    <ExpectPlan Proxy="observer" Plan="Fight Fier[location=b3]" State="active"/>)");
  EXPECT_THAT(text, HasSubstr(":5:34: error: Plan 'Fight Fier[location=b3]': no plan template "
                              "'Fight Fier'; did you mean 'Fight Fire'?"));
}

TEST(PlanTestChecker, APlanBindingThatNamesAnotherKeyIsAnErrorWithADidYouMean) {
  const auto text = errors_of(
      "binding",
      R"(    <ExpectPlan Proxy="observer" Plan="Fight Fire[locaton=b3]" State="active"/>)");
  EXPECT_THAT(text, HasSubstr(":5:34: error: Plan 'Fight Fire[locaton=b3]': 'locaton' is not an "
                              "input of 'Fight Fire' (its inputs: location); did you mean "
                              "'location'?"));
}

TEST(PlanTestChecker, APlanWithoutItsBindingIsAnErrorThatShowsHowToWriteIt) {
  const auto text =
      errors_of("bare", R"(    <ExpectPlan Proxy="observer" Plan="Fight Fire" State="active"/>)");
  EXPECT_THAT(text, HasSubstr(":5:34: error: Plan 'Fight Fire' is not a plan instance"));
  EXPECT_THAT(text, HasSubstr("'Fight Fire[location=...]'"));
}

TEST(PlanTestChecker, APlanThatLeavesAnInputUnboundIsAnError) {
  const auto text = errors_of(
      "unbound", R"(    <ExpectPlan Proxy="observer" Plan="Fight Fire[]" State="active"/>)");
  EXPECT_THAT(text, HasSubstr("does not bind 'location'"));
}

TEST(PlanTestChecker, APlanWhoseInputsAreNotSortedAsProxiesNameItIsAnError) {
  const auto text = errors_of(
      "sorted",
      R"(    <ExpectPlan Proxy="observer" Plan="Rescue[floor=2,building=b7]" State="unknown"/>)");
  EXPECT_THAT(text, HasSubstr(":5:34: error: Plan 'Rescue[floor=2,building=b7]': write the inputs "
                              "once each, sorted by name, as every proxy names the plan "
                              "('Rescue[building=...,floor=...]')"));
  EXPECT_EQ(
      errors_of(
          "sorted-ok",
          R"(    <ExpectPlan Proxy="observer" Plan="Rescue[building=b7,floor=2]" State="unknown"/>)"),
      "no error");
}

TEST(PlanTestChecker, AnExpectationWithNoCountMinOrMaxIsAnError) {
  const auto text = errors_of("nocount", R"(    <ExpectOffers Rap="alice"/>)");
  EXPECT_THAT(text, HasSubstr(":5:5: error: <ExpectOffers> needs Count, Min or Max"));
}

TEST(PlanTestChecker, AnUnknownRoleLabelIsAnErrorWithADidYouMean) {
  const auto text = errors_of(
      "role",
      R"(    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primry" Rap=""/>)");
  EXPECT_THAT(text, HasSubstr(":5:67: error: Role: 'Fight Fire' has no role labelled 'Primry' "
                              "(its roles: Primary); did you mean 'Primary'?"));
}

TEST(PlanTestChecker, AnUnknownTemplateInExpectPlansIsAnError) {
  const auto text =
      errors_of("template", R"(    <ExpectPlans Template="Fight fires" Active="0"/>)");
  EXPECT_THAT(text, HasSubstr(":5:18: error: Template: no plan template 'Fight fires'"));
}

TEST(PlanTestChecker, AMaxAskedThatIsNoCountPercentageOrInfiniteIsLocatedAtTheAttribute) {
  const auto text = errors_of("maxasked", R"(    <Setup MaxAsked="lots"/>
    <Settle/>)");
  EXPECT_THAT(text, HasSubstr(":5:12: error: MaxAsked 'lots' is not a count, a percentage from "
                              "0% to 100% or 'infinite'"));
  // As in a roster: a share of the team above all of it is refused too.
  EXPECT_THAT(errors_of("maxasked-over", R"(    <Setup MaxAsked="150%"/>
    <Settle/>)"),
              HasSubstr(":5:12: error: MaxAsked '150%' is not a count"));
}

TEST(PlanTestChecker, AnUnknownInstantiationPolicyIsAnErrorWithADidYouMean) {
  const auto text = errors_of("policy", R"(    <Setup Instantiation="SensedOnyl"/>
    <Settle/>)");
  EXPECT_THAT(text, HasSubstr(":5:"));
  EXPECT_THAT(text, HasSubstr("did you mean 'SensedOnly'?"));
}

TEST(PlanTestChecker, AnAssignByARapThatIsNotAnExpertIsAnErrorNotASilentNoOp) {
  const auto text = errors_of(
      "assign-by",
      R"(    <Assign Rap="brigade-1" Plan="Fight Fire[location=b3]" Role="Primary" To="brigade-2"/>)");
  EXPECT_THAT(text, HasSubstr(":5:13: error: <Assign> by 'brigade-1', which is not an allocation "
                              "expert"));
  EXPECT_THAT(text, HasSubstr("the experts: chief"));
}

TEST(PlanTestChecker, AnAssignToARapThatDoesNotExistIsAnError) {
  const auto text = errors_of(
      "assign-to",
      R"(    <Assign Rap="chief" Plan="Fight Fire[location=b3]" Role="Primary" To="brigade-7"/>)");
  EXPECT_THAT(text, HasSubstr(":5:71: error: To: no RAP 'brigade-7' in the roster"));
}

TEST(PlanTestChecker, ADropOrDecideByARapThatIsNotAnExpertIsAnError) {
  const auto text =
      errors_of("drop", R"(    <Drop Rap="observer" Plan="Fight Fire[location=b3]" Role="Primary"/>
    <Decide Rap="alice" Plan="Watch[area=a1]" End="continue"/>)");
  EXPECT_THAT(text, HasSubstr(":5:11: error: <Drop> by 'observer', which is not an allocation"));
  EXPECT_THAT(text, HasSubstr(":6:13: error: <Decide> by 'alice', which is not an allocation"));
}

TEST(PlanTestChecker, TwoTestsWithOneNameAreAnError) {
  const auto file = files::write("duplicate", R"(  <Test Name="same"><Settle/></Test>
  <Test Name="same"><Settle/></Test>)");
  const auto check = check_plan_test_file(file);
  ASSERT_FALSE(check.errors.empty());
  EXPECT_THAT(check.errors.front().str(),
              HasSubstr(":5:9: error: a second test named 'same' (the first is at "));
}

TEST(PlanTestChecker, AnEmptyTestIsAnError) {
  const auto file = files::write("empty", R"(  <Test Name="nothing"/>)");
  const auto check = check_plan_test_file(file);
  ASSERT_FALSE(check.errors.empty());
  EXPECT_THAT(check.errors.front().str(), HasSubstr(":4:3: error: test 'nothing' has no steps"));
}

TEST(PlanTestChecker, AFieldValueThatIsNotOfItsTypeIsALoadErrorNotARunTimeFailure) {
  const auto text = errors_of(
      "field",
      R"(    <Sense Rap="observer" Class="Fire" Id="b3"><Field Name="location" Value="b3" Type="integer"/></Sense>)");
  EXPECT_THAT(text, HasSubstr(":5:"));
  EXPECT_THAT(text, HasSubstr("field 'location': 'b3' is not a integer"));
}

TEST(PlanTestChecker, CountTogetherWithMinIsAnError) {
  const auto text = errors_of("bounds", R"(    <ExpectOffers Rap="alice" Count="1" Min="1"/>)");
  EXPECT_THAT(text, HasSubstr(":5:41: error: <ExpectOffers> takes Count or Min/Max, not both"));
}

TEST(PlanTestChecker, ARosterFileThatIsNotThereIsReportedWhereItIsNamed) {
  const auto file = files::write("noroster", files::one_test("    <Settle/>"));
  std::filesystem::remove(std::filesystem::path(file).parent_path() / "team.xml");
  const auto check = check_plan_test_file(file);
  ASSERT_FALSE(check.errors.empty());
  EXPECT_THAT(check.errors.front().str(), HasSubstr("noroster.tests.xml:2:11: error: File: "
                                                    "cannot read 'team.xml'"));
}

TEST(PlanTestChecker, AFileWithAMistakeRunsNothing) {
  const auto file =
      files::write("runs-nothing", files::one_test(
                                       R"(    <ExpectMessages Type="allocation-pass" Count="0"/>
    <ExpectOffers Rap="nobody" Count="0"/>)"));
  const auto report = run_plan_test_file(file);
  ASSERT_EQ(report.errors.size(), 1u);
  EXPECT_TRUE(report.tests.empty());
}

TEST(PlanTestChecker, EveryShippedPlanTestFileChecksClean) {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(RAPTEAM_SOURCE_DIR) +
                                                               "/plans/rescue/tests")) {
    if (entry.path().string().ends_with(".tests.xml")) {
      const auto check = check_plan_test_file(entry.path());
      EXPECT_TRUE(check.errors.empty())
          << entry.path() << ": " << (check.errors.empty() ? "" : check.errors.front().str());
    }
  }
}

}  // namespace
}  // namespace rapteam::testing
