// `rapteam sim [SCENARIO.xml] --roster TEAM.xml`: the city simulator as a process of its own
// (issue 13). Its brigades, robots, paramedics and simulated chief are the adapters of an
// in-process run, each connected to its proxy as a remote RAP (the roster's <RemoteRap>, with
// the C++ client of the RAP protocol); the proxies run elsewhere (`rapteam proxy`, started by
// `rapteam run --processes`). Steps are paced on the real clock (--step-seconds); the team clock
// of this process and of the proxies runs TeamParameters::step_seconds / --step-seconds times as
// fast as the real one, from the same --epoch. A JSON line per step on stdout; --record FILE
// writes what the simulator knows of the run (rescue_team::record_to_json) at the end.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include <boost/asio/io_context.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <rapteam_rap/client.hpp>
#include <sim_driver.hpp>

#include <rapteam/net/asio_executor.hpp>
#include <rapteam/rescue_team/capability_model.hpp>
#include <rapteam/rescue_team/run_record.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>
#include <rapteam/top/loader.hpp>

#include "commands_processes.hpp"
#include "scaled_executor.hpp"

namespace rapteam::cli {

namespace {

namespace fs = std::filesystem;
namespace rt = rapteam::rescue_team;

struct SimOptions {
  std::optional<std::string> scenario;
  std::string roster;
  double step_seconds = kDefaultStepSeconds;
  std::optional<double> epoch;
  std::string record;
  double connect_timeout = 30.0;
};

[[noreturn]] void fail(const std::string& message, int status) {
  std::fprintf(stderr, "rapteam sim: %s\n", message.c_str());
  throw CLI::RuntimeError(status);
}

void run_sim(const SimOptions& o) {
  std::vector<std::string> files = {o.roster};
  if (o.scenario) {
    files.push_back(*o.scenario);
  }
  command::require_readable_files(files);
  rt::ScenarioFile file;
  if (o.scenario) {
    auto loaded = rt::load_scenario(*o.scenario);
    if (!loaded.ok()) {
      for (const auto& e : loaded.errors) {
        std::fprintf(stderr, "%s\n", e.str().c_str());
      }
      fail(fmt::format("{} has errors", *o.scenario), command::kExitFailed);
    }
    file = std::move(*loaded.value);
  } else {
    file.scenario = rapteam::rescue::default_scenario();
  }
  auto roster = top::load_roster(o.roster);
  if (!roster) {
    for (const auto& e : roster.errors) {
      std::fprintf(stderr, "%s\n", e.str().c_str());
    }
    fail(fmt::format("{} has errors", o.roster), command::kExitFailed);
  }
  rt::remote::SimDriverOptions options;
  options.step_real_s = o.step_seconds;
  options.connect_timeout = std::chrono::milliseconds(std::llround(o.connect_timeout * 1000));
  const fs::path base = fs::path(o.roster).parent_path();
  for (const auto& spec : roster.value->raps()) {
    if (!spec.remote) {
      fail(fmt::format("{}: error: RAP '{}' has no <RemoteRap>: the simulator reaches every RAP's "
                       "proxy as a remote RAP",
                       spec.where.str(), spec.id),
           command::kExitFailed);
    }
    fs::path key = spec.remote->key_file;
    if (key.is_relative()) {
      key = base / key;
    }
    try {
      options.raps[spec.id] = {spec.remote->host, spec.remote->port,
                               rapteam_rap::read_key(key.string())};
    } catch (const std::exception& e) {
      fail(fmt::format("{}: error: {}", spec.remote->where.str(), e.what()), command::kExitFailed);
    }
  }

  // The team clock: from the team's epoch, as fast as a step of team time per --step-seconds.
  boost::asio::io_context io;
  Duration start = Duration::zero();
  if (o.epoch) {
    const double now =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    start = seconds(std::max(0.0, now - *o.epoch));
  }
  net::AsioExecutor real(io, start);
  ScaledExecutor team_clock(real, file.team.step_seconds / o.step_seconds);
  options.run_timers = [&io] {
    io.poll();
    io.restart();
  };
  std::unique_ptr<rt::remote::SimDriver> driver;
  try {
    driver = std::make_unique<rt::remote::SimDriver>(file, team_clock, options);
  } catch (const std::exception& e) {
    fail(e.what(), command::kExitFailed);
  }
  const auto started = std::chrono::steady_clock::now();
  try {
    driver->run_to_end([&](int done, int total) {
      const auto& score = driver->simulation().score();
      const nlohmann::json line = {{"step", done},
                                   {"steps", total},
                                   {"destroyed_share", score.destroyed_share},
                                   {"buildings_on_fire", score.buildings_on_fire},
                                   {"late_steps", driver->late_steps()}};
      std::printf("%s\n", line.dump().c_str());
      std::fflush(stdout);
    });
  } catch (const rapteam_rap::ConnectionClosed& e) {
    fail(fmt::format("a proxy went away during step {}: {}", driver->simulation().steps_done() + 1,
                     e.what()),
         command::kExitFailed);
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::fprintf(stderr,
               "rapteam sim: %d steps in %.2f s (%d late), %llu requests to the proxies (%llu "
               "refused: stale)\n",
               driver->simulation().steps_done(), elapsed, driver->late_steps(),
               static_cast<unsigned long long>(driver->requests()),
               static_cast<unsigned long long>(driver->refused()));
  if (!o.record.empty()) {
    const std::string part = o.record + ".part";
    {
      std::ofstream out(part);
      out << rt::record_to_json(driver->record()) << '\n';
      if (!out) {
        fail(fmt::format("cannot write {}", part), command::kExitFailed);
      }
    }
    fs::rename(part, o.record);
  }
}

}  // namespace

std::shared_ptr<const allocation::CapabilityModel> rescue_capability_model(
    const std::string& path) {
  auto loaded = rt::load_scenario(path);
  if (!loaded.ok()) {
    std::string text = path + " has errors:";
    for (const auto& e : loaded.errors) {
      text += "\n" + e.str();
    }
    throw std::runtime_error(text);
  }
  const rt::ScenarioFile& f = *loaded.value;
  // As TeamRun builds it: the entrances of the city's buildings, the distance scale.
  const rapteam::rescue::Simulation sim(f.scenario);
  auto map = std::make_shared<rt::CityMap>();
  for (const auto& b : sim.city().buildings()) {
    map->entrances.push_back(sim.city().roads().position(b.entrance));
  }
  return std::make_shared<rt::RescueCapabilityModel>(
      map,
      f.team.capability.distance_scale_m.value_or(f.scenario.units.capability_distance_scale_m),
      f.team.capability);
}

void add_sim_command(CLI::App& app) {
  auto o = std::make_shared<SimOptions>();
  auto* cmd = app.add_subcommand(
      "sim",
      "Run the city simulator as a process of its own: every brigade, robot, paramedic and the "
      "simulated chief connect to their proxies as remote RAPs (the roster's <RemoteRap>); steps "
      "paced on the real clock. `rapteam run --processes` starts it with the proxies");
  cmd->add_option("scenario", o->scenario,
                  "Scenario file (<Scenario>); without it the embedded default scenario");
  cmd->add_option("--roster", o->roster,
                  "The team's roster, every RAP with a <RemoteRap> (its proxy's address and the "
                  "RAP's key file)")
      ->required();
  cmd->add_option("--step-seconds", o->step_seconds,
                  "Wall-clock seconds per step: the team has this long to act on a step's "
                  "observations; its clock runs the scenario's step time (30 s) in it")
      ->check(CLI::Range(0.001, 3600.0))
      ->capture_default_str();
  cmd->add_option("--epoch", o->epoch,
                  "The team's clock epoch in Unix seconds, the same as the proxies' --epoch")
      ->check(CLI::Range(0.0, 1e11));
  cmd->add_option("--record", o->record,
                  "FILE: write what the simulator recorded of the run (JSON) at the end");
  cmd->add_option("--connect-timeout", o->connect_timeout,
                  "Seconds to keep trying to reach a proxy that does not listen yet")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cmd->footer("See docs/rescue.md, \"The team as many processes\".");
  cmd->callback([o] { run_sim(*o); });
}

}  // namespace rapteam::cli
