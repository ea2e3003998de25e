// Semantic mistakes in plans, each caught at the right FILE:LINE:COL with a message that says what
// to change. The file is rejected whole: no library comes back.
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/top/loader.hpp>

namespace rapteam::top {
namespace {

using ::testing::ElementsAre;

std::vector<std::string> errors_of(std::string_view xml) {
  auto loaded = load_plans_from_text(xml, "p.xml");
  EXPECT_NE(loaded.ok(), !loaded.errors.empty());
  EXPECT_EQ(loaded.value.has_value(), loaded.errors.empty());
  std::vector<std::string> out;
  for (const auto& d : loaded.errors) {
    out.push_back(d.str());
  }
  return out;
}

TEST(PlanErrors, DuplicatePlanNamesInOneFile) {
  EXPECT_THAT(errors_of(R"(<TeamPlans>
  <TeamPlanTemplate Name="A"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="x" Type="Input"/></Precondition></TeamPlanTemplate>
  <TeamPlanTemplate Name="A"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="x" Type="Input"/></Precondition></TeamPlanTemplate>
</TeamPlans>)"),
              ElementsAre("p.xml:4:3: error: duplicate plan 'A'; first defined at p.xml:2:3"));
}

TEST(PlanErrors, DuplicatePlanNamesAcrossFiles) {
  const std::string dir = ::testing::TempDir();
  const std::string a = dir + "/dup_a.xml";
  const std::string b = dir + "/dup_b.xml";
  const char* plan = R"(<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="T"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
</TeamPlanTemplate>)";
  std::ofstream(a) << plan;
  std::ofstream(b) << "\n\n" << plan;
  auto loaded = load_plans({a, b});
  ASSERT_FALSE(loaded.ok());
  ASSERT_EQ(loaded.errors.size(), 1u);
  EXPECT_EQ(loaded.errors[0].str(),
            b + ":3:1: error: duplicate plan 'Fight Fire'; first defined at " + a + ":1:1");
}

TEST(PlanErrors, PreconditionGroupsMustBindTheSameInputs) {
  EXPECT_THAT(
      errors_of(R"(<TeamPlanTemplate Name="A">
  <Team><Id Name="T"/></Team>
  <Precondition><Key Name="building" Type="Input"/></Precondition>
  <Precondition><Key Name="building" Type="Input"/><Key Name="floor" Type="Input"/></Precondition>
</TeamPlanTemplate>)"),
      ElementsAre("p.xml:4:3: error: this <Precondition> binds inputs building, floor, but the one "
                  "at p.xml:3:3 binds input building; every precondition of a plan must bind the "
                  "same Input keys"));
}

TEST(PlanErrors, InputKeysBelongInPreconditionsOnly) {
  EXPECT_THAT(errors_of(R"(<TeamPlanTemplate Name="A">
  <Team><Id Name="T"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
  <Postcondition Type="achieved"><Key Name="x" Type="Input"/></Postcondition>
</TeamPlanTemplate>)"),
              ElementsAre("p.xml:4:54: error: key 'x' is an Input in a <Postcondition>; only "
                          "preconditions bind inputs (a postcondition tests beliefs about the "
                          "plan's binding: write Value=\"...\")"));
}

TEST(PlanErrors, AKeyIsEitherAnInputOrATest) {
  EXPECT_THAT(
      errors_of(R"(<TeamPlanTemplate Name="A">
  <Team><Id Name="T"/></Team>
  <Precondition>
    <Key Name="x" Type="Input" Value="b3"/>
    <Key Name="y" Type="True" Value="False"/>
    <Key Name="z"/>
  </Precondition>
</TeamPlanTemplate>)"),
      ElementsAre("p.xml:4:32: error: key 'x' is an input (Type=\"Input\") and also has a Value; "
                  "an input binds whatever the belief holds, so drop the Value",
                  "p.xml:5:31: error: key 'y' has both Type=\"True\" and Value=\"False\"; write "
                  "the literal to compare once, as Value",
                  "p.xml:6:5: error: key 'z' needs Value=\"...\" (the field must equal it) or "
                  "Type=\"Input\" (it binds a plan input)"));
}

TEST(PlanErrors, AKeyIsTestedOncePerCondition) {
  EXPECT_THAT(errors_of(R"(<TeamPlanTemplate Name="A">
  <Team><Id Name="T"/></Team>
  <Precondition>
    <Key Name="x" Type="Input"/>
    <Key Name="x" Value="1"/>
  </Precondition>
</TeamPlanTemplate>)"),
              ElementsAre("p.xml:5:5: error: key 'x' appears twice in this <Precondition> (first "
                          "at p.xml:4:5); each key is tested once"));
}

TEST(PlanErrors, RoleLabelsAreUnique) {
  // Without Labels both roles would be labelled by their Name.
  EXPECT_THAT(errors_of(R"(<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="T"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
  <Role Name="FightFire"/>
  <Role Name="FightFire"/>
  <Role Name="Scout" Label="Primary"/>
  <Role Name="Other" Label="Primary"/>
</TeamPlanTemplate>)"),
              ElementsAre("p.xml:5:3: error: role label 'FightFire' is used twice in plan 'Fight "
                          "Fire' (first at p.xml:4:3); give each role its own Label",
                          "p.xml:7:29: error: role label 'Primary' is used twice in plan 'Fight "
                          "Fire' (first at p.xml:6:3); give each role its own Label"));
}

TEST(PlanErrors, ConstraintsNameKnownRolesAtLeastTwoOnce) {
  EXPECT_THAT(
      errors_of(R"(<TeamPlanTemplate Name="A">
  <Team><Id Name="T"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
  <Role Name="FightFire" Label="Primary"/>
  <Role Name="FightFire" Label="Secondary"/>
  <Constraint Type="AND" Roles="Primay Secondary"/>
  <Constraint Type="XOR" Roles="Primary Primary"/>
  <Constraint Type="Sequence" Roles="Primary"/>
</TeamPlanTemplate>)"),
      ElementsAre("p.xml:6:33: error: unknown role 'Primay' in <Constraint>; plan 'A' has roles "
                  "Primary, Secondary; did you mean 'Primary'?",
                  "p.xml:7:33: error: role 'Primary' is named twice in this <Constraint>",
                  "p.xml:8:38: error: a <Constraint> relates at least two roles (their labels, "
                  "separated by spaces); found 'Primary'"));
}

TEST(PlanErrors, UnknownSubPlanSuggestsTheName) {
  EXPECT_THAT(errors_of(R"(<TeamPlans>
  <TeamPlanTemplate Name="Fight Fire"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="x" Type="Input"/></Precondition>
    <SubPlan Name="Serch Building"/>
    <SubPlan Name="Nothing Like It"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="Search Building"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="x" Type="Input"/></Precondition>
  </TeamPlanTemplate>
</TeamPlans>)"),
              ElementsAre("p.xml:4:5: error: unknown sub-plan 'Serch Building'; did you mean "
                          "'Search Building'?",
                          "p.xml:5:5: error: unknown sub-plan 'Nothing Like It'; no plan of that "
                          "name is loaded"));
}

TEST(PlanErrors, SubPlanCycles) {
  EXPECT_THAT(errors_of(R"(<TeamPlans>
  <TeamPlanTemplate Name="A"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="x" Type="Input"/></Precondition>
    <SubPlan Name="B"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="B"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="x" Type="Input"/></Precondition>
    <SubPlan Name="A"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="C"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="x" Type="Input"/></Precondition>
    <SubPlan Name="C"/>
  </TeamPlanTemplate>
</TeamPlans>)"),
              ElementsAre("p.xml:8:5: error: sub-plan cycle: 'A' -> 'B' -> 'A'; a plan cannot "
                          "contain itself",
                          "p.xml:12:5: error: sub-plan cycle: 'C' -> 'C'; a plan cannot contain "
                          "itself"));
}

TEST(PlanErrors, ASubPlansInputsMustBeBoundByTheParent) {
  EXPECT_THAT(errors_of(R"(<TeamPlans>
  <TeamPlanTemplate Name="Fight Fire"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="location" Type="Input"/></Precondition>
    <SubPlan Name="Search Room"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="Search Room"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="location" Type="Input"/><Key Name="room" Type="Input"/></Precondition>
  </TeamPlanTemplate>
</TeamPlans>)"),
              ElementsAre("p.xml:4:5: error: sub-plan 'Search Room' needs input 'room', which "
                          "plan 'Fight Fire' does not bind (it binds input location)"));
}

// Issue 9, item 12: a sub-plan with no inputs of its own runs under its parent's whole binding,
// so every plan that uses it must bind the same inputs; otherwise one parent would start it with
// a binding the other's beliefs could never be about.
TEST(PlanErrors, ASubPlanWithoutInputsIsUsedOnlyByPlansThatBindTheSameInputs) {
  EXPECT_THAT(errors_of(R"(<TeamPlans>
  <TeamPlanTemplate Name="Pack Order"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="order" Type="Input"/></Precondition>
    <SubPlan Name="Quality Check"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="Fill Bin"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="bin" Type="Input"/></Precondition>
    <SubPlan Name="Quality Check"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="Quality Check"><Team><Id Name="T"/></Team></TeamPlanTemplate>
</TeamPlans>)"),
              ElementsAre("p.xml:8:5: error: sub-plan 'Quality Check' has no inputs of its own, "
                          "so it runs under its parent's whole binding: plan 'Fill Bin' binds "
                          "input bin, but plan 'Pack Order' (p.xml:4:5) binds input order; give "
                          "'Quality Check' inputs of its own"));
}

// A sub-plan without inputs passes its parent's binding on, so its own sub-plans may use those
// inputs.
TEST(PlanErrors, ASubPlanWithoutInputsPassesItsParentsInputsOn) {
  EXPECT_THAT(errors_of(R"(<TeamPlans>
  <TeamPlanTemplate Name="Pack Order"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="order" Type="Input"/></Precondition>
    <SubPlan Name="Quality Check"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="Quality Check"><Team><Id Name="T"/></Team>
    <SubPlan Name="Weigh"/>
    <SubPlan Name="Scan"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="Weigh"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="order" Type="Input"/><Key Name="packed" Value="true"/></Precondition>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="Scan"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="bin" Type="Input"/></Precondition>
  </TeamPlanTemplate>
</TeamPlans>)"),
              ElementsAre("p.xml:8:5: error: sub-plan 'Scan' needs input 'bin', which plan "
                          "'Quality Check' does not bind (it binds input order)"));
}

TEST(PlanErrors, ASubPlanIsNamedOnce) {
  EXPECT_THAT(errors_of(R"(<TeamPlans>
  <TeamPlanTemplate Name="A"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="x" Type="Input"/></Precondition>
    <SubPlan Name="B"/>
    <SubPlan Name="B"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="B"><Team><Id Name="T"/></Team></TeamPlanTemplate>
</TeamPlans>)"),
              ElementsAre("p.xml:5:5: error: sub-plan 'B' is named twice in plan 'A' (first at "
                          "p.xml:4:5)"));
}

TEST(PlanErrors, AtMostOneTimeLimit) {
  EXPECT_THAT(errors_of(R"(<TeamPlanTemplate Name="A">
  <Team><Id Name="T"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
  <TimeLimit Seconds="60"/>
  <TimeLimit Seconds="120"/>
</TeamPlanTemplate>)"),
              ElementsAre("p.xml:5:3: error: plan 'A' has a second <TimeLimit> (the first is at "
                          "p.xml:4:3); a plan has at most one"));
}

TEST(PlanErrors, APlanThatCouldNeverStart) {
  EXPECT_THAT(errors_of(R"(<TeamPlanTemplate Name="Idle">
  <Team><Id Name="T"/></Team>
  <Role Name="Wait"/>
</TeamPlanTemplate>)"),
              ElementsAre("p.xml:1:1: error: plan 'Idle' has no <Precondition> and is no other "
                          "plan's sub-plan, so it could never start"));
}

TEST(PlanErrors, EveryErrorOfAFileIsReportedAndTheFileRejectedWhole) {
  auto loaded = load_plans_from_text(R"(<TeamPlans>
  <TeamPlanTemplate Name="Good"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="x" Type="Input"/></Precondition>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="Bad"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="x" Type="Input"/></Precondition>
    <Role Name="R"/><Role Name="R"/>
    <TimeLimit Seconds="1"/><TimeLimit Seconds="2"/>
  </TeamPlanTemplate>
</TeamPlans>)",
                                     "p.xml");
  EXPECT_FALSE(loaded.value.has_value());
  ASSERT_EQ(loaded.errors.size(), 2u);
  EXPECT_EQ(loaded.errors[0].where.str(), "p.xml:7:21");
  EXPECT_EQ(loaded.errors[1].where.str(), "p.xml:8:29");
}

// docs/top-language.md, "In how many passes errors are reported": each pass reports every error
// it finds, on what passed the passes before it.
TEST(PlanErrors, ASchemaErrorHidesTheTemplateErrorsOfItsFile) {
  EXPECT_THAT(errors_of(R"(<TeamPlanTemplate Name="A"><Team><Id Name="T"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
  <Role Name="R" Priority="high"/><Role Name="R" Priority="2"/>
</TeamPlanTemplate>)"),
              ElementsAre("p.xml:3:28: error: attribute 'Priority' of <Role> must be a number "
                          "from 0 to 1; found 'high'",
                          "p.xml:3:60: error: attribute 'Priority' of <Role> must be a number "
                          "from 0 to 1; found '2'"));
}

TEST(PlanErrors, ATemplateErrorKeepsItsFileOutOfTheLibraryChecks) {
  EXPECT_THAT(errors_of(R"(<TeamPlans>
  <TeamPlanTemplate Name="A"><Team><Id Name="T"/></Team>
    <Precondition><Key Name="x" Type="Input"/></Precondition>
    <Role Name="R"/><Role Name="R"/>
    <SubPlan Name="Nope"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="A"><Team><Id Name="T"/></Team></TeamPlanTemplate>
</TeamPlans>)"),
              ElementsAre("p.xml:4:21: error: role label 'R' is used twice in plan 'A' (first "
                          "at p.xml:4:5); give each role its own Label"));
}

TEST(PlanErrors, ABrokenFileStillLeavesTheOtherFilesCyclesReported) {
  const std::string dir = ::testing::TempDir();
  const std::string cyclic = dir + "/passes_cyclic.xml";
  const std::string broken = dir + "/passes_broken.xml";
  std::ofstream(cyclic) << R"(<TeamPlanTemplate Name="A"><Team><Id Name="T"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
  <SubPlan Name="A"/>
  <SubPlan Name="Elsewhere"/>
</TeamPlanTemplate>)";
  std::ofstream(broken) << R"(<TeamPlanTemplate Name="B"><Team><Id Name="T"/></Team>
  <Role Name="R" Priority="high"/>
</TeamPlanTemplate>)";
  auto loaded = load_plans({cyclic, broken});
  std::vector<std::string> out;
  for (const auto& d : loaded.errors) {
    out.push_back(d.str());
  }
  EXPECT_THAT(out, ElementsAre(cyclic + ":3:3: error: sub-plan cycle: 'A' -> 'A'; a plan cannot "
                                        "contain itself",
                               broken + ":2:28: error: attribute 'Priority' of <Role> must be a "
                                        "number from 0 to 1; found 'high'"));
}

TEST(PlanErrors, ABrokenFileDoesNotMakeReferencesIntoItLookUnknown) {
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "/refs_good.xml";
  const std::string broken = dir + "/refs_broken.xml";
  std::ofstream(good) << R"(<TeamPlanTemplate Name="A"><Team><Id Name="T"/></Team>
  <Precondition><Key Name="x" Type="Input"/></Precondition>
  <SubPlan Name="B"/>
</TeamPlanTemplate>)";
  std::ofstream(broken) << R"(<TeamPlanTemplate Name="B"><Team><Id Name="T"/></Team>
  <Role Name="R" Priority="high"/>
</TeamPlanTemplate>)";
  auto loaded = load_plans({good, broken});
  ASSERT_FALSE(loaded.ok());
  ASSERT_EQ(loaded.errors.size(), 1u) << loaded.errors.back().str();
  EXPECT_EQ(loaded.errors[0].where.str(), broken + ":2:28");
}

}  // namespace
}  // namespace rapteam::top
