// The city simulator of `rapteam sim` (issue 13): the rescue run of TeamRun with the proxies in
// other processes. The simulator keeps the city and, for each RAP of the roster, the adapter an
// in-process run attaches to its proxy (brigades, robots, paramedics, the simulated chief), and
// connects each to its proxy as a remote RAP (RemoteContext, the RAP protocol). Steps are paced
// on the real clock: step k is taken, its observations sent, and then the team has until the
// step's deadline (the start + k x step_real_s) to act; what reached the adapters by then are
// the units' orders for the next step (a unit whose role came later keeps its order a step
// longer). A step whose observations could not all be sent before its deadline (a slow machine)
// goes on at once and is counted late. docs/rescue.md, "The team as many processes".
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <rapteam/rescue/simulation.hpp>
#include <rapteam/rescue_team/headquarters.hpp>
#include <rapteam/rescue_team/parameters.hpp>
#include <rapteam/rescue_team/role_journal.hpp>
#include <rapteam/rescue_team/run_record.hpp>

namespace rapteam::rescue_team {
class UnitAdapter;
class SimulatedChief;
class Headquarters;
}  // namespace rapteam::rescue_team

namespace rapteam::rescue_team::remote {

class RemoteContext;

/// Where a RAP's proxy serves it (its roster <RemoteRap>) and its key.
struct RemoteRapAddress {
  std::string host = "127.0.0.1";
  std::uint16_t port = 0;
  std::string key;
};

struct SimDriverOptions {
  /// Wall-clock seconds per scenario step (`rapteam sim --step-seconds`).
  double step_real_s = 0.05;
  /// Every RAP of the team's roster (make_roster of the scenario): its proxy's address.
  std::map<std::string, RemoteRapAddress> raps;
  /// How long to keep trying to reach a proxy that does not listen yet.
  std::chrono::milliseconds connect_timeout{30000};
  /// Runs the tasks of the team clock (the Executor given) that are due; called often.
  std::function<void()> run_timers;
};

/// Thrown for a scenario this driver cannot run across processes (a crowd, a camera, a chief at
/// a terminal or a web page), or a proxy it cannot reach in time.
class SimDriverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SimDriver {
 public:
  /// Builds the city and the adapters and connects every RAP to its proxy; `clock` is the team's
  /// clock in this process (the same epoch and rate as the proxies'). Throws SimDriverError.
  SimDriver(ScenarioFile file, Executor& clock, SimDriverOptions options);
  ~SimDriver();
  SimDriver(const SimDriver&) = delete;
  SimDriver& operator=(const SimDriver&) = delete;

  /// One paced step (see the file comment).
  void step();
  /// Steps to the end; `progress(done, total)` after each.
  void run_to_end(const std::function<void(int, int)>& progress = {});
  bool finished() const { return sim_->finished(); }
  const rescue::Simulation& simulation() const { return *sim_; }

  /// Steps whose observations were sent only after their deadline had passed.
  int late_steps() const { return late_; }
  /// Requests sent to the proxies, and those they refused (see RemoteContext::refused).
  std::uint64_t requests() const;
  std::uint64_t refused() const;
  /// Of the chief's tasks, the busy brigades he moved to another fire.
  std::uint64_t chief_reassigned() const;

  /// What the simulator knows of the run: the city's figures, every step, unit and fire change,
  /// the role journal; the proxies' figures (messages, plans, the chief's counters) left at 0
  /// for whoever gathers them (`rapteam run --processes`).
  RunRecord record() const;

 private:
  void connect(const std::string& rap, RapAdapter& adapter);
  void sense_all();
  void record_step();
  void queue_alarms();
  void sound_alarms();
  void report_intel();
  void observe_as_chief(Belief belief);
  void wait_until(std::chrono::steady_clock::time_point deadline);
  double team_seconds() const;

  ScenarioFile file_;
  Executor& clock_;
  SimDriverOptions options_;
  std::unique_ptr<rescue::Simulation> sim_;
  RoleJournal journal_;
  std::string roster_xml_;
  std::vector<std::unique_ptr<UnitAdapter>> units_;  // by UnitId
  std::unique_ptr<SimulatedChief> chief_;
  std::map<std::string, Belief> chief_intel_;  // Intel beliefs his proxy was told, by building key
  std::unique_ptr<Headquarters> headquarters_;
  std::vector<std::unique_ptr<RemoteContext>> contexts_;
  RemoteContext* chief_context_ = nullptr;
  rescue::Observation seen_;
  std::vector<StepSample> samples_;
  std::vector<UnitSample> unit_samples_;
  std::vector<FireChange> fire_changes_;
  AlarmLine alarms_{file_.team.alarm_delay_steps};  // the public's calls, with a chief
  std::chrono::steady_clock::time_point started_;
  int late_ = 0;
};

}  // namespace rapteam::rescue_team::remote
