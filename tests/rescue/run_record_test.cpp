// A run's record (what the store keeps) as the simulator of `rapteam run --processes` hands it
// over: JSON that reads back to the same record, stored in the same tables as the run itself.
#include <filesystem>

#include <gtest/gtest.h>

#include <rapteam/rescue_team/run_record.hpp>
#include <rapteam/rescue_team/run_store.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>
#include <rapteam/rescue_team/summary_json.hpp>
#include <rapteam/rescue_team/team_setup.hpp>
#include <rapteam/top/loader.hpp>

namespace {

namespace rt = rapteam::rescue_team;

rt::RunRecord short_run_record() {
  rt::ScenarioFile file{rapteam::rescue::default_scenario(), {}};
  file.scenario.steps = 8;
  rt::TeamRun run(file);
  run.run_to_end();
  return rt::record_of(run);
}

TEST(RunRecord, JsonReadsBackToTheSameRecord) {
  const rt::RunRecord r = short_run_record();
  ASSERT_EQ(r.steps.size(), 9u);
  ASSERT_FALSE(r.role_events.empty());
  const auto back = rt::record_from_json(rt::record_to_json(r));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(rt::summary_to_json(back->summary), rt::summary_to_json(r.summary));
  EXPECT_EQ(back->scenario_xml, r.scenario_xml);
  EXPECT_EQ(back->roster_xml, r.roster_xml);
  EXPECT_EQ(back->plans_xml, r.plans_xml);
  EXPECT_EQ(back->unit_names, r.unit_names);
  ASSERT_EQ(back->steps.size(), r.steps.size());
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    EXPECT_EQ(back->steps[i].score.step, r.steps[i].score.step);
    EXPECT_EQ(back->steps[i].score.destroyed_share, r.steps[i].score.destroyed_share);
    EXPECT_EQ(back->steps[i].messages, r.steps[i].messages);
  }
  ASSERT_EQ(back->units.size(), r.units.size());
  EXPECT_EQ(back->units.back().activity, r.units.back().activity);
  EXPECT_EQ(back->units.back().x, r.units.back().x);
  ASSERT_EQ(back->fires.size(), r.fires.size());
  ASSERT_EQ(back->role_events.size(), r.role_events.size());
  EXPECT_EQ(back->role_events.back().role, r.role_events.back().role);
  EXPECT_EQ(back->role_events.back().detail, r.role_events.back().detail);
}

TEST(RunRecord, JsonThatIsNoRecordIsRefused) {
  EXPECT_FALSE(rt::record_from_json("").has_value());
  EXPECT_FALSE(rt::record_from_json("[1, 2]").has_value());
  EXPECT_FALSE(rt::record_from_json(R"({"summary": {}})").has_value());
  // A unit sample naming a unit the record has no name for.
  auto text = rt::record_to_json(short_run_record());
  const auto names = text.find("\"unit_names\":[");
  ASSERT_NE(names, std::string::npos);
  text.replace(names, std::string("\"unit_names\":[").size(), "\"unit_names\":[],\"x\":[");
  EXPECT_FALSE(rt::record_from_json(text).has_value());
}

TEST(RunRecord, IsStoredInTheSameTablesAsTheRunItCameFrom) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("rapteam-record-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const rt::RunRecord r = short_run_record();
  {
    rt::RunStore store(dir / "runs.db");
    const auto id = store.save_run(r, "a record", "2026-01-01T00:00:00Z");
    const auto stored = store.run(id);
    ASSERT_TRUE(stored.has_value());
    EXPECT_EQ(stored->summary.steps, 8);
    EXPECT_EQ(stored->summary.messages, r.summary.messages);
    EXPECT_EQ(stored->roster_xml, r.roster_xml);
    EXPECT_EQ(store.steps(id).size(), 9u);
    EXPECT_EQ(store.role_event_count(id), static_cast<std::int64_t>(r.role_events.size()));
  }
  std::filesystem::remove_all(dir);
}

TEST(TeamRoster, EndpointsCredentialsRemoteRapsAndTheBrokerAreWrittenAndReadBack) {
  const rt::TeamParameters params;
  const auto base = rt::make_roster(rapteam::rescue::default_scenario().team, params);
  auto raps = base.raps();
  raps[0].endpoint = rapteam::top::EndpointSpec{"127.0.0.1", 7001, {}};
  raps[0].credentials_file = "keys/a.mqtt";
  rapteam::top::RemoteRapSpec remote;
  remote.port = 7601;
  remote.key_file = "keys/a.key";
  remote.grace = std::chrono::seconds(90);
  raps[0].remote = remote;
  raps[0].adapter.clear();
  raps[0].parameters.clear();
  rapteam::top::BrokerSpec broker;
  broker.port = 18830;
  const std::string xml =
      rt::roster_to_xml(rapteam::top::Roster(base.teams(), std::move(raps), broker));
  const auto loaded = rapteam::top::load_roster_from_text(xml, "generated");
  ASSERT_TRUE(loaded.ok()) << (loaded.errors.empty() ? "" : loaded.errors.front().str());
  const auto& rap = loaded.value->raps().front();
  ASSERT_TRUE(rap.endpoint.has_value());
  EXPECT_EQ(rap.endpoint->port, 7001);
  EXPECT_EQ(rap.credentials_file, "keys/a.mqtt");
  ASSERT_TRUE(rap.remote.has_value());
  EXPECT_EQ(rap.remote->port, 7601);
  EXPECT_EQ(rap.remote->key_file, "keys/a.key");
  EXPECT_EQ(rap.remote->grace, std::chrono::seconds(90));
  ASSERT_TRUE(loaded.value->broker().has_value());
  EXPECT_EQ(loaded.value->broker()->port, 18830);
  // A generated roster has none of them: what an in-process run stores is unchanged.
  EXPECT_EQ(rt::roster_to_xml(base).find("RemoteRap"), std::string::npos);
}

}  // namespace
