#include <chrono>
#include <memory>
#include <unordered_map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/proxy/simulated_team.hpp>
#include <rapteam/testing/allocation_workload.hpp>

namespace rapteam::testing {

// Built in code rather than XML: ten thousand RAPs are a roster nobody types.
std::shared_ptr<const top::PlanLibrary> allocation_plans() {
  top::PlanTemplate plan;
  plan.name = "FightFire";
  plan.team = "Brigades";
  top::Condition pre;
  pre.keys.push_back(top::Key{"location", top::Key::Kind::Input, {}, {}});
  pre.keys.push_back(top::Key{"extinguished", top::Key::Kind::Equals, "False", {}});
  plan.preconditions.push_back(pre);
  plan.input_keys = {"location"};
  top::Postcondition post;
  post.condition.keys.push_back(top::Key{"extinguished", top::Key::Kind::Equals, "True", {}});
  plan.postconditions.push_back(post);
  plan.roles.push_back(top::RoleSpec{"FightFire", "FightFire", "FightFire", 0.5, {}});
  return std::make_shared<const top::PlanLibrary>(std::vector<top::PlanTemplate>{plan});
}

std::shared_ptr<const top::Roster> allocation_roster(const AllocationWorkload& w) {
  top::TeamSpec team;
  team.name = "Brigades";
  team.max_asked = w.max_asked;
  std::vector<top::RapSpec> raps;
  raps.reserve(w.proxies + 1);
  for (std::size_t i = 0; i < w.proxies; ++i) {
    top::RapSpec rap;
    rap.id = fmt::format("brigade-{}", i);
    rap.capabilities.emplace("FightFire", 1.0);
    rap.capacity = w.capacity;
    rap.teams = {"Brigades"};
    raps.push_back(std::move(rap));
  }
  if (w.observer) {
    top::RapSpec observer;
    observer.id = "observer";
    observer.capacity = 0;
    observer.teams = {"Brigades"};
    raps.push_back(std::move(observer));
  }
  return std::make_shared<const top::Roster>(std::vector<top::TeamSpec>{team}, std::move(raps));
}

std::pair<RapId, Belief> allocation_fire(const AllocationWorkload& w, std::size_t j) {
  const std::string location = fmt::format("fire-{}", j);
  RapId sensor = w.observer ? "observer" : fmt::format("brigade-{}", j % w.proxies);
  return {std::move(sensor),
          Belief("Fire", location).set("location", location).set("extinguished", false)};
}

std::string AllocationResult::json() const {
  nlohmann::json by_type = nlohmann::json::object();
  for (std::size_t t = 0; t < kMessageTypeCount; ++t) {
    if (messages_by_type[t] > 0) {
      by_type[std::string(to_string(static_cast<MessageType>(t)))] = messages_by_type[t];
    }
  }
  return nlohmann::json{{"proxies", proxies},     {"roles", roles},
                        {"allocated", allocated}, {"duplicates", duplicates},
                        {"seconds", seconds},     {"simulated_seconds", simulated_seconds},
                        {"messages", messages},   {"messages_by_type", by_type}}
      .dump();
}

std::size_t estimated_peak_bytes(const AllocationWorkload& w) {
  return (w.proxies + 1) * (std::size_t{4} << 10) + w.roles * (std::size_t{8} << 10) +
         (std::size_t{32} << 20);
}

AllocationResult run_allocation_workload(const AllocationWorkload& w,
                                         const std::function<void(std::size_t)>& progress) {
  proxy::SimulatedTeamOptions options;
  options.seed = w.seed;
  proxy::SimulatedTeam team(allocation_plans(), allocation_roster(w), nullptr, options);
  team.start();

  const auto started = std::chrono::steady_clock::now();
  for (std::size_t j = 0; j < w.roles; ++j) {
    auto [sensor, fire] = allocation_fire(w, j);
    team.sense(sensor, std::move(fire));
  }
  // Run in slices of simulated time, so that progress can be reported and a run that cannot
  // finish (too little capacity) stops at the horizon.
  auto allocated_so_far = [&] {
    std::size_t n = 0;
    for (const auto& p : team.proxies()) {
      n += p->roles_held().size();
    }
    return n;
  };
  const Duration slice = std::chrono::milliseconds(100);
  while (!team.executor().idle() && team.executor().now().time_since_epoch() < w.horizon) {
    team.run_for(slice);
    if (progress) {
      progress(allocated_so_far());
    }
  }
  const auto finished = std::chrono::steady_clock::now();

  AllocationResult result;
  result.proxies = w.proxies;
  result.roles = w.roles;
  std::unordered_map<std::string, std::size_t> holders;
  for (const auto& p : team.proxies()) {
    for (const RoleRef& role : p->roles_held()) {
      ++holders[role.plan];
    }
  }
  for (const auto& [plan, count] : holders) {
    if (count == 1) {
      ++result.allocated;
    } else {
      ++result.duplicates;
    }
  }
  result.seconds = std::chrono::duration<double>(finished - started).count();
  result.simulated_seconds = to_seconds(team.executor().now());
  const auto& counters = team.transport().counters();
  result.messages = counters.total_sent();
  result.messages_by_type = counters.sent;
  return result;
}

}  // namespace rapteam::testing
