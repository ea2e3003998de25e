// One run of the rescue team on the simulated city (seed 003, sections 2 and 5): the simulator,
// one proxy per RAP (SimulatedTeam) with the unit adapters and the fire chief, stepped together.
// Each scenario step: every unit gets the order its adapter wants, the city advances one step,
// every unit's observation goes to its adapter (beliefs, capability reports, failures), and the
// proxies run for TeamParameters::step_seconds of simulated time. Deterministic for a scenario
// file (the city's seed and the team's seed), unless a person plays the chief.
#pragma once

#include <cstdint>
#include <functional>
#include <istream>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <rapteam/proxy/simulated_team.hpp>
#include <rapteam/rescue/simulation.hpp>
#include <rapteam/rescue_team/capability_model.hpp>
#include <rapteam/rescue_team/parameters.hpp>
#include <rapteam/rescue_team/role_journal.hpp>

namespace rapteam::web {
struct MessageLog;
}  // namespace rapteam::web

namespace rapteam::rescue_team {

class UnitAdapter;
class SimulatedChief;
class CrowdPriority;
class CityCamera;
class InteractiveRap;
class Headquarters;
class AlarmLine;
class WebChief;
struct WebChiefOptions;

struct TeamRunOptions {
  bool keep_role_events = true;  ///< every role event (false: counts only, for very large runs)
  bool record_units = true;      ///< every unit's position and water at every step
  /// Where a TerminalChief reads and writes (the chief mode "terminal" needs both).
  std::istream* terminal_in = nullptr;
  std::ostream* terminal_out = nullptr;
  /// Each proxy's journal (docs/journal.md); unset: none (SimulatedTeamOptions::journals).
  std::function<std::unique_ptr<proxy::EventJournal>(const top::RapSpec&)> journals;
  /// How a WebChief serves his console (the chief mode "web" needs it); his timeout comes from
  /// the chief's spec.
  const WebChiefOptions* web = nullptr;
};

/// The city and the team after one step.
struct StepSample {
  rescue::ScoreSample score;
  std::uint64_t messages = 0;     ///< sent so far
  std::uint64_t chief_roles = 0;  ///< role-allocation roles the chief has taken so far
  std::uint64_t chief_performed = 0;
};

struct UnitSample {
  int step = 0;
  rescue::UnitId unit = rescue::kNone;
  double x = 0.0;
  double y = 0.0;
  int water = 0;
  rescue::Activity activity = rescue::Activity::Idle;
  bool broken = false;
};

/// A building's fire state change (or ignition) in a step.
struct FireChange {
  int step = 0;
  rescue::BuildingId building = rescue::kNone;
  rescue::FireState from = rescue::FireState::Unburnt;
  rescue::FireState to = rescue::FireState::Unburnt;
};

/// What `rapteam run` prints and stores.
struct RunSummary {
  std::string scenario;
  std::uint64_t seed = 0;
  int steps = 0;
  int brigades = 0;
  int robots = 0;
  int paramedics = 0;
  std::string max_asked;         ///< as the team used it ("100%", "infinite")
  std::string chief;             ///< "simulated-b", ...
  double destroyed_share = 0.0;  ///< seed 003's score: share of the city destroyed (higher worse)
  double robocup_score = 0.0;
  int civilians = 0;
  int civilians_alive = 0;
  int civilians_rescued = 0;  ///< "civilians saved"
  std::uint64_t plans_created = 0;
  std::uint64_t roles_created = 0;     ///< domain roles of every plan instance
  std::uint64_t roles_allocated = 0;   ///< distinct domain roles a RAP was told to start
  std::uint64_t chief_roles = 0;       ///< role-allocation roles the fire chief took (Table 2)
  std::uint64_t chief_performed = 0;   ///< allocations he performed (Table 2 "tasks performed")
  double chief_performed_share = 0.0;  ///< performed / roles, in [0, 1]
  std::uint64_t chief_reassigned = 0;  ///< of those, busy brigades he moved to another fire
  std::uint64_t escalations = 0;
  std::uint64_t allocation_passes = 0;
  std::uint64_t messages = 0;
  std::map<std::string, std::uint64_t> messages_by_type;
  double messages_per_allocated_role = 0.0;
  /// With a crowd (TeamParameters::crowd): its rounds, decisions and every voter's leadership
  /// scores (seed 000's low-pass, seed 001's moving average), best first.
  struct CrowdScore {
    std::string voter;
    double low_pass = 0.0;
    double moving_average = 0.0;
    std::uint64_t images_voted = 0;
  };
  bool crowd = false;
  std::uint64_t crowd_rounds = 0;
  std::uint64_t crowd_decisions = 0;
  std::vector<CrowdScore> crowd_scores;
};

class TeamRun {
 public:
  /// Builds the city, the roster (make_roster_xml) and the team, starts every proxy and lets
  /// them take in the first observations. Throws std::invalid_argument for a scenario the
  /// simulator rejects, or a terminal chief without terminal streams.
  explicit TeamRun(ScenarioFile file, TeamRunOptions options = {});
  ~TeamRun();
  TeamRun(const TeamRun&) = delete;
  TeamRun& operator=(const TeamRun&) = delete;

  /// One scenario step (see the file comment).
  void step();
  /// Steps to the end; `progress(done, total)` after each step.
  void run_to_end(const std::function<void(int, int)>& progress = {});
  /// The chief at a web page, if he plays the run (ChiefMode::Web): his console, his count of
  /// tasks taken back. Null otherwise.
  WebChief* web_chief() { return web_chief_; }
  bool finished() const { return sim_->finished(); }

  const rescue::Simulation& simulation() const { return *sim_; }
  rescue::Simulation& simulation() { return *sim_; }
  proxy::SimulatedTeam& team() { return *team_; }
  const proxy::SimulatedTeam& team() const { return *team_; }
  const RoleJournal& journal() const { return journal_; }
  const ScenarioFile& file() const { return file_; }
  const RescueCapabilityModel& capability_model() const { return *capabilities_; }

  const std::vector<StepSample>& step_samples() const { return samples_; }
  const std::vector<UnitSample>& unit_samples() const { return unit_samples_; }
  const std::vector<FireChange>& fire_changes() const { return fire_changes_; }

  /// The adapter of a unit ("brigade-2"), or null.
  UnitAdapter* adapter(std::string_view unit);
  /// The crowd that determines priorities (TeamParameters::crowd), or null.
  const CrowdPriority* crowd() const { return crowd_.get(); }
  /// The camera over the city (TeamParameters::camera), or null.
  const CityCamera* camera() const { return camera_.get(); }

  RunSummary summary() const;

  /// What the run used, as text, to store beside its results.
  std::string scenario_xml() const;
  const std::string& roster_xml() const { return roster_xml_; }
  std::string plans_xml() const;

 private:
  void sense_all();
  void record();
  void queue_alarms();
  void sound_alarms();
  void report_intel();

  ScenarioFile file_;
  TeamRunOptions options_;
  std::unique_ptr<rescue::Simulation> sim_;
  RoleJournal journal_;
  std::shared_ptr<RescueCapabilityModel> capabilities_;
  std::string roster_xml_;
  std::vector<UnitAdapter*> units_;  // by UnitId, owned by their proxies
  InteractiveRap* interactive_ = nullptr;
  WebChief* web_chief_ = nullptr;  // owned by his proxy
  std::unique_ptr<web::MessageLog> messages_;
  SimulatedChief* simulated_chief_ = nullptr;  // owned by his proxy
  std::unique_ptr<CrowdPriority> crowd_;       // before team_: outlives the crowd RAP it listens to
  std::unique_ptr<CityCamera> camera_;         // before team_: the chief's requests outlive him
  std::unique_ptr<Headquarters> headquarters_;
  std::unique_ptr<proxy::SimulatedTeam> team_;
  rescue::Observation seen_;
  std::vector<StepSample> samples_;
  std::vector<UnitSample> unit_samples_;
  std::vector<FireChange> fire_changes_;
  bool has_chief_ = false;
  std::unique_ptr<AlarmLine> alarms_;  // with a chief
};

}  // namespace rapteam::rescue_team
