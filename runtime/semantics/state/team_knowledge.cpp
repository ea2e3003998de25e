#include <algorithm>

#include <rapteam/state/plan_instance.hpp>
#include <rapteam/state/team_knowledge.hpp>

namespace rapteam::state {

const double* KnownRap::capability(std::string_view name) const {
  for (const auto& [capability, value] : capabilities) {
    if (capability == name) {
      return &value;
    }
  }
  return nullptr;
}

const KnownRap* TeamKnowledge::find(std::size_t rap) const {
  auto it = known_.find(rap);
  return it == known_.end() ? nullptr : &it->second;
}

std::uint32_t TeamKnowledge::estimated_load(std::size_t rap) const {
  return estimated_load(find(rap));
}

std::uint32_t TeamKnowledge::estimated_load(const KnownRap* known) {
  if (known == nullptr) {
    return 0;
  }
  const auto seen = static_cast<std::uint32_t>(known->held.size());
  const std::uint32_t reported = known->reported_load > known->released_since_report
                                     ? known->reported_load - known->released_since_report
                                     : 0;
  return std::max(reported, seen) + known->pending;
}

bool TeamKnowledge::plainly_free(std::size_t rap) const {
  const KnownRap* known = find(rap);
  if (known == nullptr) {
    return true;
  }
  const std::size_t capacity = team_ != nullptr ? team_->roster().raps()[rap].capacity : 1;
  return known->available && known->capabilities.empty() && estimated_load(rap) < capacity;
}

std::optional<std::size_t> TeamKnowledge::position(const WalkIndex& index, std::size_t rap) const {
  // Lists are sorted by the roster's capability (descending), then roster index: a binary
  // search by the RAP's own roster value finds it.
  const top::RapSpec& spec = team_->roster().raps()[rap];
  const double value = index.capability == kAllocationCapability
                           ? (spec.allocation_expert ? 1.0 : 0.0)
                           : spec.capability(index.capability);
  const auto& list = *index.list;
  auto it = std::lower_bound(list.begin(), list.end(), CapableRap{rap, value},
                             [](const CapableRap& a, const CapableRap& b) {
                               return a.capability > b.capability ||
                                      (a.capability == b.capability && a.rap < b.rap);
                             });
  if (it == list.end() || it->rap != rap) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(it - list.begin());
}

void TeamKnowledge::refresh(std::size_t rap) {
  auto it = known_.find(rap);
  if (it == known_.end()) {
    return;
  }
  KnownRap& known = it->second;
  if (known.capabilities.empty()) {
    rescored_.erase(rap);
  } else {
    rescored_.insert(rap);
  }
  const bool excluded = !plainly_free(rap);
  if (excluded == known.walk_excluded) {
    return;
  }
  known.walk_excluded = excluded;
  if (team_ == nullptr) {
    return;
  }
  for (auto& [list, index] : walk_) {
    if (auto pos = position(index, rap)) {
      if (excluded) {
        index.not_free.insert(*pos);
      } else {
        index.not_free.erase(*pos);
      }
    }
  }
}

const IntervalSet& TeamKnowledge::not_free_positions(const std::vector<CapableRap>& list,
                                                     std::string_view capability) const {
  auto [it, inserted] = walk_.try_emplace(&list, WalkIndex{&list, std::string(capability), {}});
  if (inserted) {
    for (std::size_t pos = 0; pos < list.size(); ++pos) {
      const KnownRap* known = find(list[pos].rap);
      if (known != nullptr && known->walk_excluded) {
        it->second.not_free.insert(pos);
      }
    }
  }
  return it->second.not_free;
}

void TeamKnowledge::apply(std::size_t rap, const CapabilityReport& report, TimePoint at) {
  KnownRap& known = known_[rap];
  if (known.reported && at < known.reported_at) {
    return;  // an older report overtaken by a newer one
  }
  known.reported = true;
  known.reported_at = at;
  known.reported_load = report.load;
  known.released_since_report = 0;
  known.available = report.available;
  for (const auto& reported : report.capabilities) {
    auto it = std::find_if(known.capabilities.begin(), known.capabilities.end(),
                           [&](const auto& entry) { return entry.first == reported.first; });
    if (it == known.capabilities.end()) {
      known.capabilities.push_back(reported);
    } else {
      it->second = reported.second;
    }
  }
  if (!report.state.empty()) {
    known.state = report.state;
  }
  refresh(rap);
}

void TeamKnowledge::note_holder(const RoleRef& role, std::size_t rap) {
  resolve_pass(role);
  known_[rap].held.insert(role);
  refresh(rap);
}

void TeamKnowledge::note_released(const RoleRef& role, std::size_t rap) {
  auto it = known_.find(rap);
  if (it != known_.end() && it->second.held.erase(role) > 0) {
    ++it->second.released_since_report;
    refresh(rap);
  }
}

void TeamKnowledge::note_pass(const RoleRef& role, std::size_t rap, TimePoint at) {
  resolve_pass(role);
  passes_.emplace(role, Pass{rap, at});
  ++known_[rap].pending;
  refresh(rap);
}

void TeamKnowledge::resolve_pass(const RoleRef& role) {
  auto it = passes_.find(role);
  if (it == passes_.end()) {
    return;
  }
  const std::size_t rap = it->second.rap;
  KnownRap& known = known_[rap];
  if (known.pending > 0) {
    --known.pending;
  }
  passes_.erase(it);
  refresh(rap);
}

std::vector<RoleRef> TeamKnowledge::passes_to(std::size_t rap) const {
  std::vector<RoleRef> out;
  for (const auto& [role, pass] : passes_) {
    if (pass.rap == rap) {
      out.push_back(role);
    }
  }
  return out;
}

void TeamKnowledge::expire_passes(TimePoint now, Duration timeout) {
  for (auto it = passes_.begin(); it != passes_.end();) {
    if (now - it->second.at > timeout) {
      const std::size_t rap = it->second.rap;
      KnownRap& known = known_[rap];
      if (known.pending > 0) {
        --known.pending;
      }
      it = passes_.erase(it);
      refresh(rap);
    } else {
      ++it;
    }
  }
}

}  // namespace rapteam::state
