#include <nlohmann/json.hpp>

#include <rapteam/rescue_team/run_record.hpp>
#include <rapteam/rescue_team/summary_json.hpp>

namespace rapteam::rescue_team {

using nlohmann::json;

RunRecord record_of(const TeamRun& run) {
  RunRecord r;
  r.summary = run.summary();
  r.replayable = run.file().team.chief.mode != ChiefMode::Terminal &&
                 run.file().team.chief.mode != ChiefMode::Web;
  r.scenario_xml = run.scenario_xml();
  r.plans_xml = run.plans_xml();
  r.roster_xml = run.roster_xml();
  r.steps = run.step_samples();
  r.units = run.unit_samples();
  for (const auto& u : run.simulation().units()) {
    r.unit_names.push_back(u.name);
  }
  r.fires = run.fire_changes();
  r.role_events = run.journal().events();
  return r;
}

std::string record_to_json(const RunRecord& r) {
  json steps = json::array();
  for (const auto& s : r.steps) {
    const auto& c = s.score;
    steps.push_back({c.step, c.destroyed_share, c.building_score, c.health, c.civilians,
                     c.civilians_alive, c.civilians_rescued, c.buildings_on_fire, c.robocup_score,
                     s.messages, s.chief_roles, s.chief_performed});
  }
  json units = json::array();
  for (const auto& u : r.units) {
    units.push_back({u.step, u.unit, u.x, u.y, u.water, static_cast<int>(u.activity), u.broken});
  }
  json fires = json::array();
  for (const auto& f : r.fires) {
    fires.push_back({f.step, f.building, static_cast<int>(f.from), static_cast<int>(f.to)});
  }
  json events = json::array();
  for (const auto& e : r.role_events) {
    events.push_back({e.step, e.time_s, e.role, e.rap, e.event, e.level, e.detail});
  }
  return json{{"summary", json::parse(summary_to_json(r.summary))},
              {"replayable", r.replayable},
              {"scenario_xml", r.scenario_xml},
              {"plans_xml", r.plans_xml},
              {"roster_xml", r.roster_xml},
              {"steps", steps},
              {"units", units},
              {"unit_names", r.unit_names},
              {"fires", fires},
              {"role_events", events}}
      .dump();
}

std::optional<RunRecord> record_from_json(const std::string& text) {
  try {
    const json j = json::parse(text);
    RunRecord r;
    auto summary = summary_from_json(j.at("summary").dump());
    if (!summary) {
      return std::nullopt;
    }
    r.summary = std::move(*summary);
    r.replayable = j.at("replayable").get<bool>();
    r.scenario_xml = j.at("scenario_xml").get<std::string>();
    r.plans_xml = j.at("plans_xml").get<std::string>();
    r.roster_xml = j.at("roster_xml").get<std::string>();
    for (const auto& s : j.at("steps")) {
      StepSample x;
      x.score.step = s.at(0).get<int>();
      x.score.destroyed_share = s.at(1).get<double>();
      x.score.building_score = s.at(2).get<double>();
      x.score.health = s.at(3).get<double>();
      x.score.civilians = s.at(4).get<int>();
      x.score.civilians_alive = s.at(5).get<int>();
      x.score.civilians_rescued = s.at(6).get<int>();
      x.score.buildings_on_fire = s.at(7).get<int>();
      x.score.robocup_score = s.at(8).get<double>();
      x.messages = s.at(9).get<std::uint64_t>();
      x.chief_roles = s.at(10).get<std::uint64_t>();
      x.chief_performed = s.at(11).get<std::uint64_t>();
      r.steps.push_back(x);
    }
    for (const auto& u : j.at("units")) {
      r.units.push_back(UnitSample{u.at(0).get<int>(), u.at(1).get<rescue::UnitId>(),
                                   u.at(2).get<double>(), u.at(3).get<double>(), u.at(4).get<int>(),
                                   static_cast<rescue::Activity>(u.at(5).get<int>()),
                                   u.at(6).get<bool>()});
    }
    r.unit_names = j.at("unit_names").get<std::vector<std::string>>();
    for (const auto& f : j.at("fires")) {
      r.fires.push_back(FireChange{f.at(0).get<int>(), f.at(1).get<rescue::BuildingId>(),
                                   static_cast<rescue::FireState>(f.at(2).get<int>()),
                                   static_cast<rescue::FireState>(f.at(3).get<int>())});
    }
    for (const auto& e : j.at("role_events")) {
      r.role_events.push_back(RoleEvent{e.at(0).get<int>(), e.at(1).get<double>(),
                                        e.at(2).get<std::string>(), e.at(3).get<std::string>(),
                                        e.at(4).get<std::string>(), e.at(5).get<std::uint32_t>(),
                                        e.at(6).get<std::string>()});
    }
    for (const auto& u : r.units) {
      if (u.unit < 0 || static_cast<std::size_t>(u.unit) >= r.unit_names.size()) {
        return std::nullopt;
      }
    }
    return r;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

}  // namespace rapteam::rescue_team
