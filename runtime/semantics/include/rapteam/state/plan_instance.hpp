// Plan instances: the run-time state of team plans (the TOP model itself is read-only). One
// instance exists per template and binding; its identity is derived from both, so proxies that
// instantiate the same plan independently agree on which plan it is (seed 003, section 3).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <rapteam/core/termination.hpp>
#include <rapteam/interfaces/executor.hpp>
#include <rapteam/interfaces/message.hpp>
#include <rapteam/top/plan_model.hpp>

namespace rapteam::state {

/// "Fight Fire[location=b3]": the template's name and its inputs sorted by name; incarnations after
/// the first (the same fire burning again after its plan ended) get "#2", "#3", ...
std::string plan_instance_id(std::string_view template_name, const Binding& binding,
                             std::uint32_t incarnation = 1);

struct RoleState {
  enum class Status {
    Waiting,    ///< not to be allocated yet: a Sequence predecessor is not done
    Open,       ///< needs a RAP
    Assigned,   ///< `holder` has it
    Done,       ///< its holder finished it
    Withdrawn,  ///< an XOR sibling was filled instead
  };
  Status status = Status::Open;
  RapId holder;
  TimePoint assigned_at{};  ///< when the holder took it; the earlier of two claims wins
  double progress = 0.0;
  bool started = false;  ///< (own RAP) told to start; AND-constrained roles wait for partners
  bool paused = false;   ///< (own RAP) told to stop until an AND partner has a holder again
};

std::string_view to_string(RoleState::Status s);

struct PlanInstance {
  std::string id;
  const top::PlanTemplate* plan = nullptr;
  Binding binding;
  std::uint32_t incarnation = 1;
  std::string parent;
  std::vector<std::string> children;
  std::set<RapId> members;  ///< known members of the joint commitment (sorted: deterministic)
  bool member = false;      ///< whether this proxy takes part (and must be told when it ends)
  bool instantiated_here = false;
  /// The teammate this proxy first heard of the plan from (its instantiator, when the plan was
  /// announced); empty if it was instantiated here. It hears who holds the plan's roles
  /// (Semantics::needs_holder).
  RapId known_from;
  std::optional<Termination> ended;    ///< set once the joint commitment ended
  std::uint64_t ended_at_version = 0;  ///< the blackboard version when it ended
  TimePoint started_at{};
  std::vector<RoleState> roles;  ///< parallel to plan->roles, plus the time-limit role if any
  Executor::TimerId time_limit_timer = 0;

  bool active() const { return !ended.has_value(); }
  const RoleState& role(std::size_t index) const { return roles[index]; }
  /// The index of the role with this label (the template's roles, then the time-limit role).
  std::optional<std::size_t> role_index(std::string_view label) const;
  const std::string& label(std::size_t index) const;
  PlanDescriptor descriptor() const;
};

/// The label of the meta-reasoning role a time-limited plan gets when its time runs out.
inline constexpr std::string_view kTimeLimitRole = "#time-limit";
/// The capability a meta-reasoning or role-allocation role needs: allocation experts have it.
inline constexpr std::string_view kAllocationCapability = "#role-allocation";

/// Every plan instance a proxy knows, active or ended (ended ones answer late messages).
/// Instances are never removed, so a pointer to one stays valid for the table's life.
class PlanTable {
 public:
  PlanTable() = default;
  // The id index points into the table's own entries: a copy would point into the original.
  PlanTable(const PlanTable&) = delete;
  PlanTable& operator=(const PlanTable&) = delete;

  PlanInstance* find(std::string_view id);
  const PlanInstance* find(std::string_view id) const;
  /// The active instance for a template and binding, if any.
  PlanInstance* active_for(std::string_view template_name, const Binding& binding);
  /// The incarnation the next instance for this template and binding gets.
  std::uint32_t next_incarnation(std::string_view template_name, const Binding& binding) const;

  PlanInstance& add(PlanInstance instance);
  /// Records that an instance ended, so that active_for() no longer finds it.
  void mark_ended(const PlanInstance& instance);

  /// Records that a plan this proxy never knew has ended (a teammate said so), so that late
  /// messages about it do not bring it back.
  void mark_ended_elsewhere(std::string_view id, Termination how);
  /// How a plan ended, whether this proxy knew it or only heard of its end.
  std::optional<Termination> ended(std::string_view id) const;

  const std::map<std::string, PlanInstance, std::less<>>& all() const { return plans_; }
  std::size_t active_count() const { return active_.size(); }

 private:
  static std::string base_key(std::string_view template_name, const Binding& binding);

  std::map<std::string, PlanInstance, std::less<>> plans_;
  // find() by id in O(1): every message names its plan, and ids share long prefixes
  // ("Fight Fire[location=b..."), which makes the ordered map's comparisons costly in a team
  // that knows thousands of plans. The views point at plans_'s keys.
  std::unordered_map<std::string_view, PlanInstance*> by_id_;
  std::map<std::string, std::string, std::less<>> active_;          // base key -> instance id
  std::map<std::string, std::uint32_t, std::less<>> incarnations_;  // base key -> last used
  std::map<std::string, Termination, std::less<>> ended_elsewhere_;
};

}  // namespace rapteam::state
