#include "sim_driver.hpp"

#include <algorithm>
#include <thread>

#include <boost/system/system_error.hpp>
#include <fmt/format.h>
#include <poll.h>

#include <rapteam/rescue_team/chief.hpp>
#include <rapteam/rescue_team/city_camera.hpp>
#include <rapteam/rescue_team/headquarters.hpp>
#include <rapteam/rescue_team/names.hpp>
#include <rapteam/rescue_team/patrol.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>
#include <rapteam/rescue_team/team_setup.hpp>
#include <rapteam/rescue_team/unit_adapters.hpp>

#include "remote_context.hpp"

namespace rapteam::rescue_team::remote {

namespace {

using Clock = std::chrono::steady_clock;

// As TeamRun: a team seed distinct from the city's.
std::uint64_t team_seed(const ScenarioFile& f) {
  return f.team.team_seed.value_or(f.scenario.seed * 0x9E3779B97F4A7C15ull + 17);
}

}  // namespace

SimDriver::SimDriver(ScenarioFile file, Executor& clock, SimDriverOptions options)
    : file_(std::move(file)), clock_(clock), options_(std::move(options)) {
  const auto mode = file_.team.chief.mode;
  if (mode != ChiefMode::Simulated && mode != ChiefMode::None) {
    throw SimDriverError(fmt::format(
        "the chief '{}' cannot play across processes: simulated-a, simulated-b, simulated-c or "
        "none",
        file_.team.chief.str()));
  }
  if (file_.team.crowd.enabled || file_.team.camera.enabled) {
    throw SimDriverError("a scenario with a <Crowd> or a <Camera> runs in one process only");
  }
  sim_ = std::make_unique<rescue::Simulation>(file_.scenario);
  const auto roster = make_roster(file_.scenario.team, file_.team,
                                  CityExtent{sim_->city().width_m(), sim_->city().height_m()});
  roster_xml_ = roster_to_xml(roster);

  const int brigades = file_.scenario.team.brigades;
  units_.resize(sim_->units().size());
  for (const auto& u : sim_->units()) {
    switch (u.kind) {
      case rescue::UnitKind::FireBrigade:
        units_[static_cast<std::size_t>(u.id)] = std::make_unique<BrigadeAdapter>(
            *sim_, u.id, journal_, file_.team,
            patrol_route(sim_->city(), u.id, brigades, file_.scenario.units.view_range_m));
        break;
      case rescue::UnitKind::SearchRobot:
        units_[static_cast<std::size_t>(u.id)] =
            std::make_unique<RobotAdapter>(*sim_, u.id, journal_);
        break;
      case rescue::UnitKind::Paramedic:
        units_[static_cast<std::size_t>(u.id)] =
            std::make_unique<ParamedicAdapter>(*sim_, u.id, journal_);
        break;
    }
  }
  const bool has_chief = roster.find_rap(kChiefId) != nullptr && mode == ChiefMode::Simulated;
  if (has_chief) {
    chief_ =
        std::make_unique<SimulatedChief>(std::string(kChiefId), file_.team.chief.profile,
                                         team_seed(file_) + 1, journal_, file_.team.priority_rule);
    // He knows what his proxy was told by headquarters (the only source of Intel beliefs, which
    // reach no other proxy): the same knowledge chief_intel reads from his proxy in one process.
    chief_->set_knowledge([this](rescue::BuildingId b) {
      BuildingIntel intel;
      if (auto it = chief_intel_.find(building_key(b)); it != chief_intel_.end()) {
        intel.known = true;
        intel.trapped = static_cast<int>(belief_number(it->second, "trapped").value_or(0.0));
        intel.value = belief_number(it->second, "value").value_or(0.0);
      }
      return intel;
    });
  }
  // Every RAP of the roster, in roster order, connected to its proxy.
  for (const auto& spec : roster.raps()) {
    if (spec.id == kChiefId) {
      if (chief_) {
        connect(spec.id, *chief_);
        chief_context_ = contexts_.back().get();
      }
      continue;
    }
    const auto unit = sim_->find_unit(spec.id);
    if (!unit) {
      throw SimDriverError(fmt::format("the roster's RAP '{}' is no unit of the city", spec.id));
    }
    connect(spec.id, *units_[static_cast<std::size_t>(*unit)]);
  }
  if (chief_ && file_.team.alarm_delay_steps >= 0) {
    headquarters_ = std::make_unique<Headquarters>(*sim_, file_.team.alarm_delay_steps);
    headquarters_->collect(sim_->steps_done());
  }
  // The first observations, before the first step, and a step's time for the team to take
  // them in (in one process: a second of team time).
  sense_all();
  report_intel();
  started_ = Clock::now();
  wait_until(started_ + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(options_.step_real_s)));
  started_ = Clock::now();
  record_step();
}

SimDriver::~SimDriver() = default;

void SimDriver::connect(const std::string& rap, RapAdapter& adapter) {
  const auto it = options_.raps.find(rap);
  if (it == options_.raps.end()) {
    throw SimDriverError(fmt::format("no address for RAP '{}'", rap));
  }
  const auto& a = it->second;
  const auto deadline = Clock::now() + options_.connect_timeout;
  while (true) {
    try {
      contexts_.push_back(
          std::make_unique<RemoteContext>(rap, a.host, a.port, a.key, clock_, adapter));
      return;
    } catch (const boost::system::system_error& e) {
      // Its proxy does not listen yet: it is starting.
      if (Clock::now() >= deadline) {
        throw SimDriverError(fmt::format("cannot reach the proxy of '{}' at {}:{}: {}", rap, a.host,
                                         a.port, e.what()));
      }
    } catch (const std::exception& e) {
      throw SimDriverError(
          fmt::format("the proxy of '{}' at {}:{} refused it: {}", rap, a.host, a.port, e.what()));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

double SimDriver::team_seconds() const {
  return to_seconds(clock_.now().time_since_epoch());
}

void SimDriver::wait_until(Clock::time_point deadline) {
  std::vector<pollfd> fds;
  for (auto& c : contexts_) {
    fds.push_back(pollfd{c->native_handle(), POLLIN, 0});
  }
  while (true) {
    if (options_.run_timers) {
      options_.run_timers();
    }
    for (auto& c : contexts_) {
      c->pump();
    }
    const auto now = Clock::now();
    if (now >= deadline) {
      return;
    }
    // Woken by a proxy's message, or after 2 ms for the team clock's timers (the chief's).
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now);
    const int timeout = static_cast<int>(std::clamp<std::int64_t>(left.count(), 0, 2));
    (void)::poll(fds.data(), fds.size(), timeout);
  }
}

void SimDriver::sense_all() {
  journal_.set_clock(sim_->steps_done(), team_seconds());
  for (std::size_t u = 0; u < units_.size(); ++u) {
    sim_->observe(static_cast<rescue::UnitId>(u), seen_);
    units_[u]->sense(seen_);
  }
}

void SimDriver::step() {
  const int next = sim_->steps_done() + 1;
  const auto deadline = started_ + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(options_.step_real_s * next));
  for (std::size_t u = 0; u < units_.size(); ++u) {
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
  if (Clock::now() >= deadline) {
    ++late_;
  }
  wait_until(deadline);
  record_step();
}

void SimDriver::queue_alarms() {
  if (chief_) {
    alarms_.hear(*sim_);
  }
}

void SimDriver::sound_alarms() {
  for (const AlarmLine::Call& call : alarms_.due(*sim_)) {
    observe_as_chief(fire_belief(sim_->city(), call.building, call.out, false));
  }
}

void SimDriver::report_intel() {
  if (!headquarters_) {
    return;
  }
  for (auto& b : headquarters_->due(sim_->steps_done())) {
    observe_as_chief(std::move(b));
  }
}

void SimDriver::observe_as_chief(Belief belief) {
  if (chief_context_ == nullptr) {
    return;
  }
  if (belief.cls() == kIntelClass) {
    chief_intel_[belief.id()] = belief;
  }
  chief_context_->observe(std::move(belief));
}

void SimDriver::record_step() {
  StepSample s;
  s.score = sim_->score();
  samples_.push_back(s);
  for (const auto& u : sim_->units()) {
    const auto p = sim_->position(u.id);
    unit_samples_.push_back(
        UnitSample{sim_->steps_done(), u.id, p.x, p.y, u.water, u.activity, u.broken});
  }
}

void SimDriver::run_to_end(const std::function<void(int, int)>& progress) {
  while (!finished()) {
    step();
    if (progress) {
      progress(sim_->steps_done(), file_.scenario.steps);
    }
  }
}

std::uint64_t SimDriver::requests() const {
  std::uint64_t n = 0;
  for (const auto& c : contexts_) {
    n += c->requests();
  }
  return n;
}

std::uint64_t SimDriver::refused() const {
  std::uint64_t n = 0;
  for (const auto& c : contexts_) {
    n += c->refused();
  }
  return n;
}

std::uint64_t SimDriver::chief_reassigned() const {
  return chief_ ? chief_->reassignments() : 0;
}

RunRecord SimDriver::record() const {
  RunRecord r;
  auto& m = r.summary;
  const auto& s = file_.scenario;
  m.scenario = s.name;
  m.seed = s.seed;
  m.steps = sim_->steps_done();
  m.brigades = s.team.brigades;
  m.robots = s.team.robots;
  m.paramedics = s.team.paramedics;
  m.max_asked = file_.team.max_asked.value_or(top::MaxAsked::percent(100)).str();
  m.chief = file_.team.chief.str();
  const auto& score = sim_->score();
  m.destroyed_share = score.destroyed_share;
  m.robocup_score = score.robocup_score;
  m.civilians = score.civilians;
  m.civilians_alive = score.civilians_alive;
  m.civilians_rescued = score.civilians_rescued;
  m.roles_allocated = journal_.roles_allocated();
  m.chief_reassigned = chief_reassigned();
  r.replayable = true;
  r.scenario_xml = to_scenario_xml(file_);
  for (const auto& plan : rescue_plans(file_.team)) {
    r.plans_xml += fmt::format("<!-- {} -->\n{}", plan.file, plan.xml);
    if (!r.plans_xml.empty() && r.plans_xml.back() != '\n') {
      r.plans_xml += '\n';
    }
  }
  r.roster_xml = roster_xml_;
  r.steps = samples_;
  r.units = unit_samples_;
  for (const auto& u : sim_->units()) {
    r.unit_names.push_back(u.name);
  }
  r.fires = fire_changes_;
  r.role_events = journal_.events();
  return r;
}

}  // namespace rapteam::rescue_team::remote
