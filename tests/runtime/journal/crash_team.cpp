#include "crash_team.hpp"

#include <sstream>

#include <unistd.h>

namespace rapteam::testing {

TempDir::TempDir(const std::string& name)
    : path_(std::filesystem::temp_directory_path() /
            ("rapteam-journal-" + name + "-" + std::to_string(::getpid()))) {
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

TeamOutcome outcome_of(TeamHarness& team) {
  TeamOutcome out;
  for (const auto& proxy : team.team().proxies()) {
    out.roles_held[proxy->id()] = proxy->roles_held();
    out.roles_accepted += proxy->counters().roles_accepted;
    out.plans_instantiated += proxy->counters().plans_instantiated;
    auto& lines = out.plans[proxy->id()];
    for (const auto& [id, plan] : proxy->plans()) {
      std::ostringstream line;
      line << id << " " << (plan.active() ? "active" : std::string(to_string(*plan.ended)));
      for (std::size_t i = 0; i < plan.roles.size(); ++i) {
        line << " " << i << "=" << state::to_string(plan.roles[i].status) << "/"
             << plan.roles[i].holder;
      }
      lines.push_back(line.str());
    }
  }
  return out;
}

std::string describe(const TeamOutcome& o) {
  std::ostringstream out;
  out << "accepted " << o.roles_accepted << ", instantiated " << o.plans_instantiated << "\n";
  for (const auto& [proxy, roles] : o.roles_held) {
    out << proxy << " holds";
    for (const auto& r : roles) {
      out << " " << r.str();
    }
    out << "\n";
    for (const auto& line : o.plans.at(proxy)) {
      out << "  " << line << "\n";
    }
  }
  return out.str();
}

void redeliver(TeamHarness& team, const SimulatedCrash& crash) {
  using Kind = proxy::Event::Kind;
  const proxy::Event& e = crash.event;
  proxy::Proxy& p = team.proxy(crash.proxy);
  RapContext& rap = p.context();
  switch (e.kind) {
    case Kind::Message:
      team.team().transport().send(*e.message);
      break;
    case Kind::PeerFailed:
    case Kind::PeerBack:
      team.team().transport().report_peer_status(
          crash.proxy, e.peer, e.kind == Kind::PeerFailed ? PeerStatus::Failed : PeerStatus::Back);
      break;
    case Kind::Observation:
      rap.observe(e.belief);
      break;
    case Kind::Injected:
      p.inject(e.belief, e.origin);
      break;
    case Kind::Progress:
      rap.progress(e.role, e.value);
      break;
    case Kind::Done:
      rap.done(e.role);
      break;
    case Kind::GiveUp:
      rap.give_up(e.role, e.text);
      break;
    case Kind::Capability:
      rap.report_capability(e.text, e.value);
      break;
    case Kind::State:
      rap.report_state(e.fields);
      break;
    case Kind::RapFailed:
      rap.failed(e.text);
      break;
    case Kind::Assign:
      rap.assign(e.role, e.peer);
      break;
    case Kind::Drop:
      rap.drop(e.role);
      break;
    case Kind::Decide:
      rap.decide(e.text, e.end);
      break;
    case Kind::Leave:
      p.leave(e.text);
      break;
    case Kind::Answer:  // asked again by retell_rap
    case Kind::Timer:   // pending in the recovered state, set again
      break;
  }
}

namespace {

template <typename Step>
void crashing(TeamHarness& team, Step step) {
  for (int crashes = 0;; ++crashes) {
    try {
      step();
      return;
    } catch (const SimulatedCrash& crash) {
      team.team().crash(crash.proxy);
      team.team().restart(crash.proxy);
      if (crash.point == CrashPoint::BeforeCommit) {
        redeliver(team, crash);
      }
    }
  }
}

}  // namespace

void run_until(TeamHarness& team, TimePoint until) {
  crashing(team, [&] { team.team().executor().run_until(until); });
}

void settle(TeamHarness& team) {
  crashing(team, [&] { team.team().executor().run_until_idle(1'000'000); });
}

}  // namespace rapteam::testing
