// Messages from teammates and timers, each handed to the rule it concerns.
#include <algorithm>

#include <fmt/format.h>

#include <rapteam/semantics/semantics.hpp>

namespace rapteam::proxy {

namespace {
using Status = state::RoleState::Status;
using Stage = AllocationTask::Stage;
}  // namespace

void Semantics::on_message(const Message& message) {
  if (!team_.roster().rap_index(message.from)) {
    log(LogLevel::Warning, fmt::format("{} message from '{}', who is not in the roster; dropped",
                                       to_string(message.type()), message.from));
    return;
  }
  const RapId& from = message.from;
  struct Visitor {
    Semantics& s;
    const RapId& from;

    void operator()(const msg::PlanEstablished& m) const {
      if (auto* plan = s.join(m.plan, from, true); plan != nullptr && plan->active()) {
        s.check_postconditions(*plan);  // we may already know it is over, and say so
      }
    }

    void operator()(const msg::PlanEnded& m) const {
      // The reasons go on the blackboard first, so that this proxy does not start the plan again
      // from a stale belief (it was told the fire is out, even if it never saw it): the plan
      // ends at a version that already includes them.
      for (const Evidence& evidence : m.evidence) {
        const auto* known = s.state_.beliefs.find(evidence.belief.cls(), evidence.belief.id());
        if (known != nullptr && known->updated > evidence.observed_at) {
          continue;  // this proxy has seen something newer
        }
        // Kept with the time it was observed, not received: it is that old a fact.
        const TimePoint observed = std::min(evidence.observed_at, s.effects_.now());
        // It informs (it may end other plans it is about) but starts none here: the proxy that
        // saw it starts what it starts and establishes that with the team (issue 9, item 6).
        if (s.state_.beliefs.post(evidence.belief, state::Origin::Peer, observed, from).changed) {
          s.push(BeliefChanged{evidence.belief.cls(), evidence.belief.id(), false});
        }
      }
      state::PlanInstance* plan = s.state_.plans.find(m.plan);
      if (plan == nullptr) {
        s.state_.plans.mark_ended_elsewhere(m.plan, m.how);
      } else if (plan->active()) {
        s.end_commitment(*plan, m.how, m.evidence, m.told);
      }
    }

    void operator()(const msg::AllocationPass& m) const { s.on_allocation_pass(from, m); }

    void operator()(const msg::RoleAccepted& m) const { s.resolve_claim(from, m); }

    void operator()(const msg::RoleReleased& m) const {
      auto [plan, index] = s.find_role(RoleRef{m.plan, m.label});
      if (plan == nullptr || !plan->active()) {
        return;
      }
      const std::size_t holder = s.index_of(m.holder);
      const std::uint32_t load_before = s.expected_load(holder);
      if (plan->roles[index].status == Status::Assigned && plan->roles[index].holder == m.holder) {
        s.clear_holder(*plan, index);
      }
      s.retry_held_roles({{holder, load_before}});
    }

    void operator()(const msg::RoleAssigned& m) const { s.on_role_assigned(from, m); }

    void operator()(const msg::AssignmentRefused& m) const {
      const RoleRef role{m.plan, m.label};
      s.state_.team.resolve_pass(role);
      auto it = s.state_.tasks.find(role);
      if (it == s.state_.tasks.end() || it->second.stage != Stage::Performing) {
        return;
      }
      s.log(LogLevel::Info, fmt::format("{} refused {}: {}", m.rap, role.str(), m.reason));
      it->second.refused.insert(m.rap);
      it->second.assigned_to.clear();
      if (it->second.proxy_performs) {
        s.perform_allocation_autonomously(it->second);
      }
    }

    void operator()(const msg::CapabilityInfo& m) const {
      auto index = s.team_.roster().rap_index(m.report.rap);
      if (!index || *index == s.state_.me.index) {
        return;
      }
      const std::uint32_t load_before = s.expected_load(*index);
      s.state_.team.apply(*index, m.report, s.effects_.now());
      s.retry_held_roles({{*index, load_before}});
    }

    void operator()(const msg::RoleProgress& m) const {
      auto [plan, index] = s.find_role(RoleRef{m.plan, m.label});
      if (plan == nullptr || !plan->active()) {
        return;
      }
      auto& role = plan->roles[index];
      if (role.status != Status::Assigned || role.holder != m.holder) {
        return;
      }
      role.progress = std::clamp(m.progress, 0.0, 1.0);
      if (m.done) {
        const std::size_t holder = s.index_of(m.holder);
        const std::uint32_t load_before = s.expected_load(holder);
        role.status = Status::Done;
        s.state_.team.note_released(RoleRef{m.plan, m.label}, holder);
        s.open_sequence_successor(*plan, index, false);
        s.retry_held_roles({{holder, load_before}});
      }
    }

    void operator()(const msg::PlanDecision& m) const {
      state::PlanInstance* plan = s.state_.plans.find(m.plan);
      if (plan == nullptr || !plan->active() || !plan->plan->time_limit) {
        return;
      }
      if (m.end) {
        s.end_commitment(*plan, *m.end, {}, {});
      } else {
        s.continue_after_time_limit(*plan);
      }
    }
  };
  std::visit(Visitor{*this, from}, message.body);
}

// STEAM's one holder per role, on a teammate's role-accepted: the earlier claim keeps the role
// (resolve_conflict); the winner is relayed to the members the sender did not reach, and a
// claimant that lost is told who holds the role.
void Semantics::resolve_claim(const RapId& from, const msg::RoleAccepted& claim) {
  state::PlanInstance* plan = state_.plans.find(claim.plan);
  if (plan == nullptr) {
    return;
  }
  if (!plan->active()) {
    // A late claim on an ended plan: make sure the claimant learns it is over.
    if (claim.holder != my_id()) {
      send(Message{
          {}, claim.holder, msg::PlanEnded{plan->id, *plan->ended, {my_id(), claim.holder}, {}}});
    }
    return;
  }
  auto index = plan->role_index(claim.label);
  if (!index || !team_.roster().rap_index(claim.holder)) {
    return;
  }
  plan->members.insert(from);
  plan->members.insert(claim.holder);
  const auto& role = plan->roles[*index];
  if (role.status == Status::Assigned && role.holder == claim.holder) {
    return;  // nothing new: this proxy relayed (or announced) it when it learned it
  }
  if (resolve_conflict(*plan, *index, claim.holder, claim.at)) {
    set_holder(*plan, *index, claim.holder, claim.at);
    // Relay to members the sender did not reach, so everyone converges on one holder. Only
    // news is relayed: a proxy passes each holder on once, so a claim floods the members
    // once instead of echoing between every pair of them that already agree.
    send_role_accepted_as(*plan, claim, from);
  } else if (role.holder == my_id()) {
    // Our claim is the earlier one: make sure the other claimant hears it.
    send_role_accepted(*plan, *index, {}, claim.holder);
  } else if (claim.holder != my_id()) {
    // A claim that loses to the holder this proxy knows: the claimant must hear that it lost
    // (it may not know the winner's proxy), and then gives the role up.
    send(Message{
        {},
        claim.holder,
        msg::RoleAccepted{plan->id, claim.label, role.holder, role.assigned_at, {my_id()}}});
  }
}

void Semantics::send_role_accepted_as(const state::PlanInstance& plan, const msg::RoleAccepted& m,
                                      const RapId& from) {
  std::vector<RapId> recipients;
  for (const RapId& member : plan.members) {
    if (member != my_id() && member != from &&
        std::find(m.told.begin(), m.told.end(), member) == m.told.end()) {
      recipients.push_back(member);
    }
  }
  if (recipients.empty()) {
    return;
  }
  msg::RoleAccepted relay = m;
  relay.told.insert(relay.told.end(), recipients.begin(), recipients.end());
  if (std::find(relay.told.begin(), relay.told.end(), my_id()) == relay.told.end()) {
    relay.told.push_back(my_id());
  }
  std::sort(relay.told.begin(), relay.told.end());
  for (const RapId& rap : recipients) {
    send(Message{{}, rap, relay});
  }
}

// A new round, from the domain level, with everyone (this RAP too) askable again: after the
// recirculation delay under maxAsked = infinite (Algorithm 3 with no escalation), or when a held
// role's proxy learned something that may change an answer. A RAP that declined is asked again
// only if something changed for it (may_ask_again).
void Semantics::new_round(AllocationTask& task) {
  task.held = false;
  task.own_rap_skipped = false;
  task.stage = Stage::Deciding;
  task.level = 1;
  task.asked.clear();
  ++task.round;
  state_.team.expire_passes(effects_.now(), params_.pass_memory);
  push(TaskReady{task.role});
}

// Transfer of control for the expert's task (Algorithm 2 applied to an allocation role): the RAP
// did not act in time, so the proxy performs it as an autonomous expert would, once. An
// assignment still waiting for its answer is left to finish.
void Semantics::take_back_allocation(AllocationTask& task) {
  if (!task.assigned_to.empty()) {
    return;
  }
  log(LogLevel::Info, fmt::format("{} did not act on the allocation of {} in time; the proxy "
                                  "performs it",
                                  my_id(), task.role.str()));
  perform_allocation_autonomously(task);
}

void Semantics::on_timer(const Timer& timer) {
  switch (timer.kind) {
    case Timer::Kind::OfferTimeout:
      take_back_control(timer.offer);
      return;
    case Timer::Kind::RetryAllocation: {
      auto it = state_.tasks.find(timer.role);
      if (it == state_.tasks.end()) {
        return;
      }
      AllocationTask& task = it->second;
      task.timer = 0;
      if (task.stage == Stage::Performing) {
        perform_allocation(task);
      } else if (task.stage == Stage::Waiting && task.dropped) {
        return_to_team(task);
      } else if (task.stage == Stage::Waiting) {
        new_round(task);
      }
      return;
    }
    case Timer::Kind::PerformTimeout: {
      auto it = state_.tasks.find(timer.role);
      if (it == state_.tasks.end() || it->second.stage != Stage::Performing) {
        return;
      }
      it->second.timer = 0;
      take_back_allocation(it->second);
      return;
    }
    case Timer::Kind::CapabilityReport:
      state_.capability_told.timer = 0;
      communicate_capability();
      return;
    case Timer::Kind::TimeLimit:
      if (auto* plan = state_.plans.find(timer.role.plan)) {
        time_limit_reached(*plan);
      }
      return;
    case Timer::Kind::DecisionTimeout:
      if (auto* plan = state_.plans.find(timer.role.plan); plan != nullptr && plan->active()) {
        plan->time_limit_timer = 0;
        log(LogLevel::Info,
            fmt::format("nobody decided about {} in time; its default applies", plan->id));
        apply_time_limit_default(*plan);
      }
      return;
  }
}

}  // namespace rapteam::proxy
