// A role's priority set at run time (seed 003, section 4.1.2, "determine priority"): a belief of
// class Priority about a plan's binding - its identity and fields are the binding's, as for any
// belief a precondition matches - with a numeric `priority` field overrides the priority the plan
// gives its domain roles, wherever a proxy weighs them (accept autonomously?, the value of a held
// role, the RoleInfo a RAP is given). Values are clamped to [0, 1]; a belief without a numeric
// `priority` field changes nothing. The coordination role that decides priorities (a fire chief,
// a crowd) posts such beliefs; docs/top-language.md, "Priority beliefs".
#pragma once

#include <string_view>

namespace rapteam::proxy {

/// The belief class whose beliefs override a plan's role priority.
inline constexpr std::string_view kPriorityClass = "Priority";
/// The field of a Priority belief that holds the priority, a number in [0, 1].
inline constexpr std::string_view kPriorityField = "priority";

}  // namespace rapteam::proxy
