// The fire chief in a browser (issue 15, seed 003 section 5.2's "large graphical interface"): a
// person at the console page that a web server in his proxy's process serves. The page shows the
// city live (the map of buildings by fire state, brigades, robots and civilians; what each unit
// does), and his pending role-allocation tasks, each opening to every capable brigade's distance,
// water and current role, with assign, hold and drop. His answers go through his proxy exactly
// as the terminal chief's do (RapContext::assign, drop; holding is doing nothing). His proxy
// performs with Perform="ask-then-decide": a task he has not assigned (or dropped) within
// `timeout_s` of the team's time is taken back by his proxy (transfer of control; holding keeps
// a task only until then), and the page says so.
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/proxy/simulated_team.hpp>
#include <rapteam/rescue/simulation.hpp>
#include <rapteam/rescue_team/capability_model.hpp>
#include <rapteam/rescue_team/chief.hpp>
#include <rapteam/rescue_team/city_camera.hpp>
#include <rapteam/rescue_team/role_journal.hpp>
#include <rapteam/web/server.hpp>
#include <rapteam/web/team_view.hpp>

namespace rapteam::rescue_team {

struct WebChiefOptions {
  web::ServerOptions server;
  /// Wall-clock seconds each scenario step lasts at least while he watches (`--pace`); none: the
  /// run goes as fast as it can while he has nothing to answer and waits for him while he has.
  std::optional<double> pace_s;
  /// Seconds of the team's time he has for a task before his proxy takes it back (the roster's
  /// Timeout for Perform="ask-then-decide"; TeamRun sets it from ChiefSpec::timeout_s).
  double timeout_s = 30.0;
  /// Seconds of team time per scenario step (TeamParameters::step_seconds), for the countdown.
  double step_seconds = 30.0;
  /// After the last step the console stays up until he presses "finish" (or the process is
  /// stopped); false: the run ends at once.
  bool wait_at_end = true;
  /// Where the console's address (with its token) is printed at start; null: nowhere.
  std::ostream* announce = nullptr;
  /// false: the address is printed without the token (a token from the roster's file is never
  /// printed; he has it already).
  bool show_token = true;
};

class WebChief final : public RapAdapter, public InteractiveRap {
 public:
  /// Starts the web server (throws std::runtime_error when it cannot listen) and prints the
  /// console's address to options.announce.
  WebChief(std::string id, RoleJournal& journal, std::shared_ptr<const RescueCapabilityModel> model,
           WebChiefOptions options);
  ~WebChief() override;

  /// What the pages show besides his tasks: the city and the team. Both must outlive him.
  void set_world(const rescue::Simulation* sim, proxy::SimulatedTeam* team,
                 const web::MessageLog* messages);
  /// The camera over the city, whose frame the map shows (null: none). Must outlive him.
  void set_camera(const CityCamera* camera) { camera_ = camera; }
  /// As SimulatedChief::set_watcher.
  void set_watcher(FireWatcher* watcher) { watcher_ = watcher; }

  void attach(RapContext& context) override { context_ = &context; }
  void offer(OfferId offer, const RoleInfo& role) override;
  void assigned(const RoleInfo& role) override;
  void revoked(const RoleInfo& role, RevokeReason reason) override;
  void between_steps(int step) override;
  /// The run is over: shows it, then (wait_at_end) serves until he presses "finish".
  void finished();

  [[nodiscard]] const web::Server& server() const { return *server_; }
  /// Tasks his proxy took back because he did not answer in time.
  [[nodiscard]] std::uint64_t taken_back() const { return taken_back_; }

 private:
  struct Task {
    RoleInfo info;
    double given_at_s = 0.0;
    bool answered = false;  // assigned, held or dropped: the run need not wait for him
  };
  struct Decision {
    RoleRef role;
    RapId brigade;
  };
  void handle(web::ClientId client, const std::string& text);
  void refuse(web::ClientId client, const std::string& why);
  Task* find_task(const std::string& id);
  void publish(bool over);
  void notice(std::string text);
  void take_back_late_tasks();
  // Waits for page commands until `until` (wall clock) or, without one, until every task is
  // answered; handles each.
  void serve_until(std::optional<std::chrono::steady_clock::time_point> until);

  std::string id_;
  RoleJournal& journal_;
  std::shared_ptr<const RescueCapabilityModel> model_;
  WebChiefOptions options_;
  RapContext* context_ = nullptr;
  FireWatcher* watcher_ = nullptr;
  const rescue::Simulation* sim_ = nullptr;
  proxy::SimulatedTeam* team_ = nullptr;
  const web::MessageLog* messages_ = nullptr;
  const CityCamera* camera_ = nullptr;
  std::vector<Task> pending_;
  std::deque<std::string> notices_;
  std::deque<Decision> decisions_;
  std::uint64_t taken_back_ = 0;
  bool over_ = false;
  bool finish_ = false;

  // Commands from the pages, handed from the server's thread to the run's.
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<std::pair<web::ClientId, std::string>> inbox_;
  std::unique_ptr<web::Server> server_;
};

}  // namespace rapteam::rescue_team
