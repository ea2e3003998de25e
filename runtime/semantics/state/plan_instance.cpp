#include <fmt/format.h>

#include <rapteam/state/plan_instance.hpp>

namespace rapteam::state {

std::string plan_instance_id(std::string_view template_name, const Binding& binding,
                             std::uint32_t incarnation) {
  std::string id(template_name);
  id.push_back('[');
  for (std::size_t i = 0; i < binding.size(); ++i) {
    if (i > 0) {
      id.push_back(',');
    }
    id.append(binding[i].name).push_back('=');
    id.append(to_text(binding[i].value));
  }
  id.push_back(']');
  if (incarnation > 1) {
    id.append(fmt::format("#{}", incarnation));
  }
  return id;
}

std::string_view to_string(RoleState::Status s) {
  switch (s) {
    case RoleState::Status::Waiting:
      return "waiting";
    case RoleState::Status::Open:
      return "open";
    case RoleState::Status::Assigned:
      return "assigned";
    case RoleState::Status::Done:
      return "done";
    case RoleState::Status::Withdrawn:
      return "withdrawn";
  }
  return "?";
}

std::optional<std::size_t> PlanInstance::role_index(std::string_view label) const {
  if (auto index = plan->role_index(label)) {
    return index;
  }
  if (label == kTimeLimitRole && roles.size() > plan->roles.size()) {
    return plan->roles.size();
  }
  return std::nullopt;
}

const std::string& PlanInstance::label(std::size_t index) const {
  static const std::string time_limit(kTimeLimitRole);
  return index < plan->roles.size() ? plan->roles[index].label : time_limit;
}

PlanDescriptor PlanInstance::descriptor() const {
  return PlanDescriptor{id,        plan->name, binding, parent, {members.begin(), members.end()},
                        started_at};
}

std::string PlanTable::base_key(std::string_view template_name, const Binding& binding) {
  return plan_instance_id(template_name, binding, 1);
}

PlanInstance* PlanTable::find(std::string_view id) {
  auto it = by_id_.find(id);
  return it == by_id_.end() ? nullptr : it->second;
}

const PlanInstance* PlanTable::find(std::string_view id) const {
  auto it = by_id_.find(id);
  return it == by_id_.end() ? nullptr : it->second;
}

PlanInstance* PlanTable::active_for(std::string_view template_name, const Binding& binding) {
  auto it = active_.find(base_key(template_name, binding));
  return it == active_.end() ? nullptr : find(it->second);
}

std::uint32_t PlanTable::next_incarnation(std::string_view template_name,
                                          const Binding& binding) const {
  auto it = incarnations_.find(base_key(template_name, binding));
  return it == incarnations_.end() ? 1 : it->second + 1;
}

PlanInstance& PlanTable::add(PlanInstance instance) {
  const std::string key = base_key(instance.plan->name, instance.binding);
  std::uint32_t& last = incarnations_[key];
  last = std::max(last, instance.incarnation);
  if (instance.active()) {
    active_[key] = instance.id;
  }
  auto [it, inserted] = plans_.emplace(instance.id, std::move(instance));
  if (inserted) {
    by_id_.emplace(it->first, &it->second);
  }
  return it->second;
}

void PlanTable::mark_ended(const PlanInstance& instance) {
  auto it = active_.find(base_key(instance.plan->name, instance.binding));
  if (it != active_.end() && it->second == instance.id) {
    active_.erase(it);
  }
}

void PlanTable::mark_ended_elsewhere(std::string_view id, Termination how) {
  if (find(id) == nullptr) {
    ended_elsewhere_.emplace(std::string(id), how);
  }
}

std::optional<Termination> PlanTable::ended(std::string_view id) const {
  if (const PlanInstance* plan = find(id)) {
    return plan->ended;
  }
  auto it = ended_elsewhere_.find(id);
  if (it == ended_elsewhere_.end()) {
    return std::nullopt;
  }
  return it->second;
}

}  // namespace rapteam::state
