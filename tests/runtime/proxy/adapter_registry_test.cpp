// The adapter registry: names with manifests, located errors with did-you-mean for adapter names
// and parameters, and teams built through it (the harness too) that refuse an unknown name.
#include <memory>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/core/parameters.hpp>
#include <rapteam/proxy/adapter_registry.hpp>
#include <rapteam/testing/scripted_rap.hpp>
#include <rapteam/testing/team_harness.hpp>
#include <rapteam/top/loader.hpp>

namespace rapteam::proxy {
namespace {

using ::testing::HasSubstr;

AdapterManifest walker() {
  return {.name = "walker",
          .doc = "walks",
          .parameters = {{.name = "speed",
                          .type = ParameterType::Number,
                          .low = 0,
                          .low_open = true,
                          .high = 10,
                          .default_value = "1",
                          .doc = "m/s"},
                         {.name = "steps",
                          .type = ParameterType::Integer,
                          .low = 1,
                          .high = 100,
                          .default_value = "10"}}};
}

AdapterMaker scripted() {
  return [](const top::RapSpec&, const std::shared_ptr<const top::Roster>&) {
    return std::make_unique<testing::ScriptedRap>();
  };
}

std::shared_ptr<const top::Roster> roster(const std::string& rap) {
  const std::string xml = R"(<Roster>
  <Team Name="T"/>
  <Rap Id="r1" Kind="robot" Adapter=")" +
                          rap +
                          R"(</Rap>
</Roster>
)";
  return std::make_shared<const top::Roster>(top::load_roster_from_text(xml, "team.xml").get());
}

TEST(AdapterRegistry, RefusesADuplicateName) {
  AdapterRegistry registry;
  registry.add(walker(), scripted());
  EXPECT_THROW(registry.add(walker(), scripted()), std::invalid_argument);
  EXPECT_THROW(registry.add({.name = "", .doc = "", .parameters = {}}, scripted()),
               std::invalid_argument);
  EXPECT_EQ(registry.names(), std::vector<std::string>{"walker"});
}

TEST(AdapterRegistry, AMisspeltAdapterNameIsLocatedWithASuggestion) {
  AdapterRegistry registry;
  registry.add(walker(), scripted());
  const auto errors = registry.check(*roster(R"(walkre"><Member Team="T"/>)"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].str(),
            "team.xml:3:3: error: RAP 'r1' names adapter 'walkre', which this program does not "
            "register; did you mean 'walker'?");
}

TEST(AdapterRegistry, AMisspeltParameterIsLocatedAtItsParameterWithASuggestion) {
  AdapterRegistry registry;
  registry.add(walker(), scripted());
  const auto errors = registry.check(
      *roster("walker\"><Member Team=\"T\"/>\n    <Parameter Name=\"sped\" Value=\"2\"/>"));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].str(),
            "team.xml:4:5: error: RAP 'r1': unknown parameter 'sped'; did you mean 'speed'?");
}

TEST(AdapterRegistry, AValueOutOfItsRangeOrOfTheWrongTypeIsAnError) {
  AdapterRegistry registry;
  registry.add(walker(), scripted());
  const auto errors = registry.check(
      *roster("walker\"><Member Team=\"T\"/>\n    <Parameter Name=\"speed\" Value=\"0\"/>\n"
              "    <Parameter Name=\"steps\" Value=\"2.5\"/>"));
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].str(),
            "team.xml:4:5: error: RAP 'r1': parameter 'speed' must be a number greater than 0 "
            "and at most 10; found '0'");
  EXPECT_EQ(errors[1].str(),
            "team.xml:5:5: error: RAP 'r1': parameter 'steps' must be a whole number at least 1 "
            "and at most 100; found '2.5'");
}

TEST(AdapterRegistry, MakingAnUnknownAdapterIsALocatedErrorNeverAFallback) {
  AdapterRegistry registry;
  registry.add(walker(), scripted());
  auto r = roster(R"(runner"><Member Team="T"/>)");
  try {
    (void)registry.make(r->raps()[0], r);
    FAIL() << "no error";
  } catch (const LoadError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_THAT(e.diagnostics()[0].str(), HasSubstr("team.xml:3:3: error: RAP 'r1' names adapter "
                                                    "'runner'"));
    EXPECT_THAT(e.diagnostics()[0].str(), HasSubstr("it registers walker"));
  }
}

TEST(ParameterReader, ReadsThroughTheManifestAndRefusesWhatItDoesNotDeclare) {
  const AdapterManifest m = walker();
  const ParameterValues values = {{"speed", "2.5"}};
  const ParameterReader p(m, values, SourceLocation{}, "walker", "w1");
  EXPECT_EQ(p.number("speed", 1), 2.5);
  EXPECT_EQ(p.integer("steps", 10), 10);
  EXPECT_THROW((void)p.text("colour"), std::logic_error);
  const ParameterValues bad = {{"steps", "0"}};
  EXPECT_THROW(ParameterReader(m, bad, SourceLocation{}, "walker", "w1"), std::invalid_argument);
}

const char* kPlans = R"(<TeamPlans>
<TeamPlanTemplate Name="Walk">
  <Team><Id Name="T"/></Team>
  <Precondition><Key Name="location" Type="Input"/></Precondition>
  <Role Name="Walk" Label="Walker" Priority="0.5"/>
</TeamPlanTemplate>
</TeamPlans>)";

TEST(TeamHarnessAdapters, AnUnknownAdapterNameIsAnError) {
  const char* roster_xml = R"(<Roster>
  <Team Name="T"/>
  <Rap Id="r1" Kind="robot" Adapter="scriptd"><Member Team="T"/><Capability Name="Walk" Value="1"/></Rap>
</Roster>
)";
  try {
    (void)testing::TeamHarness::from_text(roster_xml, kPlans);
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_THAT(e.diagnostics().at(0).str(), HasSubstr("did you mean 'scripted'?"));
  }
}

TEST(TeamHarnessAdapters, ScriptedAndUnnamedRapsAreScripted) {
  const char* roster_xml = R"(<Roster>
  <Team Name="T"/>
  <Rap Id="r1" Kind="robot" Adapter="scripted"><Member Team="T"/><Capability Name="Walk" Value="1"/></Rap>
  <Rap Id="r2" Kind="robot"><Member Team="T"/><Capability Name="Walk" Value="1"/></Rap>
</Roster>
)";
  auto team = testing::TeamHarness::from_text(roster_xml, kPlans);
  EXPECT_NO_THROW((void)team.rap("r1"));
  EXPECT_NO_THROW((void)team.rap("r2"));
}

}  // namespace
}  // namespace rapteam::proxy
