// The capability model (seed 003, section 4.1.1): c_i(state, role) in [0, 1], a RAP's ability to
// succeed at a role given what this proxy knows of the RAP's state. A plug-in point: the default
// reads the roster and any capability the RAP reported since; a domain supplies its own (a fire
// brigade's capability falls with its distance to the fire and with an empty tank).
#pragma once

#include <string_view>
#include <vector>

#include <rapteam/core/belief.hpp>
#include <rapteam/state/blackboard.hpp>
#include <rapteam/state/plan_instance.hpp>
#include <rapteam/state/team_knowledge.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::allocation {

struct CapabilityQuery {
  const top::RapSpec& rap;           ///< whose capability
  const state::KnownRap* known;      ///< what this proxy knows of it beyond the roster (or null)
  std::string_view capability;       ///< the capability the role needs
  const state::PlanInstance& plan;   ///< the plan the role belongs to (its binding, e.g. location)
  const state::Blackboard& beliefs;  ///< this proxy's beliefs about the world
};

class CapabilityModel {
 public:
  virtual ~CapabilityModel() = default;
  /// c_i(state, role), in [0, 1]; 0 means "cannot do it at all".
  virtual double capability(const CapabilityQuery& query) const = 0;
  /// True when the value depends only on the RAP and the capability name, not on the plan
  /// instance; select() can then walk a shared, pre-sorted list instead of scoring every RAP.
  virtual bool per_capability_only() const { return true; }
};

/// The default: the RAP's last reported value for the capability, else the roster's.
class RosterCapabilityModel final : public CapabilityModel {
 public:
  double capability(const CapabilityQuery& query) const override;
};

}  // namespace rapteam::allocation
