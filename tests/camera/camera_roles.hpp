// The roles and belief fields the camera adapters' tests use (the recording context they run in
// is rapteam::testing::RecordingContext).
#pragma once

#include <limits>
#include <string>
#include <utility>

#include <rapteam/interfaces/rap_adapter.hpp>

namespace rapteam::camera_test {

/// A domain role needing `capability` of a plan bound to `binding`.
inline RoleInfo role_with(std::string capability, Binding binding,
                          std::string plan = "Watch Fire") {
  RoleInfo role;
  role.kind = RoleKind::Domain;
  role.name = capability;
  role.capability = capability;
  role.plan_template = plan;
  role.binding = std::move(binding);
  std::string key;
  for (const Field& f : role.binding) {
    key += (key.empty() ? "" : ",") + f.name + "=" + to_text(f.value);
  }
  role.role = RoleRef{plan + "[" + key + "]", capability};
  return role;
}

/// A real-valued field of a belief (integers converted), or NaN.
inline double real(const Belief& b, const std::string& field) {
  const Value* v = b.get(field);
  if (v == nullptr) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (const auto* d = std::get_if<double>(v)) {
    return *d;
  }
  if (const auto* i = std::get_if<std::int64_t>(v)) {
    return static_cast<double>(*i);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace rapteam::camera_test
