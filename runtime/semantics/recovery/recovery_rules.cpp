// After a proxy recovered its state from its journal (docs/journal.md): its RAP - a new adapter
// after a restart, which knows nothing - is told again what it holds and asked again what it was
// asked and has not answered. Recovery replays the inputs with every effect muted, so these calls
// are the only ones the RAP gets for that state.
#include <rapteam/semantics/semantics.hpp>

namespace rapteam::proxy {

void Semantics::retell_rap() {
  using Status = state::RoleState::Status;
  for (const auto& [id, plan] : state_.plans.all()) {
    if (!plan.active()) {
      continue;
    }
    for (std::size_t index = 0; index < plan.roles.size(); ++index) {
      const state::RoleState& role = plan.roles[index];
      // Told to start and not paused by a lost AND partner: what the RAP was last told.
      if (role.holder != my_id() || role.status != Status::Assigned || !role.started ||
          role.paused) {
        continue;
      }
      const RoleKind kind =
          index >= plan.plan->roles.size() ? RoleKind::MetaReasoning : RoleKind::Domain;
      effects_.tell_rap(make_role_info(plan, index, kind, 0));
    }
  }
  for (const auto& [role, task] : state_.tasks) {
    if (task.stage != AllocationTask::Stage::Performing || !task.told_rap) {
      continue;
    }
    if (const state::PlanInstance* plan = state_.plans.find(role.plan); plan != nullptr) {
      if (auto index = plan->role_index(role.label)) {
        effects_.tell_rap(make_role_info(*plan, *index, RoleKind::Allocation, 1));
      }
    }
  }
  for (const auto& [offer, pending] : state_.offers) {
    const state::PlanInstance* plan = state_.plans.find(pending.role.plan);
    if (plan == nullptr) {
      continue;
    }
    auto index = plan->role_index(pending.role.label);
    if (!index) {
      continue;
    }
    // The same kind as offer_to_rap gave it.
    const RoleKind kind = pending.level >= 2                   ? RoleKind::Allocation
                          : *index >= plan->plan->roles.size() ? RoleKind::MetaReasoning
                                                               : RoleKind::Domain;
    effects_.ask_rap(offer, make_role_info(*plan, *index, kind, pending.level - 1));
  }
}

}  // namespace rapteam::proxy
