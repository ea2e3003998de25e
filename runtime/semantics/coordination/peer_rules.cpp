// STEAM repair when a teammate's proxy fails, and its return (seed 003, section 1: "team members
// covering for failed teammates"; STEAM's critical role failures, Tambe 1997). The transport
// tells a proxy what it believes of a peer's liveness (Transport::on_peer_status: missed
// heartbeats over TCP, the broker's last will over MQTT); these rules turn that belief into the
// same repair a RAP that fails gets (reallocate_on_failure), made by the members that are left,
// since the failed proxy can no longer make it itself. docs/role-allocation.md, "When a
// teammate's proxy fails", says what is sent and why.
#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include <rapteam/semantics/semantics.hpp>

namespace rapteam::proxy {

namespace {
using Status = state::RoleState::Status;
using Stage = AllocationTask::Stage;
}  // namespace

// One member repairs each plan, so that a role is reallocated once, not by every member that
// heard of the failure: the first of the members this proxy knows, in id order, that it does not
// believe failed. Views of the membership differ, but the first live member of all of them knows
// it is a member and knows no live member before it, so at least one member repairs; two that
// both do are settled by resolve_conflict like any two claims.
bool Semantics::repairs(const state::PlanInstance& plan) const {
  for (const RapId& member : plan.members) {
    if (member == my_id()) {
      return true;
    }
    if (!believes_failed(member)) {
      return false;
    }
  }
  return plan.member || plan.instantiated_here;
}

void Semantics::on_peer_failed(const RapId& peer) {
  const auto peer_index = team_.roster().rap_index(peer);
  if (!peer_index || peer == my_id() || believes_failed(peer)) {
    return;
  }
  log(LogLevel::Warning, fmt::format("{}'s proxy is believed failed: its roles go back to "
                                     "allocation",
                                     peer));
  AbsentPeer absent;
  {
    // Not offered anything while failed: capability_of() counts an unavailable RAP as unable.
    state::KnownRap& known = state_.team.at(*peer_index);
    absent.was_available = known.available;
    known.available = false;
    state_.team.refresh(*peer_index);
  }
  state_.absent.emplace(peer, absent);

  // An expert here waiting for the failed RAP's answer to an assignment: it refused.
  std::vector<RoleRef> waiting_for_peer;
  for (const auto& [role, task] : state_.tasks) {
    if (task.stage == Stage::Performing && task.assigned_to == peer) {
      waiting_for_peer.push_back(role);
    }
  }
  for (const RoleRef& role : waiting_for_peer) {
    AllocationTask& task = state_.tasks.at(role);
    task.refused.insert(peer);
    task.assigned_to.clear();
    if (task.proxy_performs) {
      perform_allocation_autonomously(task);
    }
  }

  // The joint commitments drop it (nothing more is sent to it about them until it is back), and
  // the roles it held are open again.
  std::vector<RoleRef> lost;
  for (const auto& [id, known_plan] : state_.plans.all()) {
    state::PlanInstance* plan = state_.plans.find(id);
    if (!plan->active()) {
      continue;
    }
    if (plan->members.erase(peer) > 0) {
      state_.absent.at(peer).plans.insert(plan->id);
    }
    for (std::size_t i = 0; i < plan->roles.size(); ++i) {
      if (plan->roles[i].status == Status::Assigned && plan->roles[i].holder == peer) {
        clear_holder(*plan, i);
        lost.push_back(RoleRef{plan->id, plan->label(i)});
      }
    }
  }
  // Role-allocation roles this proxy passed to it and never heard of again died with it: this
  // proxy, the only one that knows, allocates them again.
  std::vector<RoleRef> passed = state_.team.passes_to(*peer_index);
  for (const RoleRef& role : passed) {
    state_.team.resolve_pass(role);
  }

  for (const RoleRef& role : lost) {
    state_.awaiting_repair.insert(role);
  }
  for (const RoleRef& role : passed) {
    log(LogLevel::Info,
        fmt::format("{} was being allocated by {}: it is allocated again", role.str(), peer));
    allocate(role);
  }
  // Every role awaiting repair (this failure's, or an earlier one's whose repairer this was) is
  // reallocated here if this proxy is now its plan's repairer.
  for (auto it = state_.awaiting_repair.begin(); it != state_.awaiting_repair.end();) {
    auto [plan, index] = find_role(*it);
    if (plan == nullptr || !plan->active() || plan->roles[index].status != Status::Open) {
      it = state_.awaiting_repair.erase(it);
      continue;
    }
    if (!repairs(*plan)) {
      ++it;
      continue;
    }
    log(LogLevel::Info,
        fmt::format("{} goes back to allocation: its holder's proxy failed", it->str()));
    allocate(*it);
    it = state_.awaiting_repair.erase(it);
  }
}

void Semantics::on_peer_back(const RapId& peer) {
  auto absent = state_.absent.find(peer);
  if (absent == state_.absent.end()) {
    return;
  }
  const std::size_t peer_index = index_of(peer);
  {
    state::KnownRap& known = state_.team.at(peer_index);
    known.available = absent->second.was_available;
    state_.team.refresh(peer_index);
  }
  const std::set<std::string> dropped_from = std::move(absent->second.plans);
  state_.absent.erase(absent);
  log(LogLevel::Info, fmt::format("{}'s proxy is back", peer));
  for (const auto& [id, known_plan] : state_.plans.all()) {
    state::PlanInstance* plan = state_.plans.find(id);
    if (!plan->active() || !dropped_from.contains(plan->id)) {
      continue;
    }
    // Decide who briefs before the peer is a member again: it must not count as the repairer.
    const bool briefs = repairs(*plan);
    plan->members.insert(peer);
    if (briefs) {
      brief_rejoined(*plan, peer);
    }
  }
  recirculate_held_roles();  // its RAP may take roles again: held rounds may try it
}

// The fewest messages that give a member that is back (restarted with nothing, or cut off and
// now behind) the plan as the team has it: the plan (with its members), who holds each filled
// role and since when (the earlier claim keeps a role: resolve_conflict), and which roles are
// done (a Sequence successor waits for it).
void Semantics::brief_rejoined(const state::PlanInstance& plan, const RapId& peer) {
  send(Message{{}, peer, msg::PlanEstablished{plan.descriptor()}});
  for (std::size_t i = 0; i < plan.roles.size(); ++i) {
    const auto& role = plan.roles[i];
    if (role.status == Status::Assigned) {
      send(Message{{},
                   peer,
                   msg::RoleAccepted{
                       plan.id, plan.label(i), role.holder, role.assigned_at, {my_id(), peer}}});
    } else if (role.status == Status::Done) {
      send(Message{{}, peer, msg::RoleProgress{plan.id, plan.label(i), role.holder, 1.0, true}});
    }
  }
}

void Semantics::on_leaving(const std::string& reason) {
  // Its roles go back to allocation from here (reallocate_on_failure, which tells the members),
  // and offers and expert tasks under way move on as refusals: the repair of a RAP that fails.
  on_rap_failed(reason);
  settle();
  // Role-allocation roles still waiting here would leave with the proxy: they move on now.
  std::vector<RoleRef> waiting;
  for (const auto& [role, task] : state_.tasks) {
    if (task.stage == Stage::Waiting) {
      waiting.push_back(role);
    }
  }
  for (const RoleRef& role : waiting) {
    auto [plan, index] = find_role(role);
    if (plan == nullptr || !plan->active()) {
      continue;
    }
    AllocationTask& task = state_.tasks.at(role);
    if (std::find(task.asked.begin(), task.asked.end(), my_id()) == task.asked.end()) {
      task.asked.push_back(my_id());  // its RAP is leaving: it takes nothing
    }
    if (task.timer != 0) {
      effects_.cancel(task.timer);
      task.timer = 0;
    }
    task.held = false;
    task.dropped = false;
    task.stage = Stage::Deciding;
    pass_on(task);
  }
  // Whoever shares an active plan with it hears that its RAP is gone, whatever communicate?
  // would say: a teammate that still counts on it would wait for it.
  CapabilityReport report;
  report.rap = my_id();
  report.capacity = static_cast<std::uint32_t>(state_.me.spec->capacity);
  report.available = false;
  std::set<RapId> told;
  for (const auto& [id, plan] : state_.plans.all()) {
    if (!plan.active()) {
      continue;
    }
    for (const RapId& member : plan.members) {
      if (member != my_id() && !believes_failed(member) && told.insert(member).second) {
        send(Message{{}, member, msg::CapabilityInfo{report}});
      }
    }
  }
}

}  // namespace rapteam::proxy
