// Headquarters and the fire chief's knowledge (seed 003, section 4.2: "a fire chief is at
// headquarters collecting information from a variety of sources"; section 2: "civilians can be
// trapped in buildings, making the priority of fighting fire in those buildings much higher").
//
// Headquarters hears of the city what the brigades do not: which buildings hold trapped
// civilians, and the value of a building reported burning (the city register). Each report is
// an `Intel` belief observed by the chief's RAP `delay_steps` after the fact; nothing reaches any
// other proxy. The chief reads his knowledge only from his own proxy's blackboard
// (chief_intel), never from the simulator, and derives each fire's priority p_r from it
// (derived_priority, docs/rescue.md "The seed's experiment in the seed's regime").
#pragma once

#include <map>
#include <optional>
#include <vector>

#include <rapteam/core/belief.hpp>
#include <rapteam/proxy/proxy.hpp>
#include <rapteam/rescue/simulation.hpp>
#include <rapteam/rescue_team/parameters.hpp>

namespace rapteam::rescue_team {

/// The belief class of headquarters' reports: fields location ("b12"), trapped (civilians alive
/// and trapped in it), value (floor area x importance, m2). No plan starts from it.
inline constexpr std::string_view kIntelClass = "Intel";

/// What the chief knows of one building, as his proxy holds it.
struct BuildingIntel {
  bool known = false;  ///< headquarters reported on it
  int trapped = 0;
  double value = 0.0;
  std::optional<int> fieryness;          ///< with a camera: the state he last saw (1-3 burning)
  std::optional<double> crowd_priority;  ///< with a crowd: the crowd's Priority belief
};

[[nodiscard]] Belief intel_belief(rescue::BuildingId building, int trapped, double value);

/// A belief's numeric field (a double, or an integer as a double); nullopt if absent or not a
/// number.
std::optional<double> belief_number(const Belief& belief, std::string_view field);

/// The chief's knowledge of `building` at his proxy: Intel, FireSeverity and the crowd's Priority
/// beliefs.
BuildingIntel chief_intel(const proxy::Proxy& chief, rescue::BuildingId building);

/// p_r (seed 003, 4.1.2) from what the chief knows: docs/rescue.md gives the rule; a building he
/// knows nothing of keeps `unknown` (the plan's priority).
double derived_priority(const BuildingIntel& intel, const PriorityRule& rule, double unknown = 0.5);

/// The Priority belief about a Fight Fire plan's binding (location = building) with `priority`.
[[nodiscard]] Belief chief_priority_belief(rescue::BuildingId building, double priority);

/// Headquarters: after every step, collects what changed (trapped civilians per building,
/// buildings that caught fire) and hands the reports back once they are `delay_steps` old.
class Headquarters {
 public:
  Headquarters(const rescue::Simulation& sim, int delay_steps);
  /// Call after the city advanced (and once before the first step, with step 0).
  void collect(int step);
  /// The reports due at `step` (each once).
  std::vector<Belief> due(int step);

 private:
  struct Report {
    int due_step = 0;
    Belief belief;
  };
  void report(int step, rescue::BuildingId building);

  const rescue::Simulation& sim_;
  int delay_steps_;
  std::map<rescue::BuildingId, int> trapped_;  // as last reported
  std::vector<char> burning_reported_;         // by building
  std::vector<Report> reports_;                // in due order
  std::size_t next_ = 0;
};

/// The public's calls to headquarters: a building that catches fire, or stops burning, is heard
/// of `delay_steps` later, not from a brigade's sighting (the in-process run and the simulator
/// of `rapteam sim` both use it; only a team with a fire chief has headquarters).
class AlarmLine {
 public:
  explicit AlarmLine(int delay_steps) : delay_steps_(delay_steps) {}
  /// After a step: the calls its events cause.
  void hear(const rescue::Simulation& sim);
  struct Call {
    rescue::BuildingId building = rescue::kNone;
    bool out = false;  ///< it stopped burning (else it caught fire)
  };
  /// The calls due now (each once) that are still true: one about a building that changed back
  /// meanwhile is dropped, as the newer call says so.
  std::vector<Call> due(const rescue::Simulation& sim);

 private:
  struct Pending {
    int due_step = 0;
    Call call;
  };
  int delay_steps_;
  std::vector<Pending> pending_;  // in due order
  std::size_t next_ = 0;
};

}  // namespace rapteam::rescue_team
