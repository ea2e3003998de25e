// Private to runtime/top: the checks that need every template at once (the second phase of
// loading): unique names, known sub-plans, no sub-plan cycles, sub-plan inputs, and that every
// plan can start.
#pragma once

#include <vector>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/top/plan_model.hpp>

namespace rapteam::top::detail {

/// Checks `templates` (in load order) together and sets PlanTemplate::subplan_only. When
/// `complete` is false some file failed to load, so a reference to a plan that is not here may be
/// to one of its plans: such references (and plans only they could start) are not reported.
void check_library(std::vector<PlanTemplate>& templates, bool complete,
                   std::vector<Diagnostic>& errors);

}  // namespace rapteam::top::detail
