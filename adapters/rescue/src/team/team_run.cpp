#include <algorithm>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include <rapteam/camera_adapter/roster_options.hpp>
#include <rapteam/rescue_team/adapters.hpp>
#include <rapteam/rescue_team/chief.hpp>
#include <rapteam/rescue_team/city_camera.hpp>
#include <rapteam/rescue_team/crowd_priority.hpp>
#include <rapteam/rescue_team/headquarters.hpp>
#include <rapteam/rescue_team/names.hpp>
#include <rapteam/rescue_team/patrol.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>
#include <rapteam/rescue_team/team_run.hpp>
#include <rapteam/rescue_team/team_setup.hpp>
#include <rapteam/rescue_team/unit_adapters.hpp>
#include <rapteam/rescue_team/web_chief.hpp>
#include <rapteam/sdv_adapter/crowd_rap.hpp>
#include <rapteam/sdv_adapter/roster_options.hpp>
#include <rapteam/web/roster_token.hpp>

namespace rapteam::rescue_team {

namespace {

// A team seed distinct from the city's, so that the chief's draws do not mirror the city's.
std::uint64_t team_seed(const ScenarioFile& f) {
  return f.team.team_seed.value_or(f.scenario.seed * 0x9E3779B97F4A7C15ull + 17);
}

}  // namespace

TeamRun::TeamRun(ScenarioFile file, TeamRunOptions options)
    : file_(std::move(file)), options_(options) {
  sim_ = std::make_unique<rescue::Simulation>(file_.scenario);
  journal_.keep_events(options_.keep_role_events);
  if (file_.team.chief.mode == ChiefMode::Terminal &&
      (options_.terminal_in == nullptr || options_.terminal_out == nullptr)) {
    throw std::invalid_argument("a terminal fire chief needs a terminal to read from and write to");
  }
  if (file_.team.chief.mode == ChiefMode::Web && options_.web == nullptr) {
    throw std::invalid_argument("a fire chief at a web page needs the web server's options");
  }

  auto map = std::make_shared<CityMap>();
  for (const auto& b : sim_->city().buildings()) {
    map->entrances.push_back(sim_->city().roads().position(b.entrance));
  }
  capabilities_ =
      std::make_shared<RescueCapabilityModel>(map,
                                              file_.team.capability.distance_scale_m.value_or(
                                                  file_.scenario.units.capability_distance_scale_m),
                                              file_.team.capability);

  auto plans = load_rescue_plans(file_.team);
  if (file_.team.crowd.enabled) {
    // A fire leaving the consensus region gets back the priority its Fight Fire roles have.
    const top::PlanTemplate* fight_fire = plans->find("Fight Fire");
    const double base = fight_fire != nullptr && !fight_fire->roles.empty()
                            ? fight_fire->roles.front().priority
                            : 0.5;
    crowd_ = std::make_unique<CrowdPriority>(*sim_, file_.team.crowd, base, team_seed(file_) + 2);
  }
  // Built in code, never parsed: a team of any size the scenario allows, and mistakes located in
  // the scenario; the XML text is only what the store keeps.
  auto roster = std::make_shared<const top::Roster>(
      make_roster(file_.scenario.team, file_.team,
                  CityExtent{sim_->city().width_m(), sim_->city().height_m()}));
  roster_xml_ = roster_to_xml(*roster);
  has_chief_ = roster->find_rap(kChiefId) != nullptr;
  if (has_chief_) {
    alarms_ = std::make_unique<AlarmLine>(file_.team.alarm_delay_steps);
  }
  if (file_.team.camera.enabled) {
    camera_ = std::make_unique<CityCamera>(*sim_, file_.team.camera, has_chief_);
  }

  units_.assign(sim_->units().size(), nullptr);
  const int brigades = file_.scenario.team.brigades;
  // Every RAP of the generated roster is made through a registry of this run's adapters: the
  // city's units and the chief bound to this simulation, the crowd and the camera to the parts
  // of this run that drive them. A name nobody registered is an error.
  proxy::AdapterRegistry registry;
  auto make_chief =
      [this](const top::RapSpec& spec,
             const std::shared_ptr<const top::Roster>& /*roster*/) -> std::unique_ptr<RapAdapter> {
    switch (file_.team.chief.mode) {
      case ChiefMode::Simulated: {
        auto chief = std::make_unique<SimulatedChief>(spec.id, file_.team.chief.profile,
                                                      team_seed(file_) + 1, journal_,
                                                      file_.team.priority_rule);
        chief->set_watcher(camera_.get());
        simulated_chief_ = chief.get();
        // He sees what his proxy holds, nothing of the simulator (seed 003, 5.2).
        chief->set_knowledge(
            [this](rescue::BuildingId b) { return chief_intel(team_->proxy(kChiefId), b); });
        return chief;
      }
      case ChiefMode::Terminal: {
        auto chief = std::make_unique<TerminalChief>(
            spec.id, *options_.terminal_in, *options_.terminal_out, journal_, capabilities_);
        interactive_ = chief.get();
        chief->set_watcher(camera_.get());
        return chief;
      }
      case ChiefMode::Web: {
        WebChiefOptions web = *options_.web;
        web.timeout_s = file_.team.chief.timeout_s;
        web.step_seconds = file_.team.step_seconds;
        if (web.server.token.empty()) {
          // His roster entry's <Web TokenFile> (from the scenario); `--web-token` overrides it.
          web.server.token = web::read_token_file(spec);
          web.show_token = web.server.token.empty();
        }
        auto chief = std::make_unique<WebChief>(spec.id, journal_, capabilities_, web);
        interactive_ = chief.get();
        web_chief_ = chief.get();
        chief->set_watcher(camera_.get());
        return chief;
      }
      case ChiefMode::Autonomous:
      case ChiefMode::None:
        return nullptr;  // Perform="autonomous": his proxy performs his allocation roles
    }
    return nullptr;
  };
  auto make_unit =
      [this, brigades](
          const top::RapSpec& spec,
          const std::shared_ptr<const top::Roster>& /*roster*/) -> std::unique_ptr<RapAdapter> {
    const auto unit = sim_->find_unit(spec.id);
    if (!unit) {
      return nullptr;
    }
    std::unique_ptr<UnitAdapter> adapter;
    switch (sim_->unit(*unit).kind) {
      case rescue::UnitKind::FireBrigade:
        adapter = std::make_unique<BrigadeAdapter>(
            *sim_, *unit, journal_, file_.team,
            patrol_route(sim_->city(), *unit, brigades, file_.scenario.units.view_range_m));
        break;
      case rescue::UnitKind::SearchRobot:
        adapter = std::make_unique<RobotAdapter>(*sim_, *unit, journal_);
        break;
      case rescue::UnitKind::Paramedic:
        adapter = std::make_unique<ParamedicAdapter>(*sim_, *unit, journal_);
        break;
    }
    units_[static_cast<std::size_t>(*unit)] = adapter.get();
    return adapter;
  };
  register_adapters(registry, {.unit = make_unit, .chief = make_chief});
  registry.add(
      sdv_adapter::crowd_manifest(),
      [this](const top::RapSpec& spec,
             const std::shared_ptr<const top::Roster>& /*r*/) -> std::unique_ptr<RapAdapter> {
        if (!crowd_) {
          throw std::logic_error("a crowd RAP in a run without a crowd");
        }
        return crowd_->make_adapter(spec);
      });
  auto make_camera =
      [this](const top::RapSpec& spec,
             const std::shared_ptr<const top::Roster>& team_roster) -> std::unique_ptr<RapAdapter> {
    if (!camera_) {
      throw std::logic_error("a camera RAP in a run without a camera");
    }
    return camera_->make_adapter(spec, team_roster);
  };
  registry.add(camera_adapter::camera_manifest(), make_camera);
  registry.add(camera_adapter::director_manifest(), make_camera);
  if (auto errors = registry.check(*roster); !errors.empty()) {
    throw LoadError(std::move(errors));
  }
  auto factory = registry.factory(roster);

  proxy::SimulatedTeamOptions team_options;
  team_options.seed = team_seed(file_);
  team_options.link.latency = rapteam::seconds(file_.team.link_latency_ms / 1000.0);
  team_options.params.max_asked = file_.team.max_asked;
  team_options.capabilities = capabilities_;
  team_options.journals = options_.journals;
  team_ = std::make_unique<proxy::SimulatedTeam>(std::move(plans), std::move(roster), factory,
                                                 team_options);
  if (web_chief_ != nullptr) {
    // The console's "last messages": every delivery, as the team view shows it.
    messages_ = std::make_unique<web::MessageLog>();
    web_chief_->set_world(sim_.get(), team_.get(), messages_.get());
    web_chief_->set_camera(camera_.get());
  }
  team_->transport().on_delivery([this](const Message& m) {
    if (const auto* pass = std::get_if<msg::AllocationPass>(&m.body)) {
      journal_.add(RoleRef{pass->plan.id, pass->label}, m.to, "passed", pass->level, m.from);
      for (const std::string& label : pass->also) {  // roles that travelled with it
        journal_.add(RoleRef{pass->plan.id, label}, m.to, "passed", pass->level, m.from);
      }
    }
    if (messages_) {
      messages_->add(fmt::format("{:.1f} s {} -> {}: {}", to_seconds(team_->executor().now()),
                                 m.from, m.to, to_string(m.type())));
    }
  });
  team_->start();
  if (crowd_) {
    crowd_->attach(*team_);
  }
  if (camera_) {
    camera_->attach(*team_);
  }
  if (has_chief_ && file_.team.chief.mode != ChiefMode::None && file_.team.alarm_delay_steps >= 0) {
    headquarters_ = std::make_unique<Headquarters>(*sim_, file_.team.alarm_delay_steps);
    headquarters_->collect(sim_->steps_done());
  }
  // The first observations, before the first step: the team knows where it stands.
  sense_all();
  report_intel();
  team_->run_for(rapteam::seconds(1.0));
  record();
}

TeamRun::~TeamRun() = default;

UnitAdapter* TeamRun::adapter(std::string_view unit) {
  const auto id = sim_->find_unit(unit);
  return id ? units_[static_cast<std::size_t>(*id)] : nullptr;
}

void TeamRun::sense_all() {
  journal_.set_clock(sim_->steps_done(), to_seconds(team_->executor().now()));
  for (std::size_t u = 0; u < units_.size(); ++u) {
    if (units_[u] != nullptr) {
      sim_->observe(static_cast<rescue::UnitId>(u), seen_);
      units_[u]->sense(seen_);
    }
  }
}

void TeamRun::step() {
  for (std::size_t u = 0; u < units_.size(); ++u) {
    if (units_[u] == nullptr) {
      continue;
    }
    // Orders the unit cannot carry out (a treatment of a civilian who died meanwhile) are
    // refused by the simulator and the unit keeps what it had; its adapter hears the outcome.
    (void)sim_->order(static_cast<rescue::UnitId>(u), units_[u]->next_order());
  }
  sim_->step();
  for (const auto& e : sim_->events()) {
    if (e.kind == rescue::EventKind::FireStateChanged || e.kind == rescue::EventKind::Ignited) {
      fire_changes_.push_back(FireChange{sim_->steps_done(), e.building, e.from, e.to});
    }
  }
  queue_alarms();
  sense_all();
  sound_alarms();
  if (headquarters_) {
    headquarters_->collect(sim_->steps_done());
  }
  report_intel();
  if (crowd_) {
    crowd_->after_step(sim_->steps_done());
  }
  if (camera_) {
    camera_->look(sim_->steps_done());
  }
  team_->run_for(rapteam::seconds(file_.team.step_seconds));
  if (interactive_ != nullptr) {
    interactive_->between_steps(sim_->steps_done());
  }
  record();
}

// Headquarters hears of a building that catches fire, or stops burning, alarm_delay_steps later:
// the public's calls, not a brigade's sighting. Only a team with a fire chief has headquarters.
void TeamRun::queue_alarms() {
  if (alarms_) {
    alarms_->hear(*sim_);
  }
}

void TeamRun::sound_alarms() {
  if (!alarms_) {
    return;
  }
  for (const AlarmLine::Call& call : alarms_->due(*sim_)) {
    team_->sense(kChiefId, fire_belief(sim_->city(), call.building, call.out, camera_ != nullptr));
    if (camera_) {
      camera_->alarm(call.building, sim_->steps_done());
    }
  }
}

// Headquarters' reports that are old enough reach the chief's proxy as his RAP's observations.
void TeamRun::report_intel() {
  if (!headquarters_) {
    return;
  }
  for (auto& b : headquarters_->due(sim_->steps_done())) {
    team_->sense(kChiefId, std::move(b));
  }
}

void TeamRun::run_to_end(const std::function<void(int, int)>& progress) {
  while (!finished()) {
    step();
    if (progress) {
      progress(sim_->steps_done(), file_.scenario.steps);
    }
  }
  if (web_chief_ != nullptr) {
    web_chief_->finished();
  }
}

void TeamRun::record() {
  StepSample s;
  s.score = sim_->score();
  s.messages = team_->transport().counters().total_sent();
  if (has_chief_) {
    const auto& counters = team_->proxy(kChiefId).counters();
    s.chief_roles = counters.allocation_roles_taken;
    s.chief_performed = counters.allocations_performed;
  }
  samples_.push_back(s);
  if (!options_.record_units) {
    return;
  }
  for (const auto& u : sim_->units()) {
    const auto p = sim_->position(u.id);
    unit_samples_.push_back(
        UnitSample{sim_->steps_done(), u.id, p.x, p.y, u.water, u.activity, u.broken});
  }
}

RunSummary TeamRun::summary() const {
  RunSummary r;
  const auto& s = file_.scenario;
  r.scenario = s.name;
  r.seed = s.seed;
  r.steps = sim_->steps_done();
  r.brigades = s.team.brigades;
  r.robots = s.team.robots;
  r.paramedics = s.team.paramedics;
  r.max_asked = file_.team.max_asked.value_or(top::MaxAsked::percent(100)).str();
  r.chief = file_.team.chief.str();
  const auto& score = sim_->score();
  r.destroyed_share = score.destroyed_share;
  r.robocup_score = score.robocup_score;
  r.civilians = score.civilians;
  r.civilians_alive = score.civilians_alive;
  r.civilians_rescued = score.civilians_rescued;
  // Every plan instance any proxy knew (one identity per template and binding and incarnation),
  // and its domain roles.
  std::set<std::string> plans;
  for (const auto& p : team_->proxies()) {
    for (const auto& [id, instance] : p->plans()) {
      if (plans.insert(id).second && instance.plan != nullptr) {
        r.roles_created += instance.plan->roles.size();
      }
    }
    r.escalations += p->counters().escalations;
  }
  r.plans_created = plans.size();
  r.roles_allocated = journal_.roles_allocated();
  r.allocation_passes = journal_.passes();
  if (has_chief_) {
    const auto& counters = team_->proxy(kChiefId).counters();
    r.chief_roles = counters.allocation_roles_taken;
    r.chief_performed = counters.allocations_performed;
    r.chief_performed_share =
        r.chief_roles > 0 ? static_cast<double>(r.chief_performed) / r.chief_roles : 0.0;
  }
  if (simulated_chief_ != nullptr) {
    r.chief_reassigned = simulated_chief_->reassignments();
  }
  if (crowd_) {
    r.crowd = true;
    r.crowd_rounds = crowd_->rounds();
    r.crowd_decisions = crowd_->decisions();
    if (const auto* rap = crowd_->rap()) {
      for (const auto& [voter, board] : rap->leadership().ranking()) {
        r.crowd_scores.push_back({voter, board.low_pass, board.moving_average, board.images_voted});
      }
    }
  }
  const auto& counters = team_->transport().counters();
  r.messages = counters.total_sent();
  for (std::size_t t = 0; t < kMessageTypeCount; ++t) {
    if (counters.sent[t] > 0) {
      r.messages_by_type[std::string(to_string(static_cast<MessageType>(t)))] = counters.sent[t];
    }
  }
  r.messages_per_allocated_role =
      r.roles_allocated > 0 ? static_cast<double>(r.messages) / r.roles_allocated : 0.0;
  return r;
}

std::string TeamRun::scenario_xml() const {
  return to_scenario_xml(file_);
}

std::string TeamRun::plans_xml() const {
  std::string out;
  for (const auto& plan : rescue_plans(file_.team)) {
    out += "<!-- ";
    out += plan.file;
    out += " -->\n";
    out += plan.xml;
    if (!out.empty() && out.back() != '\n') {
      out += '\n';
    }
  }
  return out;
}

}  // namespace rapteam::rescue_team
