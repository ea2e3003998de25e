// Writing a small team, its plans and a plan-test file into a fresh folder, for the plan-test
// loader, checker and runner tests: each test states its own steps beside its assertions.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace rapteam::testing::files {

/// Three brigades, an allocation expert (the chief, who performs his tasks himself unless told
/// otherwise), a person and an observer who senses but cannot fight fires.
inline std::string roster(const std::string& chief_perform = "ask") {
  return R"(<Roster>
  <Team Name="Response Team" MaxAsked="100%" RecirculationDelay="1"/>
  <Rap Id="brigade-1" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="0.9"/>
  </Rap>
  <Rap Id="brigade-2" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="0.6"/>
  </Rap>
  <Rap Id="brigade-3" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="0.3"/>
  </Rap>
  <Rap Id="alice" Kind="person" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/><Capability Name="Watch" Value="1"/>
    <Autonomy Policy="ask" Timeout="30"/>
  </Rap>
  <Rap Id="chief" Kind="person" Adapter="scripted" AllocationExpert="true">
    <Member Team="Response Team"/><Autonomy Policy="autonomous" Perform=")" +
         chief_perform + R"("/>
  </Rap>
  <Rap Id="observer" Kind="agent" Adapter="scripted"><Member Team="Response Team"/></Rap>
</Roster>
)";
}

/// Fight Fire (one role), Watch (a time limit of 30 s), Choose (an XOR of two roles), Rescue (two
/// inputs).
inline std::string plans() {
  return R"(<TeamPlans>
  <TeamPlanTemplate Name="Fight Fire">
    <Team><Id Name="Response Team"/></Team>
    <Precondition><Key Name="location" Type="Input"/><Key Name="extinguished" Value="False"/></Precondition>
    <Postcondition Type="achieved"><Key Name="extinguished" Value="True"/></Postcondition>
    <Role Name="FightFire" Label="Primary"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="Watch">
    <Team><Id Name="Response Team"/></Team>
    <Precondition><Key Name="area" Type="Input"/><Key Name="suspicious" Value="True"/></Precondition>
    <Role Name="Watch" Label="Watcher"/>
    <TimeLimit Seconds="30" Otherwise="irrelevant"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="Choose">
    <Team><Id Name="Response Team"/></Team>
    <Precondition><Key Name="site" Type="Input"/><Key Name="burning" Value="True"/></Precondition>
    <Role Name="FightFire" Label="Hose"/>
    <Role Name="FightFire" Label="Foam"/>
    <Constraint Type="XOR" Roles="Hose Foam"/>
  </TeamPlanTemplate>
  <TeamPlanTemplate Name="Rescue">
    <Team><Id Name="Response Team"/></Team>
    <Precondition><Key Name="building" Type="Input"/><Key Name="floor" Type="Input"/><Key Name="trapped" Value="True"/></Precondition>
    <Role Name="FightFire" Label="Rescuer"/>
  </TeamPlanTemplate>
</TeamPlans>
)";
}

/// A folder of its own with team.xml, plans.xml and NAME.tests.xml holding `tests` (the <Test>
/// elements); returns the path of the tests file. The tests file's line 4 is the first of `tests`.
inline std::string write(const std::string& name, const std::string& tests,
                         const std::string& roster_xml = roster()) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("plan_tests_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "team.xml") << roster_xml;
  std::ofstream(dir / "plans.xml") << plans();
  const auto file = dir / (name + ".tests.xml");
  std::ofstream(file) << "<PlanTests>\n"
                      << "  <Roster File=\"team.xml\"/>\n"
                      << "  <Plans File=\"plans.xml\"/>\n"
                      << tests << "\n</PlanTests>\n";
  return file.string();
}

/// One <Test Name="t"> of `body`; its first step is on line 5.
inline std::string one_test(const std::string& body) {
  return "  <Test Name=\"t\">\n" + body + "\n  </Test>";
}

/// A fire sensed by the observer (two lines).
inline std::string fire(const std::string& at, const std::string& extinguished = "false") {
  return "    <Sense Rap=\"observer\" Class=\"Fire\" Id=\"" + at +
         "\"><Field Name=\"location\" "
         "Value=\"" +
         at + "\"/>\n      <Field Name=\"extinguished\" Value=\"" + extinguished + "\"/></Sense>\n";
}

}  // namespace rapteam::testing::files
