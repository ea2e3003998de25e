#include <algorithm>

#include <rapteam/rescue/fire_state.hpp>
#include <rapteam/rescue_team/city_camera.hpp>
#include <rapteam/rescue_team/headquarters.hpp>
#include <rapteam/rescue_team/names.hpp>
#include <rapteam/semantics/priority.hpp>

namespace rapteam::rescue_team {

Belief intel_belief(rescue::BuildingId building, int trapped, double value) {
  const std::string key = building_key(building);
  Belief b(std::string(kIntelClass), key);
  b.set(std::string(field::location), key)
      .set("trapped", static_cast<std::int64_t>(trapped))
      .set("value", value);
  return b;
}

Belief chief_priority_belief(rescue::BuildingId building, double priority) {
  const std::string key = building_key(building);
  Belief b(std::string(proxy::kPriorityClass), key);
  b.set(std::string(field::location), key)
      .set(std::string(proxy::kPriorityField), priority)
      .set("source", std::string("chief"));
  return b;
}

std::optional<double> belief_number(const Belief& b, std::string_view field) {
  const Value* v = b.get(field);
  if (v == nullptr) {
    return std::nullopt;
  }
  if (const double* d = std::get_if<double>(v)) {
    return *d;
  }
  if (const std::int64_t* i = std::get_if<std::int64_t>(v)) {
    return static_cast<double>(*i);
  }
  return std::nullopt;
}

BuildingIntel chief_intel(const proxy::Proxy& chief, rescue::BuildingId building) {
  BuildingIntel intel;
  const std::string key = building_key(building);
  if (const auto* r = chief.belief(kIntelClass, key)) {
    intel.known = true;
    intel.trapped = static_cast<int>(belief_number(r->belief, "trapped").value_or(0.0));
    intel.value = belief_number(r->belief, "value").value_or(0.0);
  }
  if (const auto* r = chief.belief(kFireSeverityClass, key)) {
    if (const auto f = belief_number(r->belief, "fieryness")) {
      intel.fieryness = static_cast<int>(*f);
    }
  }
  // The crowd's Priority beliefs say whether the fire was in its consensus region; the chief's
  // own do not count as the crowd's.
  if (const auto* r = chief.belief(proxy::kPriorityClass, key);
      r != nullptr && r->belief.get("in_consensus") != nullptr) {
    intel.crowd_priority = belief_number(r->belief, proxy::kPriorityField);
  }
  return intel;
}

double derived_priority(const BuildingIntel& intel, const PriorityRule& rule, double unknown) {
  double p = unknown;
  if (intel.known) {
    if (intel.trapped > 0) {
      p = rule.occupied_base +
          rule.occupied_span *
              std::min(1.0, static_cast<double>(intel.trapped) / std::max(1, rule.occupied_full));
    } else {
      p = rule.empty_base +
          rule.empty_span * std::min(1.0, intel.value / std::max(1.0, rule.value_full_m2));
    }
  }
  if (intel.fieryness && *intel.fieryness >= 1 && *intel.fieryness <= 3) {
    p += rule.severity_step * *intel.fieryness;
  }
  if (intel.crowd_priority) {
    p = std::max(p, *intel.crowd_priority);
  }
  return std::clamp(p, 0.0, 1.0);
}

Headquarters::Headquarters(const rescue::Simulation& sim, int delay_steps)
    : sim_(sim),
      delay_steps_(std::max(0, delay_steps)),
      burning_reported_(sim.city().buildings().size(), 0) {}

void Headquarters::report(int step, rescue::BuildingId building) {
  const auto& b = sim_.city().building(building);
  const auto it = trapped_.find(building);
  const int trapped = it == trapped_.end() ? 0 : it->second;
  reports_.push_back(Report{step + delay_steps_,
                            intel_belief(building, trapped, b.floor_area_m2() * b.importance)});
}

void Headquarters::collect(int step) {
  // Trapped civilians per building, as callers report them: a report whenever the number of
  // the living and not yet rescued changes (and at the start).
  std::map<rescue::BuildingId, int> now;
  for (const auto& c : sim_.civilians()) {
    if (c.alive() && !c.rescued) {
      ++now[c.building];
    } else {
      now.try_emplace(c.building, 0);
    }
  }
  for (const auto& [building, count] : now) {
    const auto it = trapped_.find(building);
    if (it == trapped_.end() ? count > 0 : it->second != count) {
      trapped_[building] = count;
      report(step, building);
    }
  }
  // A building reported burning: its value from the register (once).
  for (const auto building : sim_.buildings_on_fire()) {
    auto& done = burning_reported_[static_cast<std::size_t>(building)];
    if (done == 0) {
      done = 1;
      report(step, building);
    }
  }
}

std::vector<Belief> Headquarters::due(int step) {
  std::vector<Belief> out;
  while (next_ < reports_.size() && reports_[next_].due_step <= step) {
    out.push_back(std::move(reports_[next_++].belief));
  }
  return out;
}

void AlarmLine::hear(const rescue::Simulation& sim) {
  if (delay_steps_ < 0) {
    return;
  }
  const int due = sim.steps_done() + delay_steps_;
  for (const auto& e : sim.events()) {
    if (e.kind == rescue::EventKind::Ignited ||
        (e.kind == rescue::EventKind::FireStateChanged && rescue::is_on_fire(e.to) &&
         !rescue::is_on_fire(e.from))) {
      pending_.push_back(Pending{due, Call{e.building, false}});
    } else if (e.kind == rescue::EventKind::FireStateChanged && rescue::is_on_fire(e.from) &&
               !rescue::is_on_fire(e.to)) {
      pending_.push_back(Pending{due, Call{e.building, true}});
    }
  }
}

std::vector<AlarmLine::Call> AlarmLine::due(const rescue::Simulation& sim) {
  std::vector<Call> calls;
  while (next_ < pending_.size() && pending_[next_].due_step <= sim.steps_done()) {
    const Call& c = pending_[next_++].call;
    if (rescue::is_on_fire(sim.fire_state(c.building)) != c.out) {
      calls.push_back(c);
    }
  }
  return calls;
}

}  // namespace rapteam::rescue_team
