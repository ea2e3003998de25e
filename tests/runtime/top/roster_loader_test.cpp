// Loading rosters: every field, the shipped rescue roster, and each mistake at its FILE:LINE:COL.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/top/loader.hpp>

namespace rapteam::top {
namespace {

using ::testing::ElementsAre;

std::vector<std::string> errors_of(std::string_view xml) {
  auto loaded = load_roster_from_text(xml, "r.xml");
  EXPECT_EQ(loaded.value.has_value(), loaded.errors.empty());
  std::vector<std::string> out;
  for (const auto& d : loaded.errors) {
    out.push_back(d.str());
  }
  return out;
}

TEST(RosterLoader, ReadsEveryField) {
  auto loaded = load_roster_from_text(R"(<Roster>
  <Team Name="Response Team" MaxAsked="3" MaxMetaLevel="1" RecirculationDelay="2.5">
    <Communication CostOfMessage="2" CostOfMiscoordination="50" PUnknown="0.25"/>
  </Team>
  <Team Name="Medics" MaxAsked="infinite"/>
  <Rap Id="robot-1" Kind="robot" Adapter="rescue.robot" Capacity="2" AllocationExpert="False">
    <Member Team="Response Team"/>
    <Member Team="Medics"/>
    <Capability Name="FightFire" Value="0.7"/>
    <Capability Name="Carry" Value="1"/>
    <Autonomy Policy="ask-then-decide" Timeout="12" MinCapability="0.3" SwapMargin="0.1"
              Perform="ask"/>
    <Parameter Name="host" Value="127.0.0.1"/>
    <Parameter Name="empty" Value=""/>
  </Rap>
  <Rap Id="chief" Kind="person" AllocationExpert="true">
    <Member Team="Response Team"/>
  </Rap>
</Roster>)",
                                      "r.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().str();
  const Roster& roster = *loaded.value;
  ASSERT_EQ(roster.teams().size(), 2u);
  const TeamSpec& team = roster.teams()[0];
  EXPECT_EQ(team.name, "Response Team");
  EXPECT_EQ(team.max_asked.kind, MaxAsked::Kind::Count);
  EXPECT_EQ(team.max_asked.value, 3.0);
  EXPECT_EQ(team.max_meta_level, 1u);
  EXPECT_EQ(team.recirculation_delay, std::chrono::milliseconds(2500));
  EXPECT_EQ(team.communication.cost_of_message, 2.0);
  EXPECT_EQ(team.communication.cost_of_miscoordination, 50.0);
  EXPECT_EQ(team.communication.p_unknown, 0.25);
  EXPECT_EQ(team.where.str(), "r.xml:2:3");
  EXPECT_EQ(roster.find_team("Medics")->max_asked.kind, MaxAsked::Kind::Infinite);

  const RapSpec* robot = roster.find_rap("robot-1");
  ASSERT_NE(robot, nullptr);
  EXPECT_EQ(robot->kind, RapKind::Robot);
  EXPECT_EQ(robot->adapter, "rescue.robot");
  EXPECT_EQ(robot->capacity, 2u);
  EXPECT_FALSE(robot->allocation_expert);
  EXPECT_EQ(robot->teams, (std::vector<std::string>{"Response Team", "Medics"}));
  EXPECT_EQ(robot->capability("FightFire"), 0.7);
  EXPECT_EQ(robot->capability("Carry"), 1.0);
  EXPECT_EQ(robot->capability("Fly"), 0.0);
  EXPECT_EQ(robot->autonomy.mode, AutonomyPolicy::Mode::AskThenDecide);
  EXPECT_EQ(robot->autonomy.timeout, std::chrono::seconds(12));
  EXPECT_EQ(robot->autonomy.min_capability, 0.3);
  EXPECT_EQ(robot->autonomy.swap_margin, 0.1);
  EXPECT_EQ(robot->autonomy.perform, AutonomyPolicy::Mode::Ask);
  EXPECT_EQ(robot->autonomy.where.str(), "r.xml:11:5");
  EXPECT_EQ(robot->parameters.at("host"), "127.0.0.1");
  EXPECT_EQ(robot->parameters.at("empty"), "");
  EXPECT_EQ(robot->where.str(), "r.xml:6:3");

  const RapSpec* chief = roster.find_rap("chief");
  ASSERT_NE(chief, nullptr);
  EXPECT_EQ(chief->kind, RapKind::Person);
  EXPECT_TRUE(chief->allocation_expert);
  EXPECT_EQ(chief->capacity, 1u);
  EXPECT_EQ(chief->adapter, "");
  EXPECT_EQ(roster.members("Response Team").size(), 2u);
  EXPECT_EQ(roster.members("Medics").size(), 1u);
}

TEST(RosterLoader, DefaultsAreThoseOfTheModel) {
  auto loaded = load_roster_from_text(R"(<Roster><Team Name="T"/>
  <Rap Id="a" Kind="agent"><Member Team="T"/></Rap></Roster>)");
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().str();
  const TeamSpec& team = loaded.value->teams()[0];
  EXPECT_EQ(team.max_asked.kind, MaxAsked::Kind::Percent);
  EXPECT_EQ(team.max_asked.value, 100.0);
  EXPECT_EQ(team.max_meta_level, 2u);
  EXPECT_EQ(team.recirculation_delay, std::chrono::seconds(1));
  EXPECT_EQ(team.communication.cost_of_miscoordination, 20.0);
  const RapSpec& rap = loaded.value->raps()[0];
  EXPECT_EQ(rap.capacity, 1u);
  EXPECT_EQ(rap.autonomy.mode, AutonomyPolicy::Mode::Autonomous);
  EXPECT_EQ(rap.autonomy.timeout, std::chrono::seconds(30));
  EXPECT_FALSE(rap.allocation_expert);
}

TEST(RosterLoader, ShipsARescueRoster) {
  const std::string file = std::string(RAPTEAM_SOURCE_DIR) + "/plans/rescue/roster.xml";
  auto loaded = load_roster(file);
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().str();
  const Roster& roster = *loaded.value;
  ASSERT_NE(roster.find_team("Response Team"), nullptr);
  int brigades = 0;
  int experts = 0;
  for (const auto& rap : roster.raps()) {
    if (rap.kind == RapKind::Agent && rap.capability("FightFire") > 0) {
      ++brigades;
    }
    if (rap.allocation_expert) {
      ++experts;
      EXPECT_EQ(rap.kind, RapKind::Person);
      EXPECT_EQ(rap.id, "fire-chief");
    }
  }
  EXPECT_EQ(brigades, 3);
  EXPECT_EQ(experts, 1);
  EXPECT_EQ(roster.members("Response Team").size(), 9u);
}

TEST(RosterErrors, DuplicateNamesPointAtTheSecond) {
  EXPECT_THAT(errors_of(R"(<Roster>
  <Team Name="T"/>
  <Team Name="T"/>
  <Rap Id="a" Kind="agent"><Member Team="T"/></Rap>
  <Rap Id="a" Kind="robot"><Member Team="T"/></Rap>
</Roster>)"),
              ElementsAre("r.xml:3:3: error: duplicate team 'T'; first defined at r.xml:2:3",
                          "r.xml:5:3: error: duplicate RAP id 'a'; first defined at r.xml:4:3"));
}

TEST(RosterErrors, MembersOfUnknownTeams) {
  EXPECT_THAT(errors_of(R"(<Roster>
  <Team Name="Response Team"/>
  <Rap Id="a" Kind="agent"><Member Team="Respons Team"/></Rap>
  <Rap Id="b" Kind="agent"><Member Team="Medics"/></Rap>
  <Rap Id="c" Kind="agent"/>
  <Rap Id="d" Kind="agent"><Member Team="Response Team"/><Member Team="Response Team"/></Rap>
</Roster>)"),
              ElementsAre("r.xml:3:42: error: RAP 'a' is a member of unknown team 'Respons "
                          "Team'; did you mean 'Response Team'?",
                          "r.xml:4:42: error: RAP 'b' is a member of unknown team 'Medics'; the "
                          "roster defines Response Team",
                          "r.xml:5:3: error: RAP 'c' belongs to no team; add <Member "
                          "Team=\"...\"/>",
                          "r.xml:6:72: error: RAP 'd' is a member of team 'Response Team' "
                          "twice"));
}

TEST(RosterErrors, RepeatedCapabilitiesParametersAndAutonomy) {
  EXPECT_THAT(errors_of(R"(<Roster><Team Name="T"/>
  <Rap Id="a" Kind="agent">
    <Member Team="T"/>
    <Capability Name="FightFire" Value="0.5"/>
    <Capability Name="FightFire" Value="0.9"/>
    <Parameter Name="p" Value="1"/>
    <Parameter Name="p" Value="2"/>
    <Autonomy Policy="ask"/>
    <Autonomy Policy="autonomous"/>
  </Rap>
</Roster>)"),
              ElementsAre("r.xml:5:5: error: RAP 'a' lists capability 'FightFire' twice (first "
                          "at r.xml:4:5)",
                          "r.xml:7:5: error: RAP 'a' sets parameter 'p' twice (first at "
                          "r.xml:6:5)",
                          "r.xml:9:5: error: RAP 'a' has a second <Autonomy> (the first is at "
                          "r.xml:8:5)"));
}

TEST(RosterErrors, ValuesOutOfRangeOrOfTheWrongKind) {
  EXPECT_THAT(
      errors_of(R"(<Roster>
  <Team Name="T"/>
  <Rap Id="a" Kind="robt" Capacity="-1" AllocationExpert="yes"><Member Team="T"/>
    <Capability Name="FightFire" Value="1.2"/>
    <Autonomy Policy="sometimes"/>
  </Rap>
</Roster>)"),
      ElementsAre("r.xml:3:21: error: attribute 'Kind' of <Rap> must be one of robot, agent, "
                  "person; found 'robt'; did you mean 'robot'?",
                  "r.xml:3:37: error: attribute 'Capacity' of <Rap> must be a whole number from 0 "
                  "to 1000000; found '-1'",
                  "r.xml:3:59: error: attribute 'AllocationExpert' of <Rap> must be one of true, "
                  "false, True, False, TRUE, FALSE, 1, 0; found 'yes'",
                  "r.xml:4:41: error: attribute 'Value' of <Capability> must be a number from 0 "
                  "to 1; found '1.2'",
                  "r.xml:5:23: error: attribute 'Policy' of <Autonomy> must be one of "
                  "autonomous, ask, ask-then-decide; found 'sometimes'"));
}

TEST(RosterErrors, MaxAskedIsACountAPercentageOrInfinite) {
  // Checked by the loader, which (unlike the schema) can say what it expects. A team with a
  // mistake still counts as defined, so its members are not reported as well.
  EXPECT_THAT(errors_of(R"(<Roster>
  <Team Name="T" MaxAsked="lots"/>
  <Team Name="U" MaxAsked="150%"/>
  <Rap Id="a" Kind="agent"><Member Team="U"/></Rap>
</Roster>)"),
              ElementsAre("r.xml:2:28: error: attribute 'MaxAsked' of <Team> must be a count of "
                          "RAPs (\"3\"), a percentage of the capable RAPs from 0% to 100% "
                          "(\"50%\") or \"infinite\"; found 'lots'",
                          "r.xml:3:28: error: attribute 'MaxAsked' of <Team> must be a count of "
                          "RAPs (\"3\"), a percentage of the capable RAPs from 0% to 100% "
                          "(\"50%\") or \"infinite\"; found '150%'"));
}

TEST(RosterErrors, AskThenDecideNeedsATimeout) {
  EXPECT_THAT(errors_of(R"(<Roster><Team Name="T"/>
  <Rap Id="a" Kind="person"><Member Team="T"/><Autonomy Policy="ask-then-decide" Timeout="0"/></Rap>
</Roster>)"),
              ElementsAre("r.xml:2:91: error: ask-then-decide needs a Timeout greater than 0 (the "
                          "time the RAP has to answer before its proxy decides)"));
}

TEST(RosterErrors, ARosterNeedsATeamAndAMember) {
  EXPECT_THAT(errors_of("<Roster/>"),
              ElementsAre("r.xml:1:1: error: the roster has no <Team Name=\"...\"/>; plans are "
                          "written for a team, and every RAP belongs to one",
                          "r.xml:1:1: error: the roster has no <Rap>: a team needs members"));
}

TEST(RosterErrors, MalformedRosters) {
  EXPECT_THAT(errors_of("<Roster><Team Name=\"T\"><Rap Id=\"a\" Kind=\"agent\"/></Team></Roster>"),
              ElementsAre("r.xml:1:24: error: unknown element 'Rap' in <Team>; expected "
                          "Communication"));
  EXPECT_THAT(errors_of("<Roster><Rap Id=\"a\" Kind=\"agent\"><Member Team=\"T\"/></Rap>"),
              ElementsAre("r.xml:1:58: error: unexpected end of file: <Roster> from line 1, "
                          "column 1 is not closed"));
  EXPECT_THAT(errors_of("<TeamPlanTemplate Name=\"A\"/>"),
              ElementsAre("r.xml:1:1: error: unknown root element 'TeamPlanTemplate'; expected "
                          "Roster"));
}

TEST(RosterLoader, ReadsEndpointsBrokerAndCredentials) {
  auto loaded = load_roster_from_text(R"(<Roster>
  <Team Name="T"/>
  <Broker Host="10.0.0.5" Port="8883" Prefix="rapteam/response" CaFile="keys/ca.crt"/>
  <Rap Id="a" Kind="agent"><Member Team="T"/>
    <Endpoint Host="10.0.0.1" Port="7001"/>
    <Credentials File="keys/a.mqtt"/>
  </Rap>
  <Rap Id="b" Kind="agent"><Member Team="T"/><Endpoint Port="7002"/></Rap>
  <Rap Id="c" Kind="agent"><Member Team="T"/></Rap>
</Roster>)",
                                      "r.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().str();
  const Roster& roster = *loaded.value;
  ASSERT_TRUE(roster.broker());
  EXPECT_EQ(roster.broker()->host, "10.0.0.5");
  EXPECT_EQ(roster.broker()->port, 8883);
  EXPECT_EQ(roster.broker()->prefix, "rapteam/response");
  EXPECT_EQ(roster.broker()->ca_file, "keys/ca.crt");
  ASSERT_TRUE(roster.find_rap("a")->endpoint);
  EXPECT_EQ(roster.find_rap("a")->endpoint->host, "10.0.0.1");
  EXPECT_EQ(roster.find_rap("a")->endpoint->port, 7001);
  EXPECT_EQ(roster.find_rap("a")->credentials_file, "keys/a.mqtt");
  // Loopback is the default address.
  EXPECT_EQ(roster.find_rap("b")->endpoint->host, "127.0.0.1");
  EXPECT_FALSE(roster.find_rap("c")->endpoint);
  EXPECT_TRUE(roster.find_rap("c")->credentials_file.empty());
}

TEST(RosterLoader, AWebTokenFileIsTakenFromBesideTheRoster) {
  auto loaded = load_roster_from_text(R"(<Roster>
  <Team Name="T"/>
  <Rap Id="chief" Kind="person"><Member Team="T"/><Web TokenFile="keys/chief.token"/></Rap>
  <Rap Id="b" Kind="agent"><Member Team="T"/></Rap>
</Roster>)",
                                      "teams/r.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().str();
  EXPECT_EQ(loaded.value->find_rap("chief")->web_token_file, "teams/keys/chief.token");
  EXPECT_EQ(loaded.value->find_rap("chief")->web_where.str(), "teams/r.xml:3:51");
  EXPECT_TRUE(loaded.value->find_rap("b")->web_token_file.empty());
}

TEST(RosterErrors, ASecondWebElementOrOneWithoutTokenFileIsLocated) {
  EXPECT_THAT(errors_of(R"(<Roster>
  <Team Name="T"/>
  <Rap Id="a" Kind="person"><Member Team="T"/><Web TokenFile="a"/><Web TokenFile="b"/></Rap>
</Roster>)"),
              ElementsAre("r.xml:3:67: error: RAP 'a' has a second <Web> (the first is at "
                          "r.xml:3:47)"));
  const auto missing = errors_of(R"(<Roster>
  <Team Name="T"/>
  <Rap Id="a" Kind="person"><Member Team="T"/><Web/></Rap>
</Roster>)");
  ASSERT_FALSE(missing.empty());
  EXPECT_NE(missing.front().find("r.xml:3:"), std::string::npos) << missing.front();
  EXPECT_NE(missing.front().find("TokenFile"), std::string::npos) << missing.front();
}

TEST(RosterLoader, ABrokerWithoutSettingsIsLoopbackOnMqttsOwnPort) {
  auto loaded = load_roster_from_text(
      R"(<Roster><Team Name="T"/><Broker/><Rap Id="a" Kind="agent"><Member Team="T"/></Rap></Roster>)",
      "r.xml");
  ASSERT_TRUE(loaded.ok());
  EXPECT_EQ(loaded.value->broker()->host, "127.0.0.1");
  EXPECT_EQ(loaded.value->broker()->port, 1883);
  EXPECT_EQ(loaded.value->broker()->prefix, "rapteam");
  EXPECT_TRUE(loaded.value->broker()->ca_file.empty());
}

TEST(RosterErrors, BadEndpointsAndBrokerSettingsAreLocated) {
  EXPECT_THAT(
      errors_of(R"(<Roster>
  <Team Name="T"/>
  <Broker Port="0" Prefix="team/#"/>
  <Broker/>
  <Rap Id="a" Kind="agent"><Member Team="T"/><Endpoint Port="70000"/></Rap>
  <Rap Id="b" Kind="agent"><Member Team="T"/><Endpoint Port="7001"/><Endpoint Port="7002"/></Rap>
</Roster>)"),
      ElementsAre(
          "r.xml:3:17: error: attribute 'Port' of <Broker> must be a whole number from 1 "
          "to 65535; found '0'",
          "r.xml:3:28: error: attribute 'Prefix' of <Broker> must be MQTT topic levels "
          "without wildcards ('+', '#') or empty levels, such as \"rapteam/response\"; "
          "found 'team/#'",
          "r.xml:4:3: error: a second <Broker> (the first is at r.xml:3:3); a team talks "
          "through one broker",
          "r.xml:5:62: error: attribute 'Port' of <Endpoint> must be a whole number from "
          "1 to 65535; found '70000'",
          "r.xml:6:69: error: RAP 'b' has a second <Endpoint> (the first is at r.xml:6:46); "
          "its proxy listens on one"));
  EXPECT_THAT(errors_of(R"(<Roster>
  <Team Name="T"/>
  <Rap Id="b" Kind="agent"><Member Team="T"/><Endpoint Port="7001"/></Rap>
  <Rap Id="c" Kind="agent"><Member Team="T"/><Endpoint Host="127.0.0.1" Port="7001"/></Rap>
</Roster>)"),
              ElementsAre("r.xml:4:46: error: RAP 'c' listens on 127.0.0.1:7001, where RAP 'b' "
                          "listens too (at r.xml:3:46); give each proxy its own port"));
}

TEST(RosterLoader, ReadsARemoteRapWithItsKeyFileBesideTheRosterAndTheDefaultGrace) {
  auto loaded = load_roster_from_text(R"(<Roster>
  <Team Name="T"/>
  <Rap Id="a" Kind="agent"><Member Team="T"/>
    <RemoteRap Host="10.0.0.1" Port="7601" KeyFile="keys/a.key" Grace="2.5"/>
  </Rap>
  <Rap Id="b" Kind="agent"><Member Team="T"/><RemoteRap Port="0" KeyFile="/etc/b.key"/></Rap>
  <Rap Id="c" Kind="agent"><Member Team="T"/></Rap>
</Roster>)",
                                      "team/r.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().str();
  const Roster& roster = *loaded.value;
  const auto& a = roster.find_rap("a")->remote;
  ASSERT_TRUE(a);
  EXPECT_EQ(a->host, "10.0.0.1");
  EXPECT_EQ(a->port, 7601);
  EXPECT_EQ(a->key_file, "team/keys/a.key");
  EXPECT_EQ(a->grace, std::chrono::milliseconds(2500));
  const auto& b = roster.find_rap("b")->remote;
  ASSERT_TRUE(b);
  EXPECT_EQ(b->host, "127.0.0.1");
  EXPECT_EQ(b->port, 0);  // a port the system picks
  EXPECT_EQ(b->key_file, "/etc/b.key");
  EXPECT_EQ(b->grace, std::chrono::seconds(30));
  EXPECT_FALSE(roster.find_rap("c")->remote);
}

TEST(RosterErrors, ARemoteRapWithAnAdapterTwoRemoteRapsOrABadPortAreLocated) {
  EXPECT_THAT(
      errors_of(R"(<Roster>
  <Team Name="T"/>
  <Rap Id="a" Kind="agent"><Member Team="T"/><RemoteRap Port="70000" KeyFile="k"/></Rap>
  <Rap Id="c" Kind="agent" Adapter="x"><Member Team="T"/><RemoteRap Port="7" KeyFile="k"/></Rap>
  <Rap Id="b" Kind="agent"><Member Team="T"/><RemoteRap Port="1" KeyFile="k"/><RemoteRap Port="2" KeyFile="k"/></Rap>
</Roster>)"),
      ElementsAre("r.xml:3:63: error: attribute 'Port' of <RemoteRap> must be a whole number "
                  "from 0 to 65535; found '70000'",
                  "r.xml:4:58: error: RAP 'c' names Adapter=\"x\" and has a <RemoteRap>: a remote "
                  "RAP is served by the RAP protocol, not by an adapter in the proxy; remove one",
                  "r.xml:5:79: error: RAP 'b' has a second <RemoteRap> (the first is at "
                  "r.xml:5:46); a RAP connects to its proxy once"));
}

TEST(RosterLoader, ARemoteRapsWebSocketAndConnectionLimitsHaveLoopbackAndDocumentedDefaults) {
  auto loaded = load_roster_from_text(R"(<Roster>
  <Team Name="T"/>
  <Rap Id="a" Kind="agent"><Member Team="T"/>
    <RemoteRap Port="7601" KeyFile="k" WebSocketHost="0.0.0.0" WebSocketPort="7611"
               HelloDeadline="1.5" MaxAwaitingHello="2" SilentAfter="20"/>
  </Rap>
  <Rap Id="b" Kind="agent"><Member Team="T"/><RemoteRap Port="0" KeyFile="k"/></Rap>
  <Rap Id="c" Kind="agent"><Member Team="T"/><RemoteRap Port="0" KeyFile="k" WebSocketPort="0"/></Rap>
</Roster>)",
                                      "r.xml");
  ASSERT_TRUE(loaded.ok()) << loaded.errors.front().str();
  const auto& a = *loaded.value->find_rap("a")->remote;
  EXPECT_EQ(a.websocket_host, "0.0.0.0");
  EXPECT_EQ(a.websocket_port, std::optional<std::uint16_t>(7611));
  EXPECT_EQ(a.hello_deadline, std::chrono::milliseconds(1500));
  EXPECT_EQ(a.max_awaiting_hello, 2u);
  EXPECT_EQ(a.silent_after, std::chrono::seconds(20));
  const auto& b = *loaded.value->find_rap("b")->remote;
  EXPECT_FALSE(b.websocket_port);  // no WebSocket unless asked for
  EXPECT_EQ(b.websocket_host, "127.0.0.1");
  EXPECT_EQ(b.hello_deadline, std::chrono::seconds(5));
  EXPECT_EQ(b.max_awaiting_hello, 8u);
  EXPECT_EQ(b.silent_after, std::chrono::seconds(10));
  EXPECT_EQ(loaded.value->find_rap("c")->remote->websocket_port, std::optional<std::uint16_t>(0));
}

TEST(RosterErrors, ARemoteRapsHelloDeadlineAndCapMustBePositive) {
  EXPECT_THAT(
      errors_of(R"(<Roster>
  <Team Name="T"/>
  <Rap Id="a" Kind="agent"><Member Team="T"/><RemoteRap Port="0" KeyFile="k" HelloDeadline="0" MaxAwaitingHello="0" WebSocketPort="-1"/></Rap>
</Roster>)"),
      ElementsAre("r.xml:3:93: error: attribute 'HelloDeadline' of <RemoteRap> must be a number "
                  "greater than 0 and at most 1000000000; found '0'",
                  "r.xml:3:114: error: attribute 'MaxAwaitingHello' of <RemoteRap> must be a "
                  "whole number from 1 to 10000; found '0'",
                  "r.xml:3:132: error: attribute 'WebSocketPort' of <RemoteRap> must be a whole "
                  "number from 0 to 65535; found '-1'"));
}

}  // namespace
}  // namespace rapteam::top
