#include <algorithm>

#include <rapteam/rescue_team/chief.hpp>
#include <rapteam/rescue_team/names.hpp>

namespace rapteam::rescue_team {

std::optional<rescue::BuildingId> building_of_plan(std::string_view plan_id) {
  constexpr std::string_view marker = "location=";
  const auto at = plan_id.find(marker);
  if (at == std::string_view::npos) {
    return std::nullopt;
  }
  std::string_view rest = plan_id.substr(at + marker.size());
  rest = rest.substr(0, rest.find_first_of(",]"));
  return parse_building_key(rest);
}

SimulatedChief::SimulatedChief(std::string id, ChiefProfile profile, std::uint64_t seed,
                               RoleJournal& journal, PriorityRule rule)
    : id_(std::move(id)),
      profile_(std::move(profile)),
      rng_(seed),
      journal_(journal),
      rule_(rule) {}

void SimulatedChief::offer(OfferId offer, const RoleInfo& role) {
  context_->answer(offer, role.kind == RoleKind::Allocation);
}

double SimulatedChief::priority_of(rescue::BuildingId building) const {
  return knowledge_ ? derived_priority(knowledge_(building), rule_) : 0.5;
}

// The task's p_r as he knows it now; posted on his proxy as a Priority belief about the plan's
// binding when it changed, so that his proxy weighs the role by it too.
double SimulatedChief::task_priority(const RoleInfo& role) {
  const auto building = bound_building(role.binding);
  if (!building || role.name != capability::fight_fire || !knowledge_) {
    return role.priority;
  }
  const double p = priority_of(*building);
  const auto it = posted_.find(*building);
  if (it == posted_.end() || it->second != p) {
    posted_[*building] = p;
    context_->observe(chief_priority_belief(*building, p));
  }
  return p;
}

void SimulatedChief::assigned(const RoleInfo& role) {
  if (role.kind != RoleKind::Allocation) {
    return;
  }
  ++received_;
  journal_.add(role.role, id_, "chief-task", role.level);
  // He wants to see the fire of a task he holds, whether or not he will act on it (a camera
  // over the city, if there is one). An allocation task's capability is the expert's; its name
  // is the role's. No draw: a team with a camera makes the same choices.
  if (watcher_ != nullptr && role.name == capability::fight_fire) {
    if (const auto building = bound_building(role.binding)) {
      watcher_->watch(role.role, *building);
    }
  }
  (void)task_priority(role);
  // Whether he will act on it at all is drawn once, when the task reaches him: a person who
  // overlooks a task in a long list does not come back to it.
  if (!rng_.bernoulli(profile_.response_probability)) {
    return;
  }
  schedule_act(role);
}

// A decision takes his response delay, longer the more he already has on his plate.
void SimulatedChief::schedule_act(const RoleInfo& role) {
  const double queue = static_cast<double>(pending_.size() + held_.size());
  const double overload =
      profile_.overload_queue > 0.0 ? 1.0 + queue / profile_.overload_queue : 1.0;
  const double delay = profile_.response_delay_s * rng_.uniform(0.5, 1.5) * overload;
  const RoleInfo task = role;
  pending_[role.role] = context_->executor().schedule_after(rapteam::seconds(delay), [this, task] {
    pending_.erase(task.role);
    act(task);
  });
}

void SimulatedChief::revoked(const RoleInfo& role, RevokeReason /*reason*/) {
  if (role.kind != RoleKind::Allocation) {
    return;
  }
  if (watcher_ != nullptr) {
    watcher_->unwatch(role.role);
  }
  held_.erase(role.role);
  if (auto it = pending_.find(role.role); it != pending_.end()) {
    context_->executor().cancel(it->second);
    pending_.erase(it);
  }
}

void SimulatedChief::teammate_free(const RapId& teammate, const std::vector<RoleRef>& roles) {
  // The most important of the tasks he holds that the free brigade could take, and among equals
  // the one it is most capable of (nearest); he decides after his delay, looking again then.
  const RoleInfo* best = nullptr;
  double best_p = -1.0;
  double best_c = -1.0;
  for (const auto& r : roles) {
    const auto it = held_.find(r);
    if (it == held_.end()) {
      continue;
    }
    const double p = task_priority(it->second);
    if (p < best_p) {
      continue;  // less important: how near the brigade is cannot make up for it
    }
    double c = 0.0;
    for (const auto& v : context_->teammates(r)) {
      if (v.id == teammate) {
        c = v.capability;
      }
    }
    if (p > best_p || (p == best_p && c > best_c)) {
      best = &it->second;
      best_p = p;
      best_c = c;
    }
  }
  if (best == nullptr) {
    return;
  }
  const RoleInfo task = *best;
  held_.erase(task.role);
  schedule_act(task);
}

void SimulatedChief::act(const RoleInfo& role) {
  const double p = task_priority(role);
  const auto views = context_->teammates(role.role);
  const auto choice = choose(p, views);
  if (!choice) {
    held_[role.role] = role;  // nobody to send: he holds it until a brigade is free
    return;
  }
  ++acted_;
  if (choice->reassign) {
    ++reassigned_;
  }
  journal_.add(role.role, id_, "chief-assigned", role.level, choice->rap);
  context_->assign(role.role, choice->rap);
}

std::optional<SimulatedChief::Choice> SimulatedChief::choose(
    double priority, const std::vector<TeammateView>& views) {
  std::vector<const TeammateView*> capable;
  for (const auto& v : views) {
    if (v.available && v.capability > 0.0) {
      capable.push_back(&v);
    }
  }
  if (capable.empty()) {
    return std::nullopt;
  }
  const auto busy = [](const TeammateView* v) { return v->load >= v->capacity; };
  if (!rng_.bernoulli(profile_.decision_quality)) {
    const auto* v = capable[static_cast<std::size_t>(
        rng_.uniform_int(0, static_cast<int>(capable.size()) - 1))];
    return Choice{v->id, busy(v)};
  }
  // `views` come most capable first (nearest, with water), so the first free one is the best.
  const auto free =
      std::find_if(capable.begin(), capable.end(), [&](const TeammateView* v) { return !busy(v); });
  if (free != capable.end()) {
    return Choice{(*free)->id, false};
  }
  if (!profile_.reassign) {
    return std::nullopt;
  }
  // Everyone is busy: the brigade on the least important fire, if this one matters more by the
  // margin (seed 003, 4.2: building 3 holds children, building 1 is largely empty).
  const TeammateView* pick = nullptr;
  double pick_p = 0.0;
  for (const auto* v : capable) {
    double held = v->roles.empty() ? 0.5 : 0.0;  // busy with something he has not heard of
    for (const auto& r : v->roles) {
      const auto b = building_of_plan(r.plan);
      held = std::max(held, b ? priority_of(*b) : 0.5);
    }
    if (priority > held * (1.0 + profile_.reassign_margin) && (pick == nullptr || held < pick_p)) {
      pick = v;
      pick_p = held;
    }
  }
  if (pick == nullptr) {
    return std::nullopt;
  }
  return Choice{pick->id, true};
}

}  // namespace rapteam::rescue_team
