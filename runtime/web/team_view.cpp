#include <nlohmann/json.hpp>

#include <rapteam/web/team_view.hpp>

namespace rapteam::web {

std::string team_view_json(const proxy::Proxy& proxy, double now_s, const MessageLog* messages,
                           std::size_t max_beliefs, std::size_t max_ended) {
  nlohmann::json j;
  j["type"] = "team";
  j["proxy"] = proxy.id();
  j["time"] = now_s;
  auto plans = nlohmann::json::array();
  std::vector<const state::PlanInstance*> ended;
  auto describe = [](const state::PlanInstance& p) {
    nlohmann::json plan;
    plan["id"] = p.id;
    plan["template"] = p.plan != nullptr ? p.plan->name : std::string();
    plan["state"] = p.ended ? std::string(to_string(*p.ended)) : std::string("active");
    plan["members"] = p.members;
    plan["parent"] = p.parent;
    auto roles = nlohmann::json::array();
    for (std::size_t i = 0; i < p.roles.size(); ++i) {
      roles.push_back({{"label", p.label(i)},
                       {"status", std::string(state::to_string(p.roles[i].status))},
                       {"holder", p.roles[i].holder},
                       {"progress", p.roles[i].progress}});
    }
    plan["roles"] = std::move(roles);
    return plan;
  };
  for (const auto& [id, p] : proxy.plans()) {
    if (p.active()) {
      plans.push_back(describe(p));
    } else {
      ended.push_back(&p);
    }
  }
  const std::size_t skip = ended.size() > max_ended ? ended.size() - max_ended : 0;
  for (std::size_t i = skip; i < ended.size(); ++i) {
    plans.push_back(describe(*ended[i]));
  }
  j["plans"] = std::move(plans);
  auto tasks = nlohmann::json::array();
  for (const auto& t : proxy.tasks()) {
    tasks.push_back({{"role", t.role.str()},
                     {"level", t.level},
                     {"stage", std::string(proxy::to_string(t.stage))},
                     {"round", t.round},
                     {"asked", t.asked}});
  }
  j["tasks"] = std::move(tasks);
  const auto& c = proxy.counters();
  j["counters"] = {{"plans_instantiated", c.plans_instantiated},
                   {"roles_accepted", c.roles_accepted},
                   {"allocation_roles_taken", c.allocation_roles_taken},
                   {"allocations_performed", c.allocations_performed},
                   {"escalations", c.escalations},
                   {"offers_to_rap", c.offers_to_rap},
                   {"rap_timeouts", c.rap_timeouts}};
  auto beliefs = nlohmann::json::array();
  proxy.for_each_belief([&](const state::BeliefRecord& r) {
    if (beliefs.size() >= max_beliefs) {
      return;
    }
    nlohmann::json fields = nlohmann::json::object();
    for (const auto& f : r.belief.fields()) {
      fields[f.name] = to_text(f.value);
    }
    beliefs.push_back({{"class", r.belief.cls()}, {"id", r.belief.id()}, {"fields", fields}});
  });
  j["beliefs"] = std::move(beliefs);
  j["messages"] = messages != nullptr ? nlohmann::json(messages->lines) : nlohmann::json::array();
  return j.dump();
}

}  // namespace rapteam::web
