// RAP adapters for the units on the ground (seed 003, Figure 1): fire brigades (agents), search
// robots and paramedics. Each turns its unit's observation after a step into beliefs and a
// capability report for its proxy, and the roles its proxy gives it into the unit's next order.
// An adapter never reads the simulator's global state for its decisions: only its unit's
// Observation, the city map, and what the proxy tells it.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/rescue/simulation.hpp>
#include <rapteam/rescue_team/parameters.hpp>
#include <rapteam/rescue_team/role_journal.hpp>

namespace rapteam::rescue_team {

/// What every unit adapter shares: the link to the proxy, the role it was told to start, failure.
class UnitAdapter : public RapAdapter {
 public:
  UnitAdapter(const rescue::Simulation& sim, rescue::UnitId unit, RoleJournal& journal);

  void attach(RapContext& context) override { context_ = &context; }
  /// Agents are autonomous in the generated rosters, so offers reach them only from a roster that
  /// says Policy="ask": a unit takes a role it can do while it has none.
  void offer(OfferId offer, const RoleInfo& role) override;
  void assigned(const RoleInfo& role) override;
  void revoked(const RoleInfo& role, RevokeReason reason) override;

  /// After each step: the unit's observation becomes beliefs, a state report, a failure.
  virtual void sense(const rescue::Observation& seen) = 0;
  /// The order the unit carries out in the next step (the same order again keeps its progress).
  virtual rescue::Order next_order() = 0;

  rescue::UnitId unit() const { return unit_; }
  /// The domain role the unit is working on, if any.
  const std::optional<RoleInfo>& role() const { return role_; }

 protected:
  /// Reports failure once when the unit broke down; true while it is broken.
  bool check_broken(const rescue::Observation& seen);
  /// True once per new outcome of the unit's orders.
  bool new_outcome(const rescue::Observation& seen);
  void give_up(const std::string& reason);
  void post(Belief belief);

  const rescue::Simulation& sim_;
  rescue::UnitId unit_;
  RoleJournal& journal_;
  RapContext* context_ = nullptr;
  std::optional<RoleInfo> role_;
  bool failed_ = false;
  int last_outcome_step_ = -1;
};

/// A fire brigade: reports the fires it sees (the nearest few) and the fires it sees are out, its
/// position and water; fights the fire of its role; refills when its tank runs dry (giving the
/// role up, so that a brigade with water takes over); a role it takes with an empty tank it keeps,
/// refilling first and coming after (its capability counted the empty tank, capability_model.hpp);
/// patrols its strip of the city otherwise, to find fires ("the fire brigades can search the
/// city", seed 003 section 2).
class BrigadeAdapter final : public UnitAdapter {
 public:
  /// `patrol`: buildings whose entrances it visits in turn while it has nothing to do.
  BrigadeAdapter(const rescue::Simulation& sim, rescue::UnitId unit, RoleJournal& journal,
                 const TeamParameters& params, std::vector<rescue::BuildingId> patrol);
  void sense(const rescue::Observation& seen) override;
  rescue::Order next_order() override;

 private:
  void report_fire(rescue::BuildingId building, bool extinguished);

  const TeamParameters& params_;
  std::vector<rescue::BuildingId> patrol_;
  std::size_t next_waypoint_ = 0;
  std::set<rescue::BuildingId> burning_;  // fires reported as burning and not yet seen out
  bool refilling_ = false;
  bool refill_first_ = false;  // holds a role taken with an empty tank: refills, then goes
  int water_ = 0;
  int tank_ = 0;
};

/// A search robot: proposes the nearest damaged building it has not searched (posting a Building
/// belief starts a Search Building plan), searches the building of its role, reports the civilians
/// it finds (starting Rescue Civilian plans), and stays with a civilian while its Robot role lasts.
class RobotAdapter final : public UnitAdapter {
 public:
  RobotAdapter(const rescue::Simulation& sim, rescue::UnitId unit, RoleJournal& journal);
  void sense(const rescue::Observation& seen) override;
  rescue::Order next_order() override;

 private:
  std::optional<rescue::BuildingId> nearest_unsearched(const rescue::Observation& seen) const;

  std::vector<rescue::BuildingId> damaged_;  // buildings the earthquake damaged (the damage map)
  std::set<rescue::BuildingId> done_;        // searched, unsafe, or proposed in vain
  std::set<rescue::CivilianId> reported_;    // civilians it started a rescue for
  std::optional<rescue::BuildingId> proposed_;
  int proposed_at_ = 0;
};

/// A paramedic: treats the civilian of its role (with a robot at the building: the simulator
/// frees a civilian only then) and reports whether the civilian was freed or died.
class ParamedicAdapter final : public UnitAdapter {
 public:
  ParamedicAdapter(const rescue::Simulation& sim, rescue::UnitId unit, RoleJournal& journal);
  void sense(const rescue::Observation& seen) override;
  rescue::Order next_order() override;
};

/// The Civilian belief a unit posts about a civilian it sees.
Belief civilian_belief(rescue::CivilianId civilian, bool rescued, bool alive);

}  // namespace rapteam::rescue_team
