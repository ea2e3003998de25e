// The Semantics' event entry points, the change loop and the queries the rules share. The rules
// themselves live with their component: coordination/plan_rules.cpp (Algorithm 1, STEAM),
// coordination/communication_rules.cpp (communicate?), allocation/allocation_rules.cpp
// (Algorithm 3), autonomy/autonomy_rules.cpp (Algorithm 2).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <rapteam/semantics/priority.hpp>
#include <rapteam/semantics/semantics.hpp>

namespace rapteam::proxy {

std::string_view to_string(AllocationTask::Stage s) {
  switch (s) {
    case AllocationTask::Stage::Deciding:
      return "deciding";
    case AllocationTask::Stage::AskingRap:
      return "asking-rap";
    case AllocationTask::Stage::Performing:
      return "performing";
    case AllocationTask::Stage::Waiting:
      return "waiting";
  }
  return "?";
}

Semantics::Semantics(ProxyState& state, const state::TeamContext& team,
                     const coordination::Params& params,
                     const allocation::CapabilityModel& capabilities, Effects& effects)
    : state_(state), team_(team), params_(params), capabilities_(capabilities), effects_(effects) {}

// --- events from the RAP ------------------------------------------------------------------------

void Semantics::on_observation(Belief belief) {
  on_injected(std::move(belief), state::Origin::Rap);
}

void Semantics::on_injected(Belief belief, state::Origin origin) {
  std::string cls = belief.cls();
  std::string id = belief.id();
  auto result = state_.beliefs.post(std::move(belief), origin, effects_.now());
  if (result.changed) {
    push(BeliefChanged{std::move(cls), std::move(id)});
  }
}

void Semantics::on_rap_capability(const std::string& capability, double value) {
  auto& known = state_.team.at(state_.me.index);
  auto it = std::find_if(known.capabilities.begin(), known.capabilities.end(),
                         [&](const auto& entry) { return entry.first == capability; });
  if (it == known.capabilities.end()) {
    known.capabilities.emplace_back(capability, value);
  } else if (it->second == value) {
    return;
  } else {
    it->second = value;
  }
  state_.team.refresh(state_.me.index);
  push(OwnStateChanged{});
}

void Semantics::on_rap_state(std::vector<Field> fields) {
  auto& known = state_.team.at(state_.me.index);
  std::sort(fields.begin(), fields.end(),
            [](const Field& a, const Field& b) { return a.name < b.name; });
  if (known.state == fields) {
    return;
  }
  known.state = std::move(fields);
  state_.team.refresh(state_.me.index);
  push(OwnStateChanged{});
}

// --- the change loop ----------------------------------------------------------------------------

void Semantics::settle() {
  if (settling_) {
    return;  // a rule's effect called back into the proxy; the running loop picks it up
  }
  settling_ = true;
  std::size_t handled = 0;
  while (!changes_.empty()) {
    if (++handled > params_.settle_bound) {
      ++state_.counters.settle_failures;
      log(LogLevel::Error,
          fmt::format("the plans did not settle: {} changes from one event (the bound is {}); "
                      "dropping the {} changes still queued. A plan set whose rules keep "
                      "triggering each other never settles; see docs/architecture.md",
                      handled - 1, params_.settle_bound, changes_.size()));
      changes_.clear();
      break;
    }
    Change change = std::move(changes_.front());
    changes_.pop_front();
    dispatch(change);
  }
  if (!rendezvous_due_.empty()) {
    tell_rendezvous();
  }
  flush_outbox();
  settling_ = false;
}

void Semantics::dispatch(const Change& change) {
  struct Visitor {
    Semantics& s;
    void operator()(const BeliefChanged& c) const {
      if (const auto* record = s.state_.beliefs.find(c.cls, c.id)) {
        s.coordinate_belief(*record, c.may_start);
      }
      if (c.cls == kPriorityClass) {
        s.recirculate_held_roles();  // a role's priority may have changed: answers may too
      }
    }
    void operator()(const PlanStarted& c) const {
      auto* plan = s.state_.plans.find(c.plan);
      if (plan == nullptr || !plan->active()) {
        return;
      }
      s.establish(*plan);
      s.start_roles(*plan);
      s.start_subplans(*plan);
      s.check_postconditions(*plan);
    }
    void operator()(const RoleOpened& c) const { s.allocate(c.role); }
    void operator()(const TaskReady& c) const {
      auto it = s.state_.tasks.find(c.role);
      if (it != s.state_.tasks.end() && it->second.stage == AllocationTask::Stage::Deciding) {
        s.pursue(it->second);
      }
    }
    void operator()(const RoleTaken& c) const {
      s.tell_rap(c.role);
      s.communicate_capability();
    }
    void operator()(const HolderKnown& c) const { s.start_together(c.role); }
    void operator()(const OwnStateChanged&) const {
      s.communicate_capability();
      s.recirculate_held_roles();  // its load, capability or state changed: answers may too
    }
  };
  std::visit(Visitor{*this}, change);
}

// --- queries ------------------------------------------------------------------------------------

std::pair<state::PlanInstance*, std::size_t> Semantics::find_role(const RoleRef& role) {
  state::PlanInstance* plan = state_.plans.find(role.plan);
  if (plan == nullptr) {
    return {nullptr, 0};
  }
  auto index = plan->role_index(role.label);
  if (!index || *index >= plan->roles.size()) {
    return {nullptr, 0};
  }
  return {plan, *index};
}

std::size_t Semantics::index_of(const RapId& rap) const {
  auto index = team_.roster().rap_index(rap);
  return index ? *index : team_.roster().raps().size();
}

const top::TeamSpec* Semantics::team_of(const state::PlanInstance& plan) const {
  return team_.roster().find_team(plan.plan->team);
}

top::MaxAsked Semantics::max_asked(const top::TeamSpec* team) const {
  if (params_.max_asked) {
    return *params_.max_asked;
  }
  return team != nullptr ? team->max_asked : top::MaxAsked{};
}

bool Semantics::is_allocation_role(const state::PlanInstance& plan, std::size_t role,
                                   std::uint32_t level) const {
  return level >= 2 || role >= plan.plan->roles.size();
}

std::string Semantics::capability_name(const state::PlanInstance& plan, std::size_t role,
                                       std::uint32_t level) const {
  if (is_allocation_role(plan, role, level)) {
    return std::string(state::kAllocationCapability);
  }
  return plan.plan->roles[role].capability;
}

double Semantics::capability_of(std::size_t rap, const state::PlanInstance& plan, std::size_t role,
                                std::uint32_t level) const {
  if (rap >= team_.roster().raps().size()) {
    return 0.0;
  }
  return capability_of(rap, state_.team.find(rap), plan, role, level);
}

double Semantics::capability_of(std::size_t rap, const state::KnownRap* known,
                                const state::PlanInstance& plan, std::size_t role,
                                std::uint32_t level) const {
  const auto& raps = team_.roster().raps();
  if (rap >= raps.size()) {
    return 0.0;
  }
  const bool available =
      rap == state_.me.index ? state_.me.available : (known == nullptr || known->available);
  if (!available) {
    return 0.0;
  }
  if (is_allocation_role(plan, role, level)) {
    return raps[rap].allocation_expert ? 1.0 : 0.0;
  }
  const double c = capabilities_.capability(
      {raps[rap], known, plan.plan->roles[role].capability, plan, state_.beliefs});
  return std::isfinite(c) ? std::clamp(c, 0.0, 1.0) : 0.0;
}

double Semantics::priority_of(const state::PlanInstance& plan, std::size_t role) const {
  if (role >= plan.plan->roles.size()) {
    return 1.0;  // a plan's time-limit question outranks its domain roles
  }
  // A "determine priority" coordination role (a fire chief, a crowd) may post a Priority belief
  // about the plan's binding; it overrides the priority written in the plan (priority.hpp).
  double priority = plan.plan->roles[role].priority;
  state_.beliefs.for_each_about(plan.binding, [&](const state::BeliefRecord& record) {
    if (record.belief.cls() != kPriorityClass) {
      return;
    }
    const Value* v = record.belief.get(kPriorityField);
    if (v == nullptr) {
      return;
    }
    if (const double* d = std::get_if<double>(v)) {
      priority = *d;
    } else if (const std::int64_t* i = std::get_if<std::int64_t>(v)) {
      priority = static_cast<double>(*i);
    }
  });
  return std::isfinite(priority) ? std::clamp(priority, 0.0, 1.0) : 0.0;
}

double Semantics::value_of(const RoleRef& role) const {
  const state::PlanInstance* plan = state_.plans.find(role.plan);
  if (plan == nullptr) {
    return 0.0;
  }
  auto index = plan->role_index(role.label);
  if (!index) {
    return 0.0;
  }
  return capability_of(state_.me.index, *plan, *index, 1) * priority_of(*plan, *index);
}

bool Semantics::holds(const top::Condition& condition, const Binding& binding, TimePoint since,
                      std::vector<Evidence>* evidence) const {
  for (const top::Key& key : condition.keys) {
    if (key.kind == top::Key::Kind::Input) {
      continue;  // the binding itself is what makes a belief "about" the plan
    }
    const state::BeliefRecord* witness = nullptr;
    state_.beliefs.for_each_about(binding, [&](const state::BeliefRecord& record) {
      if (witness != nullptr || record.updated < since) {
        return;
      }
      if (!condition.belief_class.empty() && record.belief.cls() != condition.belief_class) {
        return;
      }
      const Value* v = record.belief.get(key.name);
      if (v != nullptr && equals_literal(*v, key.value)) {
        witness = &record;
      }
    });
    if (witness == nullptr) {
      return false;
    }
    if (evidence != nullptr &&
        std::find_if(evidence->begin(), evidence->end(), [&](const Evidence& e) {
          return e.belief.cls() == witness->belief.cls() && e.belief.id() == witness->belief.id();
        }) == evidence->end()) {
      evidence->push_back(Evidence{witness->belief, witness->updated});
    }
  }
  return true;
}

RoleInfo Semantics::make_role_info(const state::PlanInstance& plan, std::size_t role, RoleKind kind,
                                   std::uint32_t level) const {
  RoleInfo info;
  info.kind = kind;
  info.role = RoleRef{plan.id, plan.label(role)};
  if (role < plan.plan->roles.size()) {
    info.name = plan.plan->roles[role].name;
    info.capability = kind == RoleKind::Domain ? plan.plan->roles[role].capability
                                               : std::string(state::kAllocationCapability);
  } else {
    info.name = std::string(state::kTimeLimitRole);
    info.capability = std::string(state::kAllocationCapability);
  }
  info.priority = priority_of(plan, role);
  info.plan_template = plan.plan->name;
  info.binding = plan.binding;
  info.level = level;
  return info;
}

std::optional<RoleInfo> Semantics::role_info(const RoleRef& role, RoleKind kind,
                                             std::uint32_t level) const {
  const state::PlanInstance* plan = state_.plans.find(role.plan);
  if (plan == nullptr) {
    return std::nullopt;
  }
  auto index = plan->role_index(role.label);
  if (!index) {
    return std::nullopt;
  }
  return make_role_info(*plan, *index, kind, level);
}

std::vector<TeammateView> Semantics::teammates(const RoleRef& role) const {
  std::vector<TeammateView> views;
  const state::PlanInstance* plan = state_.plans.find(role.plan);
  if (plan == nullptr) {
    return views;
  }
  auto index = plan->role_index(role.label);
  if (!index) {
    return views;
  }
  const auto& raps = team_.roster().raps();
  for (const auto& candidate : team_.capable(plan->plan->team, capability_name(*plan, *index, 1))) {
    const auto& spec = raps[candidate.rap];
    TeammateView view;
    view.id = spec.id;
    view.kind = std::string(top::to_string(spec.kind));
    view.capability = capability_of(candidate.rap, *plan, *index, 1);
    view.capacity = static_cast<std::uint32_t>(spec.capacity);
    if (candidate.rap == state_.me.index) {
      view.load = static_cast<std::uint32_t>(state_.me.roles.size());
      view.available = state_.me.available;
      view.roles.assign(state_.me.roles.begin(), state_.me.roles.end());
    } else {
      view.load = state_.team.estimated_load(candidate.rap);
      if (const auto* known = state_.team.find(candidate.rap)) {
        view.available = known->available;
        view.roles.assign(known->held.begin(), known->held.end());
      }
    }
    if (const auto* known = state_.team.find(candidate.rap)) {
      view.state = known->state;
    }
    views.push_back(std::move(view));
  }
  std::stable_sort(views.begin(), views.end(), [](const TeammateView& a, const TeammateView& b) {
    return a.capability > b.capability;
  });
  return views;
}

}  // namespace rapteam::proxy
