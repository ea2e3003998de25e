// The "determine priority" coordination role of the rescue team (seed 003, section 4.1.2; issue 4),
// filled by a crowd: simulated people, one crowd RAP (rapteam::sdv_adapter), vote on the city
// map; the fires inside the majority consensus region get a higher priority. A fire's priority is
// a Priority belief about its Fight Fire binding (location = "b12"), which overrides the plan's
// priority wherever a proxy weighs the role ("accept autonomously?": swap a held role for a more
// valuable one; an expert's assignment releases the least valuable role). Proxies exchange no
// beliefs other than a plan's, so the decision reaches every proxy as headquarters' alarms do:
// each one senses it (docs/sdv.md, "Determine priority").
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include <rapteam/core/belief.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/proxy/simulated_team.hpp>
#include <rapteam/rescue/simulation.hpp>
#include <rapteam/rescue_team/parameters.hpp>
#include <rapteam/semantics/priority.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::sdv_adapter {
class CrowdRap;
class SimulatedCrowd;
struct Decision;
}  // namespace rapteam::sdv_adapter

namespace rapteam::rescue_team {

/// The class of the beliefs that set a fire's priority, the runtime's Priority beliefs
/// (rapteam/semantics/priority.hpp): identity and `location` the building key, `priority`
/// (proxy::kPriorityField) in [0, 1], `in_consensus` whether the latest consensus holds it.
inline constexpr std::string_view kPriorityClass = proxy::kPriorityClass;
/// The belief that starts a Determine Priority plan (`round` = 1, 2, ..., `decided` = false).
inline constexpr std::string_view kPriorityRoundClass = "PriorityRound";

class CrowdPriority {
 public:
  /// `sim` must outlive this. `base_priority`: the Fight Fire roles' own priority, which a fire
  /// gets back when a later consensus no longer holds it. `seed`: the simulated people's.
  CrowdPriority(const rescue::Simulation& sim, CrowdParams params, double base_priority,
                std::uint64_t seed);
  ~CrowdPriority();
  CrowdPriority(const CrowdPriority&) = delete;
  CrowdPriority& operator=(const CrowdPriority&) = delete;

  /// The crowd RAP for the roster's crowd entry (what the adapter factory returns for it). Its
  /// voting image is the city map, in metres (x east, y as the city's); its candidates are the
  /// buildings burning when a period closes. Throws as sdv_adapter::crowd_rap_options does.
  std::unique_ptr<RapAdapter> make_adapter(const top::RapSpec& spec);
  /// Once the team is built and started: the simulated people start voting, and decisions are
  /// relayed to every proxy of `team`. Does nothing if make_adapter was never called.
  void attach(proxy::SimulatedTeam& team);
  /// After scenario step `step`: if fires burn and no round opened in the last
  /// CrowdParams::every_steps steps, headquarters opens one (a PriorityRound belief sensed by
  /// the crowd's proxy).
  void after_step(int step);

  /// Rounds opened, and rounds the crowd decided.
  std::uint64_t rounds() const { return rounds_; }
  std::uint64_t decisions() const { return decided_; }
  /// The buildings the latest decision raised.
  const std::set<rescue::BuildingId>& raised() const { return raised_; }
  /// The crowd RAP, once made.
  sdv_adapter::CrowdRap* rap() const { return rap_; }

 private:
  class Relay;
  std::vector<Belief> beliefs_for(const sdv_adapter::Decision& decision);
  void relay(const sdv_adapter::Decision& decision);
  std::optional<rescue::BuildingId> most_at_stake() const;

  const rescue::Simulation& sim_;
  CrowdParams params_;
  double base_priority_;
  std::uint64_t seed_;
  sdv_adapter::CrowdRap* rap_ = nullptr;  // owned by its proxy
  proxy::SimulatedTeam* team_ = nullptr;
  std::unique_ptr<Relay> relay_;
  std::unique_ptr<sdv_adapter::SimulatedCrowd> people_;
  std::set<rescue::BuildingId> raised_;
  std::vector<Belief> to_relay_;  // the Priority beliefs of the decision being posted
  std::optional<int> last_round_step_;
  std::uint64_t rounds_ = 0;
  std::uint64_t decided_ = 0;
};

}  // namespace rapteam::rescue_team
