// The roles the sdv adapters' tests offer (the recording context they run in is
// rapteam::testing::RecordingContext).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <rapteam/interfaces/rap_adapter.hpp>

namespace rapteam::sdv_test {

/// A domain role needing `capability`, of plan `plan` with binding step = `step`.
inline RoleInfo decision_role(std::string capability, std::int64_t step = 1,
                              std::string plan = "Decide Direction") {
  RoleInfo role;
  role.kind = RoleKind::Domain;
  role.name = capability;
  role.capability = capability;
  role.plan_template = plan;
  role.binding = {Field{"step", Value(step)}};
  role.role = RoleRef{plan + "[step=" + std::to_string(step) + "]", capability};
  return role;
}

}  // namespace rapteam::sdv_test
