// Private to runtime/top: from a validated plans document to PlanTemplates, with every check that
// needs only the template itself (keys, inputs, role labels, constraints, time limit).
#pragma once

#include <string>
#include <vector>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/top/plan_model.hpp>
#include <rapteam/xml/document.hpp>

namespace rapteam::top::detail {

/// The templates of one document (root <TeamPlanTemplate> or <TeamPlans>); mistakes go to
/// `errors`.
std::vector<PlanTemplate> read_plans(const xml::Document& document,
                                     std::vector<Diagnostic>& errors);

/// "location, room" or "no inputs": for messages about input keys.
std::string describe_inputs(const std::vector<std::string>& keys);

}  // namespace rapteam::top::detail
