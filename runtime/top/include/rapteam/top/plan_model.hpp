// The Team-Oriented Program model: plan templates as loaded from XML (seed 003, section 3, Figure
// 2, plus the additions documented in docs/top-language.md). Built once by the loader, validated,
// and read-only afterwards; plan *instances* are run-time state and live in the State component.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/source_location.hpp>
#include <rapteam/core/termination.hpp>
#include <rapteam/core/time.hpp>

namespace rapteam::top {

/// One Key of a condition. Figure 2 writes three forms, all accepted:
///   <Key Name="location" Type="Input"/>       binds the plan's input `location` (Input)
///   <Key Name="extinguished" Value="False"/>  requires the field to equal False (Equals)
///   <Key Name="extinguished" Type="True"/>    the same test written through Type (Equals "True")
struct Key {
  enum class Kind { Input, Equals };
  std::string name;
  Kind kind = Kind::Equals;
  std::string value;  ///< the literal as written, for Equals; compared by the belief field's type
  SourceLocation where;
};

/// An AND of keys. Every key must hold on beliefs about the plan's binding. `belief_class`, when
/// set (attribute Class), restricts the keys to beliefs of that class.
struct Condition {
  std::string belief_class;
  std::vector<Key> keys;
  SourceLocation where;
};

/// How a joint commitment ends; carried in messages, hence defined in interfaces/.
using rapteam::Termination;
using rapteam::to_string;

/// <Postcondition Type="achieved|unachievable|irrelevant">: an AND group; several postconditions
/// of any types are alternatives, the first that holds ends the plan with its type.
struct Postcondition {
  Termination type = Termination::Achieved;
  Condition condition;
};

/// <Role Name="FightFire" Label="Primary" Capability="FightFire" Priority="0.5"/>.
struct RoleSpec {
  std::string name;        ///< what the role is (several roles may share it)
  std::string label;       ///< which one it is within the plan; unique; defaults to `name`
  std::string capability;  ///< the capability a RAP needs; defaults to `name`
  double priority = 0.5;   ///< p_r in [0, 1] (seed 003, 4.1.2); the default when unstated
  SourceLocation where;
};

/// <Constraint Type="AND|XOR|Sequence" Roles="Primary Secondary"/>, over role labels.
///   AND:      the roles start together: no RAP is told to start until all are assigned.
///   XOR:      exactly one of the roles is filled; once one is assigned the others are withdrawn.
///   Sequence: each role is allocated only after the one before it reports done.
struct RoleConstraint {
  enum class Kind { And, Xor, Sequence };
  Kind kind = Kind::And;
  std::vector<std::size_t> roles;  ///< indexes into PlanTemplate::roles, in the written order
  SourceLocation where;
};

/// <SubPlan Name="Search Building"/>: the named template is instantiated as a child of this plan,
/// with this plan's binding restricted to the child's input keys, when its own preconditions hold
/// (at once if it has none). A sub-plan ends with its parent.
struct SubPlanRef {
  std::string template_name;
  SourceLocation where;
};

/// What happens when a plan outlives its <TimeLimit>: the question goes to a meta-reasoning role
/// (an allocation expert decides to continue or end it); if nobody answers within the limit
/// again, the default below is applied.
enum class TimeoutDefault { Unachievable, Irrelevant, Continue };

struct TimeLimit {
  Duration limit{};
  TimeoutDefault otherwise = TimeoutDefault::Unachievable;
  SourceLocation where;
};

/// <TeamPlanTemplate Name="Fight Fire">, as in seed 003 Figure 2 and its additions.
struct PlanTemplate {
  std::string name;
  std::string team;                      ///< <Team><Id Name="Response Team"/></Team>
  SourceLocation team_where;             ///< where the team is named (the Id's Name value)
  std::vector<Condition> preconditions;  ///< an OR of AND groups (one per <Precondition>)
  std::vector<std::string> input_keys;   ///< sorted; every precondition group binds the same
  std::vector<Postcondition> postconditions;
  std::vector<RoleSpec> roles;
  std::vector<RoleConstraint> constraints;
  std::vector<SubPlanRef> subplans;
  std::optional<TimeLimit> time_limit;
  bool subplan_only = false;  ///< referenced as a sub-plan somewhere: never instantiated alone
  SourceLocation where;

  /// The index of the role with this label, if any.
  std::optional<std::size_t> role_index(std::string_view label) const;
};

/// Every plan template of a team program, by name. Immutable once loaded; templates are looked up
/// by name and referenced by pointer, and the pointers stay valid for the library's lifetime.
class PlanLibrary {
 public:
  PlanLibrary() = default;
  /// Takes templates that have already been checked (by the loader, or by a test that built them).
  explicit PlanLibrary(std::vector<PlanTemplate> templates);

  const PlanTemplate* find(std::string_view name) const;
  const std::vector<PlanTemplate>& templates() const { return templates_; }
  bool empty() const { return templates_.empty(); }

 private:
  std::vector<PlanTemplate> templates_;
  std::map<std::string, std::size_t, std::less<>> by_name_;
};

}  // namespace rapteam::top
