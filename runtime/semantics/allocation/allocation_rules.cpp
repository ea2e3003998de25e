// Role allocation (seed 003, Algorithm 3, section 4.2): role-allocation roles that travel from
// proxy to proxy until a RAP takes the role, escalate one meta-level up to an allocation expert
// when maxAsked RAPs said no, and come back when a RAP gives its role up.
#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include <rapteam/semantics/semantics.hpp>

#include "../stable_hash.hpp"

namespace rapteam::proxy {

namespace {

using Status = state::RoleState::Status;
using Stage = AllocationTask::Stage;

bool contains(const std::vector<RapId>& ids, const RapId& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

using detail::stable_hash;

}  // namespace

// Algorithm 3, lines 1-4: nobody is assigned to the role, so this proxy creates its
// role-allocation role r', assigns itself to it, and allocates r'.
void Semantics::allocate(const RoleRef& role) {
  auto [plan, index] = find_role(role);
  if (plan == nullptr || !plan->active() || plan->roles[index].status != Status::Open) {
    return;
  }
  if (state_.tasks.contains(role)) {
    return;  // already allocating it here
  }
  AllocationTask task;
  task.role = role;
  task.level = 1;
  state_.tasks.emplace(role, std::move(task));
  push(TaskReady{role});
}

// Algorithm 3, lines 5-7: this proxy holds the role-allocation role; it first considers its own
// RAP through adjustable autonomy, and adds itself to asked(r).
void Semantics::pursue(AllocationTask& task) {
  auto [plan, index] = find_role(task.role);
  if (plan == nullptr || !plan->active() || plan->roles[index].status != Status::Open) {
    drop_task(task.role, RevokeReason::Filled);
    return;
  }
  if (contains(task.asked, my_id())) {
    // Its RAP already said no in this round (it gave the role up, or this is a retry).
    conclude(task.role, false);
    return;
  }
  const Decision decision = offer_to_rap(task, *plan, index);
  task.asked.push_back(my_id());
  if (decision == Decision::Asked) {
    task.stage = Stage::AskingRap;
    return;
  }
  conclude(task.role, decision == Decision::Accepted);
}

// Algorithm 3, lines 8-15: the RAP took the role (it executes it), or the role-allocation role
// moves on: to select(capable \ asked) while fewer than maxAsked capable RAPs were asked,
// otherwise one meta-level up.
void Semantics::conclude(const RoleRef& role, bool accepted) {
  auto it = state_.tasks.find(role);
  if (it == state_.tasks.end()) {
    return;
  }
  AllocationTask& task = it->second;
  auto [plan, index] = find_role(role);
  if (plan == nullptr || !plan->active() || plan->roles[index].status != Status::Open) {
    drop_task(role, RevokeReason::Filled);
    return;
  }
  task.stage = Stage::Deciding;
  task.offer = 0;
  if (accepted) {
    if (task.level == 1) {
      // Line 9: the RAP executes role r; the role-allocation role is done. The proxy that passed
      // it here hears who took it, whatever it does (it counts the pass until then).
      const RapId passed_by = task.passed_by;
      state_.tasks.erase(it);
      take_role(*plan, index, passed_by);
    } else {
      // Line 9 one level up: this proxy's RAP, an allocation expert, took the role-allocation
      // role and performs it.
      ++state_.counters.allocation_roles_taken;
      task.stage = Stage::Performing;
      perform_allocation(task);
    }
    return;
  }
  if (may_pass_on(task, *plan, index)) {
    pass_on(task);
  } else {
    escalate(task);
  }
}

bool Semantics::may_pass_on(const AllocationTask& task, const state::PlanInstance& plan,
                            std::size_t role) const {
  // |asked(r) ∩ capable(r)|: proxies whose RAP could never do the role (an observer that only
  // sensed the fire) are in asked(r), but do not use up maxAsked.
  std::size_t asked_capable = 0;
  for (const RapId& rap : task.asked) {
    const std::size_t index = index_of(rap);
    if (index < team_.roster().raps().size() &&
        (is_allocation_role(plan, role, task.level)
             ? team_.roster().raps()[index].allocation_expert
             : team_.roster().raps()[index].capability(capability_name(plan, role, task.level)) >
                   0)) {
      ++asked_capable;
    }
  }
  const std::size_t capable = capable_count(plan, role, task.level);
  if (is_allocation_role(plan, role, task.level)) {
    // Meta-levels ask every allocation expert once: maxAsked is about the domain role; applied
    // to experts at 0% it would escalate without end (docs/role-allocation.md).
    return asked_capable < capable;
  }
  top::MaxAsked limit = max_asked(team_of(plan));
  if (task.round > 0 && limit.kind != top::MaxAsked::Kind::Infinite) {
    // A later round: nobody at the top meta-level took the role in the last one, so this round
    // offers it to every capable RAP once before going back up (docs/role-allocation.md).
    limit = top::MaxAsked::percent(100.0);
  }
  switch (limit.kind) {
    case top::MaxAsked::Kind::Infinite:
      return true;
    case top::MaxAsked::Kind::Count:
      return static_cast<double>(asked_capable) < limit.value;
    case top::MaxAsked::Kind::Percent:
      // Rounded up: 50% of 3 capable RAPs asks 2; 100% asks every one once.
      return static_cast<double>(asked_capable) <
             std::ceil(limit.value / 100.0 * static_cast<double>(capable) - 1e-9);
  }
  return false;
}

std::size_t Semantics::capable_count(const state::PlanInstance& plan, std::size_t role,
                                     std::uint32_t level) const {
  return team_.capable(plan.plan->team, capability_name(plan, role, level)).size();
}

// Algorithm 3, line 12: assign select(capable(r) \ asked(r)) to r'. Responsibility passes to that
// RAP's proxy with the asked set, so the role never comes back to a proxy that already said no.
void Semantics::pass_on(AllocationTask& task) {
  auto [plan, index] = find_role(task.role);
  const auto choice = select(*plan, index, task.level, task.asked);
  if (!choice) {
    const bool circulate = task.level == 1 && !is_allocation_role(*plan, index, 1) &&
                           max_asked(team_of(*plan)).kind == top::MaxAsked::Kind::Infinite &&
                           capable_count(*plan, index, 1) > 0;
    if (circulate) {
      // maxAsked = infinite: every capable RAP was asked; they pass the role among themselves
      // again, round after round, and never give it up.
      wait_and_retry(task);
    } else {
      escalate(task);
    }
    return;
  }
  const RapId& target = team_.roster().raps()[*choice].id;
  // The plan's rendezvous teammate, not yet told of the plan (establish): this pass tells it,
  // with the plan's members, and it joins as a plan-established would have made it join.
  std::erase(rendezvous_due_, std::pair<std::string, std::size_t>(plan->id, *choice));
  msg::AllocationPass pass{plan->descriptor(), task.role.label, task.level, task.asked, task.round};
  state_.team.note_pass(task.role, *choice, effects_.now());
  const RoleRef role = task.role;
  state_.tasks.erase(role);
  log(LogLevel::Debug, fmt::format("passes {} (level {}) to {}", role.str(), pass.level, target));
  send(Message{{}, target, std::move(pass)});
}

// Algorithm 3, lines 13-15: this proxy fails at the role-allocation role, de-assigns itself and
// allocates that role in turn, one meta-level up, so that it reaches an allocation expert.
void Semantics::escalate(AllocationTask& task) {
  auto [plan, index] = find_role(task.role);
  const top::TeamSpec* team = team_of(*plan);
  const std::size_t max_level = team != nullptr ? team->max_meta_level : 2;
  if (task.level + 1 > max_level) {
    wait_and_retry(task);
    return;
  }
  ++state_.counters.escalations;
  log(LogLevel::Info, fmt::format("escalates {} to level {}", task.role.str(), task.level + 1));
  task.level += 1;
  task.asked.clear();
  task.round = 0;
  task.stage = Stage::Deciding;
  push(TaskReady{task.role});
}

// Nobody is left to ask (maxAsked = infinite after a full round, or no expert takes it at the
// highest meta-level): the proxy keeps the role-allocation role. Under maxAsked = infinite the
// capable RAPs pass it among themselves "without ever giving up" (section 5.1): a new round
// after the recirculation delay. Under a finite maxAsked the round is over and every answer is
// in; asking the same RAPs again in the same circumstances would only repeat them, so the role
// is held until this proxy learns something that may change an answer (recirculate_held_roles),
// unless its own RAP was never asked this round (it had just given the role up).
void Semantics::wait_and_retry(AllocationTask& task) {
  auto [plan, index] = find_role(task.role);
  task.stage = Stage::Waiting;
  task.round_ended_at = effects_.now();
  // A dropped role goes back to the team after the delay whatever maxAsked is ("Dropping" in
  // docs/role-allocation.md): it must not wait for news that may never come.
  if (max_asked(team_of(*plan)).kind == top::MaxAsked::Kind::Infinite || task.own_rap_skipped ||
      task.dropped) {
    task.held = false;
    task.timer = effects_.schedule(recirculation_delay(*plan),
                                   Timer{Timer::Kind::RetryAllocation, task.role, 0});
    return;
  }
  task.held = true;
  state_.held_rounds.insert(task.role);
  log(LogLevel::Info,
      fmt::format("holds {}: nobody took it this round; it goes round again when something "
                  "changes",
                  task.role.str()));
}

void Semantics::recirculate_held_roles() {
  // In role order, as a walk over every task would meet them (held_rounds is a superset).
  for (auto it = state_.held_rounds.begin(); it != state_.held_rounds.end();) {
    const RoleRef& role = *it;
    auto found = state_.tasks.find(role);
    if (found == state_.tasks.end() || found->second.stage != Stage::Waiting ||
        !found->second.held) {
      it = state_.held_rounds.erase(it);
      continue;
    }
    AllocationTask& task = found->second;
    auto [plan, index] = find_role(role);
    if (plan == nullptr) {
      ++it;
      continue;
    }
    task.held = false;
    const TimePoint due = task.round_ended_at + recirculation_delay(*plan);
    const Duration wait = due > effects_.now() ? due - effects_.now() : Duration::zero();
    task.timer = effects_.schedule(wait, Timer{Timer::Kind::RetryAllocation, role, 0});
    it = state_.held_rounds.erase(it);
  }
}

Duration Semantics::recirculation_delay(const state::PlanInstance& plan) const {
  const top::TeamSpec* team = team_of(plan);
  return team != nullptr ? team->recirculation_delay : std::chrono::seconds(1);
}

// The expert's part (section 4.2: the chief "performs its role by reassigning fire brigade A",
// or will "hold" the role until a brigade becomes available; dropping it is our addition). A
// person decides through the adapter; an autonomous expert proxy assigns the most capable RAP
// with a free slot, or holds the role until one frees up.
void Semantics::perform_allocation(AllocationTask& task) {
  auto [plan, index] = find_role(task.role);
  if (plan == nullptr || !plan->active() || plan->roles[index].status != Status::Open) {
    drop_task(task.role, RevokeReason::Filled);
    return;
  }
  if (!task.assigned_to.empty()) {
    return;  // waiting for the assigned RAP's answer
  }
  const auto mode = state_.me.spec->autonomy.perform;
  if (mode == top::AutonomyPolicy::Mode::Autonomous || task.proxy_performs) {
    perform_allocation_autonomously(task);
    return;
  }
  if (!task.told_rap) {
    task.told_rap = true;
    effects_.tell_rap(make_role_info(*plan, index, RoleKind::Allocation, 1));
    if (mode == top::AutonomyPolicy::Mode::AskThenDecide) {
      task.timer = effects_.schedule(state_.me.spec->autonomy.timeout,
                                     Timer{Timer::Kind::PerformTimeout, task.role, 0});
    }
  }
}

// An autonomous expert (or an expert's proxy that took control back): anyone may be chosen,
// asked before or not, but only one with a free slot; with none free, the role is held.
void Semantics::perform_allocation_autonomously(AllocationTask& task) {
  auto [plan, index] = find_role(task.role);
  if (plan == nullptr || !plan->active() || plan->roles[index].status != Status::Open) {
    drop_task(task.role, RevokeReason::Filled);
    return;
  }
  task.proxy_performs = true;
  state_.proxy_performed.insert(task.role);
  if (!task.assigned_to.empty()) {
    return;
  }
  std::optional<std::size_t> best;
  double best_capability = 0.0;
  for (const auto& candidate : team_.capable(plan->plan->team, capability_name(*plan, index, 1))) {
    const RapId& id = team_.roster().raps()[candidate.rap].id;
    if (task.refused.contains(id)) {
      continue;
    }
    const std::size_t load = candidate.rap == state_.me.index
                                 ? state_.me.roles.size()
                                 : state_.team.estimated_load(candidate.rap);
    if (load >= team_.roster().raps()[candidate.rap].capacity) {
      continue;
    }
    const double c = capability_of(candidate.rap, *plan, index, 1);
    if (c > best_capability) {
      best = candidate.rap;
      best_capability = c;
    }
  }
  // Otherwise it is held until someone is free: retry_held_roles() runs it again whenever this
  // proxy learns that a teammate's load fell (a role released or done, a plan ended, a
  // capability report, its own RAP's role done or given up), so a held role costs nothing while
  // nothing changes.
  if (best) {
    task.holding = false;
    expert_assign(task, team_.roster().raps()[*best].id);
  } else if (!task.holding) {
    task.holding = true;
    log(LogLevel::Info, fmt::format("holds {}: no capable RAP is free", task.role.str()));
  }
}

// An expert gives the role to a RAP of its choosing, free or not: for that RAP it is a "new role"
// (Algorithm 2, line 10), not an offer.
void Semantics::expert_assign(AllocationTask& task, const RapId& rap) {
  auto [plan, index] = find_role(task.role);
  if (plan == nullptr || !plan->active()) {
    return;
  }
  const std::size_t rap_index = index_of(rap);
  if (rap_index >= team_.roster().raps().size()) {
    log(LogLevel::Warning,
        fmt::format("assignment of {} to unknown RAP '{}' ignored", task.role.str(), rap));
    return;
  }
  ++state_.counters.allocations_performed;
  if (task.timer != 0) {
    effects_.cancel(task.timer);
    task.timer = 0;
  }
  task.assigned_to = rap;
  log(LogLevel::Info, fmt::format("assigns {} to {}", task.role.str(), rap));
  if (rap == my_id()) {
    on_role_assigned(my_id(), msg::RoleAssigned{plan->descriptor(), task.role.label, my_id()});
    return;
  }
  state_.team.note_pass(task.role, rap_index, effects_.now());
  send(Message{{}, rap, msg::RoleAssigned{plan->descriptor(), task.role.label, my_id()}});
}

// Holding (section 4.2: the chief "will 'hold' the role until either a fire brigade becomes
// available or the plan becomes irrelevant"): news that a teammate's load fell is the only thing
// that can make a held role assignable, so that news, and nothing else, tries held roles again.
// A proxy that performs them (an autonomous expert, or one that took control back) assigns at
// once; an expert who performs them himself is told who has a free slot now, for which of his
// roles, and decides (RapAdapter::teammate_free).
void Semantics::retry_held_roles(const std::vector<std::pair<std::size_t, std::uint32_t>>& before) {
  recirculate_held_roles();  // the same news may change a peer's answer too
  std::vector<RoleRef> waiting;
  for (auto it = state_.proxy_performed.begin(); it != state_.proxy_performed.end();) {
    auto found = state_.tasks.find(*it);
    if (found == state_.tasks.end() || found->second.stage != Stage::Performing ||
        !found->second.proxy_performs) {
      it = state_.proxy_performed.erase(it);
      continue;
    }
    if (found->second.assigned_to.empty()) {
      waiting.push_back(*it);
    }
    ++it;
  }
  for (const RoleRef& role : waiting) {
    auto it = state_.tasks.find(role);
    if (it != state_.tasks.end()) {
      perform_allocation_autonomously(it->second);
    }
  }
  const auto& raps = team_.roster().raps();
  std::set<std::size_t> told;
  for (const auto& [rap, load_before] : before) {
    if (rap >= raps.size() || !told.insert(rap).second) {
      continue;
    }
    const std::uint32_t load = expected_load(rap);
    if (load >= load_before || load >= raps[rap].capacity) {
      continue;
    }
    std::vector<RoleRef> roles;
    for (auto& [role, task] : state_.tasks) {
      if (task.stage != Stage::Performing || !task.told_rap || task.proxy_performs ||
          !task.assigned_to.empty()) {
        continue;
      }
      if (task.plan == nullptr) {
        std::tie(task.plan, task.index) = find_role(role);
      }
      const state::PlanInstance* plan = task.plan;
      if (plan != nullptr && plan->active() && in_team(rap, *plan->plan) &&
          capability_of(rap, *plan, task.index, 1) > 0.0) {
        roles.push_back(role);
      }
    }
    if (!roles.empty()) {
      log(LogLevel::Debug, fmt::format("tells its RAP that {} is free for {} held role(s)",
                                       raps[rap].id, roles.size()));
      effects_.tell_teammate_free(raps[rap].id, std::move(roles));
    }
  }
}

std::uint32_t Semantics::expected_load(std::size_t rap) const {
  if (rap == state_.me.index) {
    return static_cast<std::uint32_t>(state_.me.roles.size());
  }
  return state_.team.estimated_load(rap);
}

bool Semantics::in_team(std::size_t rap, const top::PlanTemplate& plan) const {
  const auto& raps = team_.roster().raps();
  return rap < raps.size() && std::find(raps[rap].teams.begin(), raps[rap].teams.end(),
                                        plan.team) != raps[rap].teams.end();
}

// Dropping (ours: the seed's chief only assigns or holds): the expert gives the role back to the
// team. The domain role is still unfilled, so Algorithm 3 (lines 1-4) still needs a
// role-allocation role for it: this proxy kept it waiting for the team's RecirculationDelay, and
// now passes it on at the domain level as a new round, to the most able capable RAP
// (select, line 12) - even under maxAsked = 0%, which would otherwise escalate it straight back
// to the expert who just dropped it. From there it is allocated as any role is, and may reach an
// expert again by escalation; it ends only when it is filled or its plan ends.
void Semantics::return_to_team(AllocationTask& task) {
  auto [plan, index] = find_role(task.role);
  if (plan == nullptr || !plan->active() || plan->roles[index].status != Status::Open) {
    drop_task(task.role, RevokeReason::Filled);
    return;
  }
  log(LogLevel::Info,
      fmt::format("{} goes back to the team after its expert dropped it", task.role.str()));
  task.dropped = false;
  task.stage = Stage::Deciding;
  task.level = 1;
  task.asked.assign(1, my_id());  // the expert's own RAP: it just gave the role back
  ++task.round;
  state_.team.expire_passes(effects_.now(), params_.pass_memory);
  pass_on(task);
}

// A role whose RAP rejects it later, fails or leaves goes back to allocation, from this proxy,
// whose RAP is already counted as asked.
void Semantics::reallocate_on_failure(const RoleRef& role, const std::string& reason) {
  auto [plan, index] = find_role(role);
  if (plan == nullptr || !plan->active()) {
    return;
  }
  log(LogLevel::Info, fmt::format("{} goes back to allocation: {}", role.str(), reason));
  clear_holder(*plan, index);
  // Every member that may have heard who held it hears that it is open again: a member that
  // still believed in the old holder would let that earlier claim win over the next holder's.
  for (const RapId& member : plan->members) {
    if (member != my_id()) {
      send(Message{{}, member, msg::RoleReleased{plan->id, role.label, my_id(), reason}});
    }
  }
  AllocationTask task;
  task.role = role;
  task.level = 1;
  task.asked.push_back(my_id());
  task.own_rap_skipped = true;
  state_.tasks.insert_or_assign(role, std::move(task));
  push(TaskReady{role});
}

bool Semantics::resolve_conflict(state::PlanInstance& plan, std::size_t role, const RapId& claimant,
                                 TimePoint at) {
  auto& state = plan.roles[role];
  if (state.status != Status::Assigned || state.holder == claimant) {
    return true;
  }
  // Two RAPs took one role (two proxies instantiated the plan at once): the earlier claim keeps
  // it, the lower id on a tie; every proxy applies the same rule, so all agree.
  const bool wins = at < state.assigned_at || (at == state.assigned_at && claimant < state.holder);
  ++state_.counters.conflicts_resolved;
  log(LogLevel::Info,
      fmt::format("{} claimed by {} and {}: {} keeps it", plan.id + "/" + plan.label(role),
                  state.holder, claimant, wins ? claimant : state.holder));
  if (wins && state.holder == my_id()) {
    release_own_role(plan, role, RevokeReason::Reassigned);
  }
  return wins;
}

void Semantics::on_allocation_pass(const RapId& from, const msg::AllocationPass& pass) {
  if (auto how = state_.plans.ended(pass.plan.id)) {
    send(Message{{}, from, msg::PlanEnded{pass.plan.id, *how, {my_id(), from}, {}}});
    return;
  }
  // A pass stands in for the plan-established its sender did not send beside it (the plan's
  // rendezvous teammate, establish; or a teammate the plan was announced to, flush_outbox): a
  // receiver the plan's members list, or the rendezvous, joins as a member, as a
  // plan-established makes it join.
  const top::PlanTemplate* templ = team_.plans().find(pass.plan.template_name);
  const bool listed = std::find(pass.plan.members.begin(), pass.plan.members.end(), my_id()) !=
                      pass.plan.members.end();
  const bool member =
      listed || (templ != nullptr && rendezvous(*templ, pass.plan.id) == state_.me.index);
  state::PlanInstance* plan = join(pass.plan, from, member);
  if (plan == nullptr) {
    return;
  }
  if (member) {
    check_postconditions(*plan);  // as on a plan-established: it may know the plan is over
    if (!plan->active()) {
      return;
    }
  }
  const top::TeamSpec* team = team_of(*plan);
  const std::size_t max_level = team != nullptr ? team->max_meta_level : 2;
  std::vector<std::string> labels{pass.label};
  labels.insert(labels.end(), pass.also.begin(), pass.also.end());
  for (const std::string& label : labels) {
    if (!plan->active()) {
      return;
    }
    auto index = plan->role_index(label);
    if (!index || pass.level < 1 || pass.level > max_level) {
      log(LogLevel::Warning, fmt::format("allocation pass from {} for {}/{} at level {} ignored: "
                                         "no such role or level",
                                         from, pass.plan.id, label, pass.level));
      continue;
    }
    const RoleRef role{plan->id, label};
    // A role this proxy passed on earlier came back (it was passed round, or escalated): it no
    // longer counts towards the load of the teammate it was passed to.
    state_.team.resolve_pass(role);
    auto& state = plan->roles[*index];
    if (state.status == Status::Assigned && state.holder == from) {
      // Its holder passes it: it gave the role up, and the pass stands in for the role-released
      // it did not send beside it (flush_outbox). Handled as that message would be.
      const std::size_t holder = index_of(from);
      const std::uint32_t load_before = expected_load(holder);
      clear_holder(*plan, *index);
      retry_held_roles({{holder, load_before}});
    }
    if (state.status == Status::Waiting) {
      // The sender knows the role is open (a Sequence predecessor finished, a time limit ran
      // out) even if this proxy has not heard yet.
      state.status = Status::Open;
    }
    if (state.status == Status::Assigned) {
      // Already filled: tell the sender, so that it stops counting on it.
      send(Message{
          {},
          from,
          msg::RoleAccepted{plan->id, label, state.holder, state.assigned_at, {my_id(), from}}});
      continue;
    }
    if (state.status != Status::Open || state_.tasks.contains(role)) {
      continue;
    }
    AllocationTask task;
    task.role = role;
    task.level = pass.level;
    task.asked = pass.asked;
    task.round = pass.round;
    task.passed_by = from;
    state_.tasks.emplace(role, std::move(task));
    push(TaskReady{role});
  }
}

// Algorithm 2, line 10 ("new role"): an expert gave this RAP the role. It takes it unless it
// cannot do it at all; a RAP at capacity gives up its least valuable role to make room.
void Semantics::on_role_assigned(const RapId& from, const msg::RoleAssigned& assigned) {
  auto refuse = [&](const std::string& reason) {
    if (from == my_id()) {
      if (auto it = state_.tasks.find(RoleRef{assigned.plan.id, assigned.label});
          it != state_.tasks.end()) {
        it->second.refused.insert(my_id());
        it->second.assigned_to.clear();
      }
      return;
    }
    send(Message{
        {}, from, msg::AssignmentRefused{assigned.plan.id, assigned.label, my_id(), reason}});
  };
  if (state_.plans.ended(assigned.plan.id)) {
    refuse("the plan has ended");
    return;
  }
  // Only the plan's team takes part in it: an expert's choice outside it is refused like an
  // incapable one, before this proxy joins the plan.
  if (const top::PlanTemplate* templ = team_.plans().find(assigned.plan.template_name);
      templ != nullptr && !in_team(state_.me.index, *templ)) {
    refuse(fmt::format("this RAP is not in the plan's team '{}'", templ->team));
    return;
  }
  state::PlanInstance* plan = join(assigned.plan, from, true);
  if (plan == nullptr) {
    refuse("unknown plan");
    return;
  }
  auto index = plan->role_index(assigned.label);
  if (!index) {
    refuse("no such role");
    return;
  }
  if (capability_of(state_.me.index, *plan, *index, 1) <= 0.0) {
    refuse(state_.me.available ? "this RAP cannot do that role" : "this RAP has failed");
    return;
  }
  const auto& role_state = plan->roles[*index];
  if (role_state.status == Status::Assigned && role_state.holder == my_id()) {
    send_role_accepted(*plan, *index, {}, from);
    return;
  }
  if (role_state.status != Status::Open && role_state.status != Status::Assigned) {
    refuse("the role is no longer open");
    return;
  }
  if (state_.me.roles.size() >= state_.me.spec->capacity && !state_.me.roles.empty()) {
    // Make room: the least valuable role goes back to allocation ("the newly abandoned role for
    // fighting the fire in building 1", section 4.2).
    const RoleRef displaced = *std::min_element(
        state_.me.roles.begin(), state_.me.roles.end(),
        [&](const RoleRef& a, const RoleRef& b) { return value_of(a) < value_of(b); });
    if (auto [other, other_index] = find_role(displaced); other != nullptr) {
      release_own_role(*other, other_index, RevokeReason::Reassigned);
      reallocate_on_failure(displaced, "displaced by an expert's assignment");
    }
  }
  take_role(*plan, *index, from);
}

// select(capable(r) \ asked(r)) (Algorithm 3, line 12), from what this proxy knows.
std::optional<std::size_t> Semantics::select(const state::PlanInstance& plan, std::size_t role,
                                             std::uint32_t level,
                                             const std::vector<RapId>& asked) const {
  const auto& raps = team_.roster().raps();
  const auto& candidates = team_.capable(plan.plan->team, capability_name(plan, role, level));
  if (candidates.empty()) {
    return std::nullopt;
  }
  std::vector<std::size_t> excluded;
  excluded.reserve(asked.size() + 1);
  for (const RapId& rap : asked) {
    excluded.push_back(index_of(rap));
  }
  excluded.push_back(state_.me.index);
  std::sort(excluded.begin(), excluded.end());
  auto is_excluded = [&](std::size_t rap) {
    return std::binary_search(excluded.begin(), excluded.end(), rap);
  };
  const std::size_t team_size = raps.size();
  // The rotation starts at the plan's rendezvous teammate (establish), the same in every proxy:
  // in a team the plan is not announced to, a holder found there already knows the plan and is
  // where claims meet, so its role-accepted goes only to the proxy that passed it the role
  // (docs/communication.md, "Only news").
  const auto& team_members = team_.roster().members(plan.plan->team);
  const std::size_t rotation =
      team_members.empty()
          ? stable_hash(plan.id, plan.label(role)) % team_size
          : team_members[stable_hash(plan.id, plan.plan->team) % team_members.size()];
  // Distance from the rotation point in roster order: the tie-breaker among equal scores.
  auto distance = [&](std::size_t rap) { return (rap + team_size - rotation) % team_size; };
  auto is_free = [&](std::size_t rap) {
    return state_.team.estimated_load(rap) < raps[rap].capacity;
  };

  // The most able RAP *available* (section 5.1): every RAP expected to have a free slot comes
  // before every busy one, whatever their capabilities; a busy one is tried only when no free one
  // is left (it may still swap roles). Among equals, the most capable, then the rotation.
  std::optional<std::size_t> best;
  double best_capability = 0.0;
  bool best_free = false;
  auto consider = [&](std::size_t rap, double capability, bool free) {
    if (capability <= 0.0) {
      return;
    }
    const bool better =
        !best || (free && !best_free) ||
        (free == best_free && (capability > best_capability ||
                               (capability == best_capability && distance(rap) < distance(*best))));
    if (better) {
      best = rap;
      best_capability = capability;
      best_free = free;
    }
  };

  if (!capabilities_.per_capability_only() || is_allocation_role(plan, role, level)) {
    for (const auto& candidate : candidates) {
      if (!is_excluded(candidate.rap)) {
        // One look-up of what is known of it, for its capability and its load alike: this walk
        // scores every capable teammate, a thousand in a large team, on every pass.
        const state::KnownRap* known = state_.team.find(candidate.rap);
        consider(candidate.rap, capability_of(candidate.rap, known, plan, role, level),
                 state::TeamKnowledge::estimated_load(known) < raps[candidate.rap].capacity);
      }
    }
    return best;
  }

  // The capability depends on the RAP and the capability name only, and the candidates are
  // sorted by the roster's value: walk groups of equal value from the most capable; within a
  // group the best is the first plainly free RAP from the rotation point, found by jumping over
  // runs of busy ones (TeamKnowledge::not_free_positions), so a walk costs a few lookups even
  // when thousands are busy. The first free one found is the answer (groups come most capable
  // first); until then the first busy one of the most capable group is kept as the fallback.
  // RAPs that reported capabilities of their own are scored one by one afterwards.
  const std::string capability = capability_name(plan, role, level);
  const state::IntervalSet& not_free = state_.team.not_free_positions(candidates, capability);
  auto first_free = [&](std::size_t from, std::size_t to) -> std::optional<std::size_t> {
    for (std::size_t p = not_free.next_absent(from); p < to; p = not_free.next_absent(p + 1)) {
      if (!is_excluded(candidates[p].rap)) {
        return p;
      }
    }
    return std::nullopt;
  };
  auto group_of = [&](std::size_t position) {
    // Candidates come most capable first, so a group of equal value is one contiguous run.
    const double value = candidates[position].capability;
    const auto first = candidates.begin();
    const auto b =
        std::partition_point(first, first + static_cast<std::ptrdiff_t>(position),
                             [&](const state::CapableRap& c) { return c.capability > value; });
    const auto e =
        std::partition_point(first + static_cast<std::ptrdiff_t>(position), candidates.end(),
                             [&](const state::CapableRap& c) { return c.capability == value; });
    return std::pair<std::size_t, std::size_t>(static_cast<std::size_t>(b - first),
                                               static_cast<std::size_t>(e - first));
  };
  std::size_t begin = 0;
  while (begin < candidates.size()) {
    const double group_value = candidates[begin].capability;
    const std::size_t end = group_of(begin).second;
    // Within the group RAPs are in roster order; start at the first at or after the rotation.
    const auto start = static_cast<std::size_t>(
        std::lower_bound(candidates.begin() + static_cast<std::ptrdiff_t>(begin),
                         candidates.begin() + static_cast<std::ptrdiff_t>(end), rotation,
                         [](const state::CapableRap& c, std::size_t r) { return c.rap < r; }) -
        candidates.begin());
    auto found = first_free(start, end);
    if (!found) {
      found = first_free(begin, start);
    }
    if (found) {
      consider(candidates[*found].rap, group_value, true);
      break;  // the most capable group with a free RAP: nobody later can beat it
    }
    if (!best) {
      for (std::size_t step = 0; step < end - begin; ++step) {
        const std::size_t rap = candidates[begin + (start - begin + step) % (end - begin)].rap;
        const state::KnownRap* known = state_.team.find(rap);
        if (is_excluded(rap) ||
            (known != nullptr && (!known->available || !known->capabilities.empty()))) {
          continue;
        }
        consider(rap, group_value, is_free(rap));
        break;  // the first busy one from the rotation is as good as any other busy one
      }
    }
    if (!best) {
      begin = end;  // no fallback yet: the next group may have one
      continue;
    }
    // Only a free RAP can beat the fallback now: jump to the group of the next free one.
    const auto next_free = first_free(end, candidates.size());
    if (!next_free) {
      break;
    }
    begin = group_of(*next_free).first;
  }
  for (std::size_t rap : state_.team.rescored()) {
    const top::RapSpec& spec = raps[rap];
    const bool candidate =
        std::find(spec.teams.begin(), spec.teams.end(), plan.plan->team) != spec.teams.end() &&
        spec.capability(capability) > 0;
    if (candidate && !is_excluded(rap)) {
      consider(rap, capability_of(rap, plan, role, level), is_free(rap));
    }
  }
  return best;
}

// --- bookkeeping shared by the rules -------------------------------------------------------------

bool Semantics::needs_holder(const state::PlanInstance& plan, const RapId& rap) const {
  const std::size_t index = index_of(rap);
  const auto& raps = team_.roster().raps();
  if (index >= raps.size()) {
    return false;
  }
  const top::RapSpec& spec = raps[index];
  // The proxy this one heard of the plan from: its instantiator, which, like the proxy that
  // passed a role here (send_role_accepted's `extra`), follows its allocation.
  if (spec.allocation_expert || rap == plan.known_from) {
    return true;
  }
  // Capable of any role of the plan: it may be offered this one, claim it, or allocate it among
  // its peers, and a partner under an AND or a Sequence waits for the others' holders.
  if (std::any_of(plan.plan->roles.begin(), plan.plan->roles.end(),
                  [&](const top::RoleSpec& r) { return spec.capability(r.capability) > 0; })) {
    return true;
  }
  if (std::any_of(plan.roles.begin(), plan.roles.end(), [&](const state::RoleState& r) {
        return r.status == Status::Assigned && r.holder == rap;
      })) {
    return true;
  }
  // In a team the plan is not announced to (establish), the teammate where simultaneous
  // instantiations meet resolves their claims.
  const auto& members = team_.roster().members(plan.plan->team);
  return members.size() > 1 && !communicate(team_of(plan), members.size() - 1) &&
         members[stable_hash(plan.id, plan.plan->team) % members.size()] == index;
}

void Semantics::take_role(state::PlanInstance& plan, std::size_t role, const RapId& extra) {
  const TimePoint now = effects_.now();
  if (!resolve_conflict(plan, role, my_id(), now)) {
    return;  // someone took it first
  }
  plan.member = true;
  plan.members.insert(my_id());
  set_holder(plan, role, my_id(), now);
  const RoleRef ref{plan.id, plan.label(role)};
  if (role < plan.plan->roles.size()) {
    state_.me.roles.insert(ref);
    ++state_.counters.roles_accepted;
    note_load_change(plan, role);  // the role-accepted below tells the members
  }
  push(RoleTaken{ref});
  send_role_accepted(plan, role, {}, extra);
}

void Semantics::set_holder(state::PlanInstance& plan, std::size_t role, const RapId& holder,
                           TimePoint at) {
  auto& state = plan.roles[role];
  const RoleRef ref{plan.id, plan.label(role)};
  if (state.status == Status::Assigned && state.holder == holder) {
    return;
  }
  if (state.status == Status::Assigned && state.holder != my_id()) {
    state_.team.note_released(ref, index_of(state.holder));
  }
  state.status = Status::Assigned;
  state.holder = holder;
  state.assigned_at = at;
  state.started = false;
  state.paused = false;
  if (holder != my_id()) {
    const std::size_t index = index_of(holder);
    if (index < team_.roster().raps().size()) {
      state_.team.note_holder(ref, index);
    }
  } else {
    state_.team.resolve_pass(ref);
  }
  drop_task(ref, RevokeReason::Filled);
  withdraw_xor_siblings(plan, role);
  push(HolderKnown{ref});
}

void Semantics::clear_holder(state::PlanInstance& plan, std::size_t role) {
  auto& state = plan.roles[role];
  const RoleRef ref{plan.id, plan.label(role)};
  if (state.status == Status::Assigned && state.holder != my_id()) {
    state_.team.note_released(ref, index_of(state.holder));
  }
  const bool lost = state.status == Status::Assigned;
  if (lost) {
    state.status = Status::Open;
  }
  state.holder.clear();
  state.started = false;
  state.paused = false;
  if (lost && plan.active()) {
    hold_and_partners(plan, role);
  }
}

void Semantics::release_own_role(state::PlanInstance& plan, std::size_t role, RevokeReason reason) {
  auto& state = plan.roles[role];
  const RoleRef ref{plan.id, plan.label(role)};
  const bool domain = role < plan.plan->roles.size();
  if (state.started || state.paused) {
    // A paused AND role is still the RAP's (RevokeReason::PartnerLost): it hears the end too.
    effects_.revoke_rap(
        make_role_info(plan, role, domain ? RoleKind::Domain : RoleKind::MetaReasoning, 0), reason);
  }
  state.started = false;
  state.paused = false;
  if (domain && state_.me.roles.erase(ref) > 0) {
    note_load_change(plan, role);  // every caller tells the members (docs/communication.md)
    push(OwnStateChanged{});
  }
}

void Semantics::drop_task(const RoleRef& role, RevokeReason reason) {
  auto it = state_.tasks.find(role);
  if (it == state_.tasks.end()) {
    return;
  }
  AllocationTask& task = it->second;
  if (task.stage == Stage::AskingRap && task.offer != 0) {
    if (auto offer = state_.offers.find(task.offer); offer != state_.offers.end()) {
      if (offer->second.timeout != 0) {
        effects_.cancel(offer->second.timeout);
      }
      state_.offers.erase(offer);
    }
    effects_.withdraw_offer(task.offer);
  }
  if (task.timer != 0) {
    effects_.cancel(task.timer);
  }
  if (task.stage == Stage::Performing && task.told_rap) {
    if (auto info = role_info(role, RoleKind::Allocation, 1)) {
      effects_.revoke_rap(*info, reason);
    }
  }
  state_.tasks.erase(it);
}

void Semantics::send_role_accepted(const state::PlanInstance& plan, std::size_t role,
                                   std::vector<RapId> told, const RapId& extra) {
  std::vector<RapId> recipients;
  for (const RapId& member : plan.members) {
    if (member != my_id() && !contains(told, member)) {
      recipients.push_back(member);
    }
  }
  if (!extra.empty() && extra != my_id() && !contains(recipients, extra) &&
      !contains(told, extra)) {
    recipients.push_back(extra);
  }
  if (recipients.empty()) {
    return;
  }
  if (!contains(told, my_id())) {
    told.push_back(my_id());
  }
  told.insert(told.end(), recipients.begin(), recipients.end());
  std::sort(told.begin(), told.end());
  const auto& state = plan.roles[role];
  for (const RapId& rap : recipients) {
    send(Message{
        {},
        rap,
        msg::RoleAccepted{plan.id, plan.label(role), state.holder, state.assigned_at, told}});
  }
}

// --- RAP events that feed allocation -------------------------------------------------------------

void Semantics::on_rap_progress(const RoleRef& role, double fraction, bool done) {
  auto [plan, index] = find_role(role);
  if (plan == nullptr || !plan->active() || plan->roles[index].holder != my_id() ||
      plan->roles[index].status != Status::Assigned) {
    log(LogLevel::Warning,
        fmt::format("progress on {} ignored: its RAP does not hold it", role.str()));
    return;
  }
  auto& state = plan->roles[index];
  state.progress = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : state.progress;
  if (done) {
    const std::uint32_t load_before = expected_load(state_.me.index);
    state.status = Status::Done;
    state.progress = 1.0;
    if (state_.me.roles.erase(role) > 0) {
      note_load_change(*plan, index);  // "done" goes to the plan's members
      push(OwnStateChanged{});
    }
    open_sequence_successor(*plan, index, true);
    communicate_progress(*plan, index, done);
    retry_held_roles({{state_.me.index, load_before}});
    return;
  }
  communicate_progress(*plan, index, done);
}

void Semantics::on_rap_give_up(const RoleRef& role, const std::string& reason) {
  auto [plan, index] = find_role(role);
  if (plan == nullptr || !plan->active() || plan->roles[index].holder != my_id() ||
      plan->roles[index].status != Status::Assigned) {
    log(LogLevel::Warning,
        fmt::format("give-up of {} ignored: its RAP does not hold it", role.str()));
    return;
  }
  plan->roles[index].started = false;  // the RAP knows: no revocation to tell it
  plan->roles[index].paused = false;
  const std::uint32_t load_before = expected_load(state_.me.index);
  if (state_.me.roles.erase(role) > 0) {
    note_load_change(*plan, index);  // the role-released tells the members
    push(OwnStateChanged{});
  }
  reallocate_on_failure(role, reason.empty() ? "its RAP gave it up" : reason);
  if (state_.me.available) {
    retry_held_roles({{state_.me.index, load_before}});
  }
}

void Semantics::on_rap_failed(const std::string& reason) {
  if (!state_.me.available) {
    return;
  }
  state_.me.available = false;
  log(LogLevel::Warning, fmt::format("{} failed: {}", my_id(), reason));
  const std::vector<RoleRef> held(state_.me.roles.begin(), state_.me.roles.end());
  for (const RoleRef& role : held) {
    on_rap_give_up(role, "its RAP failed: " + reason);
  }
  // Offers it will never answer, and allocation roles it was performing, move on as refusals.
  std::vector<RoleRef> pending;
  for (const auto& [role, task] : state_.tasks) {
    if (task.stage == Stage::AskingRap || task.stage == Stage::Performing) {
      pending.push_back(role);
    }
  }
  for (const RoleRef& role : pending) {
    auto& task = state_.tasks.at(role);
    if (task.stage == Stage::AskingRap) {
      state_.offers.erase(task.offer);
      effects_.withdraw_offer(task.offer);
    }
    if (task.timer != 0) {
      effects_.cancel(task.timer);
      task.timer = 0;
    }
    task.assigned_to.clear();
    conclude(role, false);
  }
  push(OwnStateChanged{});
}

void Semantics::on_rap_assign(const RoleRef& role, const RapId& rap) {
  auto it = state_.tasks.find(role);
  if (it == state_.tasks.end() || it->second.stage != Stage::Performing) {
    log(LogLevel::Warning, fmt::format("assignment of {} ignored: this RAP holds no allocation "
                                       "role for it",
                                       role.str()));
    return;
  }
  it->second.refused.erase(rap);
  expert_assign(it->second, rap);
}

void Semantics::on_rap_drop(const RoleRef& role) {
  auto it = state_.tasks.find(role);
  if (it == state_.tasks.end() || it->second.stage != Stage::Performing) {
    return;
  }
  log(LogLevel::Info, fmt::format("{} dropped by its allocation expert", role.str()));
  // The role is still unfilled: the task stays here, waiting, and goes back to the team after the
  // recirculation delay (return_to_team). The RAP dropped it itself: nothing to revoke.
  AllocationTask& task = it->second;
  if (task.timer != 0) {
    effects_.cancel(task.timer);
    task.timer = 0;
  }
  task.told_rap = false;
  task.proxy_performs = false;
  task.holding = false;
  task.refused.clear();
  task.dropped = true;
  // Dropping is this expert's "no" to the role-allocation role: when the role comes back up in
  // the round that returns it to the team, the expert is not asked again while nothing changed
  // ("Asking again").
  wait_and_retry(task);
  note_refusal(role, task.level);  // after: the load it is noted with no longer counts this task
}

}  // namespace rapteam::proxy
