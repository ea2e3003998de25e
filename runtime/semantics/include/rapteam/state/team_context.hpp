// What every proxy of a team shares, read-only: the plans, the roster, and indexes over them built
// once (which RAPs of a team have a capability, most capable first; the allocation experts; the
// fields plans bind). Ten thousand proxies share one of these rather than each copying the roster.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/top/plan_model.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::state {

struct CapableRap {
  std::size_t rap;    ///< index into Roster::raps()
  double capability;  ///< the roster's value, > 0
};

class TeamContext {
 public:
  TeamContext(std::shared_ptr<const top::PlanLibrary> plans,
              std::shared_ptr<const top::Roster> roster);

  const top::PlanLibrary& plans() const { return *plans_; }
  const top::Roster& roster() const { return *roster_; }

  /// RAPs of `team` whose roster capability `capability` is > 0, most capable first, ties in
  /// roster order. For kAllocationCapability: the team's allocation experts.
  const std::vector<CapableRap>& capable(std::string_view team, std::string_view capability) const;

  /// Templates that can be instantiated on their own (not sub-plan only), in library order.
  const std::vector<const top::PlanTemplate*>& top_level_templates() const { return top_level_; }
  /// The inputs that identify an instance of `plan`: its Input keys, or, for a sub-plan that has
  /// no preconditions of its own, the inputs of the plans that start it (it inherits the binding).
  const std::vector<std::string>& input_keys(const top::PlanTemplate& plan) const;
  /// The union of every template's input keys: the fields the blackboard indexes.
  const std::set<std::string, std::less<>>& input_fields() const { return input_fields_; }

 private:
  std::shared_ptr<const top::PlanLibrary> plans_;
  std::shared_ptr<const top::Roster> roster_;
  std::map<std::string, std::vector<CapableRap>, std::less<>> capable_;  // team + '\x1f' + cap
  std::vector<const top::PlanTemplate*> top_level_;
  std::set<std::string, std::less<>> input_fields_;
  std::map<const top::PlanTemplate*, std::vector<std::string>> inherited_inputs_;
};

}  // namespace rapteam::state
