#include <algorithm>

#include <rapteam/state/plan_instance.hpp>
#include <rapteam/state/team_context.hpp>

namespace rapteam::state {

namespace {

std::string capable_key(std::string_view team, std::string_view capability) {
  std::string key(team);
  key.push_back('\x1f');
  key.append(capability);
  return key;
}

}  // namespace

TeamContext::TeamContext(std::shared_ptr<const top::PlanLibrary> plans,
                         std::shared_ptr<const top::Roster> roster)
    : plans_(std::move(plans)), roster_(std::move(roster)) {
  const auto& raps = roster_->raps();
  for (std::size_t i = 0; i < raps.size(); ++i) {
    for (const auto& team : raps[i].teams) {
      for (const auto& [capability, value] : raps[i].capabilities) {
        if (value > 0) {
          capable_[capable_key(team, capability)].push_back({i, value});
        }
      }
      if (raps[i].allocation_expert) {
        capable_[capable_key(team, kAllocationCapability)].push_back({i, 1.0});
      }
    }
  }
  for (auto& [key, list] : capable_) {
    std::stable_sort(list.begin(), list.end(), [](const CapableRap& a, const CapableRap& b) {
      return a.capability > b.capability;
    });
  }
  for (const auto& plan : plans_->templates()) {
    if (!plan.subplan_only) {
      top_level_.push_back(&plan);
    }
    input_fields_.insert(plan.input_keys.begin(), plan.input_keys.end());
  }
  // Sub-plans without inputs of their own inherit their parents' (sorted, without duplicates).
  // Parents are resolved until nothing changes, so a chain of such sub-plans inherits too.
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& parent : plans_->templates()) {
      const auto& keys = input_keys(parent);
      for (const auto& ref : parent.subplans) {
        const top::PlanTemplate* child = plans_->find(ref.template_name);
        if (child == nullptr || !child->input_keys.empty() || keys.empty()) {
          continue;
        }
        auto& inherited = inherited_inputs_[child];
        for (const auto& key : keys) {
          if (std::find(inherited.begin(), inherited.end(), key) == inherited.end()) {
            inherited.push_back(key);
            changed = true;
          }
        }
        std::sort(inherited.begin(), inherited.end());
      }
    }
  }
}

const std::vector<std::string>& TeamContext::input_keys(const top::PlanTemplate& plan) const {
  auto it = inherited_inputs_.find(&plan);
  return it == inherited_inputs_.end() ? plan.input_keys : it->second;
}

const std::vector<CapableRap>& TeamContext::capable(std::string_view team,
                                                    std::string_view capability) const {
  static const std::vector<CapableRap> none;
  auto it = capable_.find(capable_key(team, capability));
  return it == capable_.end() ? none : it->second;
}

}  // namespace rapteam::state
