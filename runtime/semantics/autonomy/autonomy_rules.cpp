// Adjustable autonomy (seed 003, Algorithm 2): whether the proxy decides a role offer or asks its
// RAP, deciding for the RAP, taking control back when the RAP does not answer, and telling the RAP
// of its new roles.
#include <algorithm>

#include <fmt/format.h>

#include <rapteam/semantics/semantics.hpp>

namespace rapteam::proxy {

namespace {
using Mode = top::AutonomyPolicy::Mode;
using Status = state::RoleState::Status;
}  // namespace

// Algorithm 2, lines 2-9: a role offer. An incapable RAP rejects; otherwise shouldRAPbeAsked?
// (the RAP's policy) decides between asking the RAP and "accept autonomously?".
Semantics::Decision Semantics::offer_to_rap(AllocationTask& task, state::PlanInstance& plan,
                                            std::size_t role) {
  // Line 3: is the RAP capable of the role (for level 2 and up: of allocating it)?
  if (capability_of(state_.me.index, plan, role, task.level) <= 0.0) {
    return Decision::Rejected;
  }
  // An expert who dropped this role-allocation role (on_rap_drop) said no to it, whoever
  // accepts for him: it is not his again while nothing that may change his answer changed.
  if (task.level >= 2 && state_.refusals.contains({task.role, task.level}) &&
      !may_ask_again(task, plan, role)) {
    return Decision::Rejected;
  }
  const top::AutonomyPolicy& policy = state_.me.spec->autonomy;
  // Line 4: shouldRAPbeAsked?
  if (policy.mode != Mode::Autonomous) {
    // Asking a person is expensive: one who said no is not asked again until something that
    // may change the answer changed, and a RAP at capacity only about a role worth a swap
    // (Capacity holds whoever decides). Otherwise its proxy says no for it.
    std::optional<RoleRef> displace;
    if (!may_ask_again(task, plan, role) || !has_room_for(plan, role, task.level, &displace)) {
      return Decision::Rejected;
    }
    const OfferId offer = state_.next_offer++;
    const RoleKind kind = task.level >= 2                   ? RoleKind::Allocation
                          : role >= plan.plan->roles.size() ? RoleKind::MetaReasoning
                                                            : RoleKind::Domain;
    PendingOffer pending{task.role, task.level, 0};
    if (policy.mode == Mode::AskThenDecide) {
      pending.timeout =
          effects_.schedule(policy.timeout, Timer{Timer::Kind::OfferTimeout, task.role, offer});
    }
    state_.offers.emplace(offer, pending);
    task.offer = offer;
    ++state_.counters.offers_to_rap;
    // Line 5: ask the RAP. Its answer arrives later as an event (on_rap_answer).
    effects_.ask_rap(offer, make_role_info(plan, role, kind, task.level - 1));
    return Decision::Asked;
  }
  // Lines 6-9: accept autonomously?
  std::optional<RoleRef> displace;
  if (!accept_autonomously(plan, role, task.level, &displace)) {
    return Decision::Rejected;
  }
  if (displace) {
    if (auto [other, other_index] = find_role(*displace); other != nullptr) {
      release_own_role(*other, other_index, RevokeReason::Reassigned);
      reallocate_on_failure(*displace, "displaced by a more valuable role");
    }
  }
  return Decision::Accepted;
}

// "accept autonomously?" (Algorithm 2, line 6; section 5.1): a RAP with a free slot takes a role
// it is capable enough of; a RAP at capacity takes it only if it is worth clearly more
// (capability x priority) than the least valuable role it holds, which it then gives up.
bool Semantics::accept_autonomously(const state::PlanInstance& plan, std::size_t role,
                                    std::uint32_t level, std::optional<RoleRef>* displace) {
  const top::AutonomyPolicy& policy = state_.me.spec->autonomy;
  const double capability = capability_of(state_.me.index, plan, role, level);
  // Inclusive: a capability of exactly MinCapability is enough (docs/role-allocation.md).
  if (capability <= 0.0 || capability < policy.min_capability) {
    return false;
  }
  return has_room_for(plan, role, level, displace);
}

bool Semantics::has_room_for(const state::PlanInstance& plan, std::size_t role, std::uint32_t level,
                             std::optional<RoleRef>* displace) {
  const top::AutonomyPolicy& policy = state_.me.spec->autonomy;
  const double capability = capability_of(state_.me.index, plan, role, level);
  if (is_allocation_role(plan, role, level)) {
    return true;  // coordination roles do not take a domain slot
  }
  if (state_.me.roles.size() < state_.me.spec->capacity) {
    return true;
  }
  if (state_.me.roles.empty()) {
    return false;  // capacity 0: it never takes domain roles
  }
  const RoleRef least = *std::min_element(
      state_.me.roles.begin(), state_.me.roles.end(),
      [&](const RoleRef& a, const RoleRef& b) { return value_of(a) < value_of(b); });
  const double offered = capability * priority_of(plan, role);
  if (offered > value_of(least) * (1.0 + policy.swap_margin)) {
    *displace = least;
    return true;
  }
  return false;
}

void Semantics::on_rap_answer(OfferId offer, bool accept) {
  auto it = state_.offers.find(offer);
  if (it == state_.offers.end()) {
    log(LogLevel::Info, fmt::format("answer to offer {} came after the proxy took control back "
                                    "(or the role went away); ignored",
                                    offer));
    return;
  }
  const PendingOffer pending = it->second;
  state_.offers.erase(it);
  if (pending.timeout != 0) {
    effects_.cancel(pending.timeout);
  }
  auto task = state_.tasks.find(pending.role);
  if (task == state_.tasks.end() || task->second.offer != offer) {
    return;
  }
  auto [plan, index] = find_role(pending.role);
  if (accept && plan != nullptr && plan->active()) {
    // The RAP may have taken another role since it was asked (two offers open at once):
    // Capacity holds whoever decides, so a yes beyond it counts only as a swap worth making.
    std::optional<RoleRef> displace;
    if (!has_room_for(*plan, index, pending.level, &displace)) {
      log(LogLevel::Info, fmt::format("{} accepted {} but is at capacity; declined for it", my_id(),
                                      pending.role.str()));
      accept = false;
    } else if (displace) {
      if (auto [other, other_index] = find_role(*displace); other != nullptr) {
        release_own_role(*other, other_index, RevokeReason::Reassigned);
        reallocate_on_failure(*displace, "displaced by a role its RAP chose over it");
      }
    }
  }
  if (!accept) {
    note_refusal(pending.role, pending.level);
  }
  conclude(pending.role, accept);
}

bool Semantics::may_ask_again(const AllocationTask& task, const state::PlanInstance& plan,
                              std::size_t role) const {
  auto it = state_.refusals.find({task.role, task.level});
  if (it == state_.refusals.end()) {
    return true;
  }
  const Refusal& refusal = it->second;
  if (effects_.now() - refusal.at < recirculation_delay(plan)) {
    return false;
  }
  return own_load(task.level) < refusal.load ||
         capability_of(state_.me.index, plan, role, task.level) != refusal.capability ||
         priority_of(plan, role) != refusal.priority;
}

void Semantics::note_refusal(const RoleRef& role, std::uint32_t level) {
  // Refusals of roles whose plans ended can never matter again.
  std::erase_if(state_.refusals, [&](const auto& entry) {
    const state::PlanInstance* plan = state_.plans.find(entry.first.first.plan);
    return plan == nullptr || !plan->active();
  });
  auto [plan, index] = find_role(role);
  if (plan == nullptr || !plan->active()) {
    return;
  }
  state_.refusals[{role, level}] =
      Refusal{effects_.now(), own_load(level), capability_of(state_.me.index, *plan, index, level),
              priority_of(*plan, index)};
}

std::size_t Semantics::own_load(std::uint32_t level) const {
  if (level <= 1) {
    return state_.me.roles.size();
  }
  return static_cast<std::size_t>(std::count_if(
      state_.tasks.begin(), state_.tasks.end(),
      [](const auto& entry) { return entry.second.stage == AllocationTask::Stage::Performing; }));
}

// Transfer of control: the RAP was asked and did not answer in time, so the proxy decides as if
// it had never asked ("ask and take control back after a timeout").
void Semantics::take_back_control(OfferId offer) {
  auto it = state_.offers.find(offer);
  if (it == state_.offers.end()) {
    return;
  }
  const PendingOffer pending = it->second;
  state_.offers.erase(it);
  ++state_.counters.rap_timeouts;
  effects_.withdraw_offer(offer);
  auto task = state_.tasks.find(pending.role);
  if (task == state_.tasks.end() || task->second.offer != offer) {
    return;
  }
  auto [plan, index] = find_role(pending.role);
  if (plan == nullptr || !plan->active()) {
    drop_task(pending.role, RevokeReason::PlanEnded);
    return;
  }
  log(LogLevel::Info, fmt::format("{} did not answer about {} in time; the proxy decides", my_id(),
                                  pending.role.str()));
  std::optional<RoleRef> displace;
  const bool accept = accept_autonomously(*plan, index, pending.level, &displace);
  if (accept && displace) {
    if (auto [other, other_index] = find_role(*displace); other != nullptr) {
      release_own_role(*other, other_index, RevokeReason::Reassigned);
      reallocate_on_failure(*displace, "displaced by a more valuable role");
    }
  }
  if (!accept) {
    note_refusal(pending.role, pending.level);  // it was asked; the proxy said no for it
  }
  conclude(pending.role, accept);
}

// Algorithm 2, lines 10-11: the RAP now has a role; tell it. A role under an AND constraint
// starts only when every role of the constraint is assigned ("start together").
void Semantics::tell_rap(const RoleRef& ref) {
  auto [plan, index] = find_role(ref);
  if (plan == nullptr || !plan->active()) {
    return;
  }
  auto& role = plan->roles[index];
  if (role.status != Status::Assigned || role.holder != my_id() || role.started) {
    return;
  }
  for (const auto& constraint : plan->plan->constraints) {
    if (constraint.kind != top::RoleConstraint::Kind::And ||
        std::find(constraint.roles.begin(), constraint.roles.end(), index) ==
            constraint.roles.end()) {
      continue;
    }
    for (std::size_t partner : constraint.roles) {
      const auto status = plan->roles[partner].status;
      if (status != Status::Assigned && status != Status::Done) {
        return;  // wait for the partner
      }
    }
  }
  role.started = true;
  role.paused = false;
  if (index >= plan->plan->roles.size()) {
    // The meta-reasoning question of a time-limited plan.
    const auto mode = state_.me.spec->autonomy.perform;
    if (mode == Mode::Autonomous) {
      apply_time_limit_default(*plan);
      return;
    }
    effects_.tell_rap(make_role_info(*plan, index, RoleKind::MetaReasoning, 0));
    return;
  }
  effects_.tell_rap(make_role_info(*plan, index, RoleKind::Domain, 0));
}

// The AND start (Algorithm 2, "start together"): the holder of `ref` is now known, so an AND
// partner may now be assigned and roles of this RAP that waited for it may start.
void Semantics::start_together(const RoleRef& ref) {
  auto [plan, index] = find_role(ref);
  if (plan == nullptr || !plan->active()) {
    return;
  }
  for (std::size_t i = 0; i < plan->roles.size(); ++i) {
    const auto& role = plan->roles[i];
    if (role.status == Status::Assigned && role.holder == my_id() && !role.started) {
      tell_rap(RoleRef{plan->id, plan->label(i)});
    }
  }
}

// The AND hold. An AND constraint says its roles are done together (a paramedic without the robot
// at the building can do nothing), so it holds while they run, not only when they start: STEAM's
// role monitoring makes a role that loses its holder (given up, failed, reassigned by an expert) a
// repair of that one role - it goes back to allocation - while the partners stay committed. So a
// partner of this RAP that was told to start is paused, not withdrawn: its RAP is told to stop
// (RevokeReason::PartnerLost) and keeps the role; start_together tells it again once every role
// of the constraint is assigned again.
void Semantics::hold_and_partners(state::PlanInstance& plan, std::size_t role) {
  for (const auto& constraint : plan.plan->constraints) {
    if (constraint.kind != top::RoleConstraint::Kind::And ||
        std::find(constraint.roles.begin(), constraint.roles.end(), role) ==
            constraint.roles.end()) {
      continue;
    }
    for (std::size_t partner : constraint.roles) {
      auto& state = plan.roles[partner];
      if (partner == role || state.status != Status::Assigned || state.holder != my_id() ||
          !state.started) {
        continue;
      }
      log(LogLevel::Info, fmt::format("{}/{} waits: its AND partner {} lost its holder", plan.id,
                                      plan.label(partner), plan.label(role)));
      state.started = false;
      state.paused = true;
      effects_.revoke_rap(make_role_info(plan, partner, RoleKind::Domain, 0),
                          RevokeReason::PartnerLost);
    }
  }
}

}  // namespace rapteam::proxy
