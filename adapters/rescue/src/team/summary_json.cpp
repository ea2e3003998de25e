#include <nlohmann/json.hpp>

#include <rapteam/rescue_team/summary_json.hpp>

namespace rapteam::rescue_team {

std::string summary_to_json(const RunSummary& r, int indent) {
  nlohmann::json j = {
      {"scenario", r.scenario},
      {"seed", r.seed},
      {"steps", r.steps},
      {"brigades", r.brigades},
      {"robots", r.robots},
      {"paramedics", r.paramedics},
      {"max_asked", r.max_asked},
      {"chief", r.chief},
      {"destroyed_share", r.destroyed_share},
      {"robocup_score", r.robocup_score},
      {"civilians", r.civilians},
      {"civilians_alive", r.civilians_alive},
      {"civilians_rescued", r.civilians_rescued},
      {"plans_created", r.plans_created},
      {"roles_created", r.roles_created},
      {"roles_allocated", r.roles_allocated},
      {"chief_roles", r.chief_roles},
      {"chief_performed", r.chief_performed},
      {"chief_performed_share", r.chief_performed_share},
      {"escalations", r.escalations},
      {"allocation_passes", r.allocation_passes},
      {"messages", r.messages},
      {"messages_by_type", r.messages_by_type},
      {"messages_per_allocated_role", r.messages_per_allocated_role},
  };
  j["chief_reassigned"] = r.chief_reassigned;
  if (r.crowd) {
    nlohmann::json scores = nlohmann::json::array();
    for (const auto& c : r.crowd_scores) {
      scores.push_back({{"voter", c.voter},
                        {"low_pass", c.low_pass},
                        {"moving_average", c.moving_average},
                        {"images_voted", c.images_voted}});
    }
    j["crowd"] = {{"rounds", r.crowd_rounds}, {"decisions", r.crowd_decisions}, {"scores", scores}};
  }
  return j.dump(indent);
}

std::optional<RunSummary> summary_from_json(const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    return std::nullopt;
  }
  try {
    RunSummary r;
    r.scenario = j.value("scenario", std::string());
    r.seed = j.value("seed", std::uint64_t{0});
    r.steps = j.value("steps", 0);
    r.brigades = j.value("brigades", 0);
    r.robots = j.value("robots", 0);
    r.paramedics = j.value("paramedics", 0);
    r.max_asked = j.value("max_asked", std::string());
    r.chief = j.value("chief", std::string());
    r.destroyed_share = j.value("destroyed_share", 0.0);
    r.robocup_score = j.value("robocup_score", 0.0);
    r.civilians = j.value("civilians", 0);
    r.civilians_alive = j.value("civilians_alive", 0);
    r.civilians_rescued = j.value("civilians_rescued", 0);
    r.plans_created = j.value("plans_created", std::uint64_t{0});
    r.roles_created = j.value("roles_created", std::uint64_t{0});
    r.roles_allocated = j.value("roles_allocated", std::uint64_t{0});
    r.chief_roles = j.value("chief_roles", std::uint64_t{0});
    r.chief_performed = j.value("chief_performed", std::uint64_t{0});
    r.chief_performed_share = j.value("chief_performed_share", 0.0);
    r.escalations = j.value("escalations", std::uint64_t{0});
    r.allocation_passes = j.value("allocation_passes", std::uint64_t{0});
    r.messages = j.value("messages", std::uint64_t{0});
    if (j.contains("messages_by_type")) {
      r.messages_by_type = j.at("messages_by_type").get<std::map<std::string, std::uint64_t>>();
    }
    r.messages_per_allocated_role = j.value("messages_per_allocated_role", 0.0);
    r.chief_reassigned = j.value("chief_reassigned", std::uint64_t{0});
    if (j.contains("crowd") && j.at("crowd").is_object()) {
      const auto& c = j.at("crowd");
      r.crowd = true;
      r.crowd_rounds = c.value("rounds", std::uint64_t{0});
      r.crowd_decisions = c.value("decisions", std::uint64_t{0});
      if (c.contains("scores")) {
        for (const auto& s : c.at("scores")) {
          r.crowd_scores.push_back({s.value("voter", std::string()), s.value("low_pass", 0.0),
                                    s.value("moving_average", 0.0),
                                    s.value("images_voted", std::uint64_t{0})});
        }
      }
    }
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace rapteam::rescue_team
