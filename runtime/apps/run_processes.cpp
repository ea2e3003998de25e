// `rapteam run --processes [--transport tcp|mqtt]`: the rescue scenario with the simulator and
// the proxies in processes of their own, on loopback (issue 13, item 4). Everything the processes
// need is generated in a private temporary folder: the scenario as run, the plans, a roster with
// every RAP's <RemoteRap> (a free loopback port and a random key) and, over TCP, its <Endpoint>
// (a free port) and the team's TLS keys (rapteam keys), or over MQTT a Mosquitto broker of its
// own on a free port with a user and password per proxy (<Broker>, <Credentials>). Then the
// proxies (`rapteam proxy`, --proxies-per-process of them per process) and the simulator
// (`rapteam sim`) start; the simulator's step lines are the progress; when it ends the proxies
// are stopped (SIGTERM: each writes its final status) and the run is assembled: the simulator's
// record plus the proxies' figures (messages, plans, the chief's counters). Every child is
// stopped on the way out, on SIGINT/SIGTERM and on failure (and killed by the kernel if this
// process dies: PR_SET_PDEATHSIG); the folder is removed unless --keep-files.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <rapteam/net/team_keys.hpp>
#include <rapteam/net/testing/child_process.hpp>
#include <rapteam/net/testing/mosquitto_broker.hpp>
#include <rapteam/rescue_team/run_record.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>
#include <rapteam/rescue_team/team_setup.hpp>

#include "commands_processes.hpp"
#include "loopback_ports.hpp"

namespace rapteam::cli {

namespace {

namespace fs = std::filesystem;
namespace rt = rapteam::rescue_team;
using net::testing::ChildOutput;
using net::testing::ChildProcess;
using nlohmann::json;

// The signal that asked this run to stop, 0 for none. A signal handler can only set a flag; the
// run's loop reads it and unwinds, which stops the children. (The one mutable static here: what
// a signal handler reaches must be one.)
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int signal) {
  g_stop_signal = signal;
}

/// SIGINT and SIGTERM set the flag while this lives; the handlers before it come back after.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

struct Stopped : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void check_stop() {
  if (g_stop_signal != 0) {
    throw Stopped(fmt::format("stopped by {}", g_stop_signal == SIGINT ? "SIGINT" : "SIGTERM"));
  }
}

/// A private folder of the run's own, removed at the end unless kept.
class TempDir {
 public:
  explicit TempDir(const std::string& keep) {
    if (!keep.empty()) {
      path_ = fs::absolute(keep);
      fs::create_directories(path_);
      kept_ = true;
    } else {
      std::string pattern = (fs::temp_directory_path() / "rapteam-processes-XXXXXX").string();
      if (::mkdtemp(pattern.data()) == nullptr) {
        throw std::runtime_error("cannot make a temporary folder");
      }
      path_ = pattern;
    }
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::replace);
  }
  ~TempDir() {
    if (!kept_) {
      std::error_code ec;
      fs::remove_all(path_, ec);
    }
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool kept_ = false;
};

void write_private(const fs::path& file, const std::string& text) {
  {
    std::ofstream out(file);
    out << text;
    if (!out) {
      throw std::runtime_error("cannot write " + file.string());
    }
  }
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
}

std::string secret(std::mt19937_64& rng) {
  return fmt::format("{:016x}{:016x}", rng(), rng());
}

std::string self_program() {
  return fs::read_symlink("/proc/self/exe").string();
}

std::string exit_text(int status) {
  if (WIFEXITED(status)) {
    return fmt::format("exit status {}", WEXITSTATUS(status));
  }
  if (WIFSIGNALED(status)) {
    return fmt::format("signal {}", WTERMSIG(status));
  }
  return "an unknown end";
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The proxies' figures added to the simulator's record: what TeamRun::summary() reads from its
/// proxies in one process.
void add_proxy_figures(rt::RunRecord& record, const std::vector<json>& statuses) {
  auto& m = record.summary;
  std::map<std::string, std::size_t> plans;  // every plan any proxy knew, and its roles
  m.messages = 0;
  m.messages_by_type.clear();
  for (const auto& status : statuses) {
    for (const auto& p : status.at("proxies")) {
      for (const auto& plan : p.at("plans")) {
        plans.emplace(plan.at("plan").get<std::string>(), plan.value("roles", 0u));
      }
      m.messages += p.at("messages_sent").get<std::uint64_t>();
      for (const auto& [type, n] : p.at("messages_by_type").items()) {
        m.messages_by_type[type] += n.get<std::uint64_t>();
      }
      const auto& c = p.at("counters");
      m.escalations += c.at("escalations").get<std::uint64_t>();
      if (p.at("id").get<std::string>() == rt::kChiefId) {
        m.chief_roles = c.at("allocation_roles_taken").get<std::uint64_t>();
        m.chief_performed = c.at("allocations_performed").get<std::uint64_t>();
      }
    }
  }
  m.plans_created = plans.size();
  m.roles_created = 0;
  for (const auto& [id, roles] : plans) {
    m.roles_created += roles;
  }
  // In one process the role journal counts every allocation pass delivered.
  if (auto it = m.messages_by_type.find("allocation-pass"); it != m.messages_by_type.end()) {
    m.allocation_passes = it->second;
  }
  m.chief_performed_share =
      m.chief_roles > 0 ? static_cast<double>(m.chief_performed) / m.chief_roles : 0.0;
  m.messages_per_allocated_role =
      m.roles_allocated > 0 ? static_cast<double>(m.messages) / m.roles_allocated : 0.0;
  if (!record.steps.empty()) {
    record.steps.back().messages = m.messages;
    record.steps.back().chief_roles = m.chief_roles;
    record.steps.back().chief_performed = m.chief_performed;
  }
}

rt::RunRecord run_processes(const ProcessRunOptions& o, const rt::ScenarioFile& file,
                            const std::function<void(int, int, const std::string&)>& progress) {
  // What the simulator would refuse, refused before anything starts.
  const auto mode = file.team.chief.mode;
  if (mode != rt::ChiefMode::Simulated && mode != rt::ChiefMode::None) {
    throw std::runtime_error(fmt::format(
        "--processes: the chief '{}' cannot play across processes: simulated-a, simulated-b, "
        "simulated-c or none",
        file.team.chief.str()));
  }
  if (file.team.crowd.enabled || file.team.camera.enabled) {
    throw std::runtime_error(
        "--processes: a scenario with a <Crowd> or a <Camera> runs in one process only");
  }
  StopSignals signals;
  TempDir dir(o.keep);
  const fs::path& d = dir.path();
  std::mt19937_64 rng(std::random_device{}());
  const std::string program = self_program();

  // The scenario as run (every option of the command line applied), and the plans.
  const fs::path scenario = d / "scenario.xml";
  write_private(scenario, rt::to_scenario_xml(file));
  fs::create_directories(d / "plans");
  for (const auto& plan : rt::rescue_plans(file.team)) {
    write_private(d / "plans" / fs::path(std::string(plan.file)).filename(), std::string(plan.xml));
  }

  // The roster: the one an in-process run builds, every RAP served remotely and reached over the
  // transport asked for.
  const rt::CityExtent extent{};  // no camera: the extent is not needed
  const top::Roster base = rt::make_roster(file.scenario.team, file.team, extent);
  std::vector<top::RapSpec> raps = base.raps();
  std::vector<RapId> ids;
  for (const auto& r : raps) {
    ids.push_back(r.id);
  }
  const bool tcp = o.transport == "tcp";
  const auto ports = free_ports(raps.size() * (tcp ? 2 : 1));
  fs::create_directories(d / "keys");
  std::optional<net::testing::MosquittoBroker> broker;
  std::optional<top::BrokerSpec> broker_spec;
  if (!tcp) {
    net::testing::BrokerOptions options;
    for (const auto& id : ids) {
      const std::string password = secret(rng);
      options.users.push_back({id, password});
      write_private(d / "keys" / (id + ".mqtt"), id + "\n" + password + "\n");
    }
    broker.emplace(options);
    broker_spec = top::BrokerSpec{};
    broker_spec->port = broker->port();
  }
  for (std::size_t i = 0; i < raps.size(); ++i) {
    auto& r = raps[i];
    const fs::path key = d / "keys" / (r.id + ".key");
    write_private(key, secret(rng) + "\n");
    top::RemoteRapSpec remote;
    remote.port = ports[i];
    remote.key_file = key.string();
    // The simulator does not go away during a run: a long grace (team time).
    remote.grace = std::chrono::hours(24);
    r.remote = remote;
    r.adapter.clear();  // the RAP is the simulator's, reached over the RAP protocol
    r.parameters.clear();
    if (tcp) {
      r.endpoint = top::EndpointSpec{"127.0.0.1", ports[raps.size() + i], {}};
    } else {
      r.credentials_file = (d / "keys" / (r.id + ".mqtt")).string();
    }
  }
  const fs::path roster = d / "roster.xml";
  const std::string roster_xml =
      rt::roster_to_xml(top::Roster(base.teams(), std::move(raps), broker_spec));
  write_private(roster, roster_xml);
  if (tcp) {
    net::make_team_keys(d / "tls", ids, {.team_name = std::string(rt::kTeamName)});
  }
  check_stop();

  // One clock for the team: the epoch now, team time running step_seconds per wall-clock step.
  const double epoch =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count() -
      1.0;
  const double scale = file.team.step_seconds / o.step_seconds;
  std::vector<std::unique_ptr<ChildProcess>> proxies;
  std::vector<fs::path> statuses;
  for (std::size_t first = 0; first < ids.size();
       first += static_cast<std::size_t>(o.proxies_per_process)) {
    const fs::path status = d / fmt::format("status-{}.json", statuses.size());
    std::vector<std::string> argv = {program,
                                     "proxy",
                                     "--roster",
                                     roster.string(),
                                     "--plans",
                                     (d / "plans").string(),
                                     "--transport",
                                     o.transport,
                                     "--time-scale",
                                     fmt::format("{}", scale),
                                     "--epoch",
                                     fmt::format("{:.6f}", epoch),
                                     "--rescue-scenario",
                                     scenario.string(),
                                     "--final-status",
                                     status.string(),
                                     "--grace",
                                     "0.2",
                                     "--log-level",
                                     "error"};
    if (tcp) {
      argv.insert(argv.end(), {"--keys", (d / "tls").string()});
    }
    for (std::size_t i = first;
         i < std::min(ids.size(), first + static_cast<std::size_t>(o.proxies_per_process)); ++i) {
      argv.insert(argv.end(), {"--proxy", ids[i]});
    }
    proxies.push_back(std::make_unique<ChildProcess>(argv, ChildOutput::Discard));
    statuses.push_back(status);
  }
  const fs::path record_file = d / "record.json";
  ChildProcess sim({program, "sim", scenario.string(), "--roster", roster.string(),
                    "--step-seconds", fmt::format("{}", o.step_seconds), "--epoch",
                    fmt::format("{:.6f}", epoch), "--record", record_file.string()},
                   ChildOutput::Capture);

  // The simulator's step lines are the progress; a proxy that ends meanwhile is a failure.
  while (true) {
    check_stop();
    const auto line = sim.read_line(std::chrono::milliseconds(200));
    if (line) {
      const json step = json::parse(*line, nullptr, false);
      if (step.is_object() && progress) {
        progress(step.value("step", 0), step.value("steps", 0),
                 fmt::format("steps, {:.2f}% destroyed, {} buildings on fire, {} late",
                             100.0 * step.value("destroyed_share", 0.0),
                             step.value("buildings_on_fire", 0), step.value("late_steps", 0)));
      }
      continue;
    }
    if (!sim.running()) {
      break;
    }
    for (std::size_t i = 0; i < proxies.size(); ++i) {
      if (!proxies[i]->running()) {
        throw std::runtime_error(
            fmt::format("proxy process {} ended before the run did ({})", i + 1,
                        exit_text(proxies[i]->wait(std::chrono::milliseconds(0)).value_or(0))));
      }
    }
  }
  const int sim_status = sim.stop();
  if (!WIFEXITED(sim_status) || WEXITSTATUS(sim_status) != 0) {
    throw std::runtime_error(fmt::format("the simulator failed ({})", exit_text(sim_status)));
  }
  // The proxies stop cleanly (SIGTERM), all at once, each writing its final status.
  for (auto& p : proxies) {
    p->kill(SIGTERM);
  }
  std::vector<json> figures;
  for (std::size_t i = 0; i < proxies.size(); ++i) {
    proxies[i]->stop(std::chrono::milliseconds(10000));
    const auto status = json::parse(read_text(statuses[i]), nullptr, false);
    if (!status.is_object() || !status.contains("proxies")) {
      throw std::runtime_error(
          fmt::format("proxy process {} wrote no final status ({})", i + 1, statuses[i].string()));
    }
    figures.push_back(status);
  }
  auto record = rt::record_from_json(read_text(record_file));
  if (!record) {
    throw std::runtime_error("the simulator's record is not readable: " + record_file.string());
  }
  add_proxy_figures(*record, figures);
  record->roster_xml = roster_xml;
  // What reached the units by each step's deadline depended on the real clock: a replay of the
  // scenario in one process is another run.
  record->replayable = false;
  return std::move(*record);
}

}  // namespace

void ProcessRunOptions::add_to(CLI::App& run) {
  run.add_flag("--processes", processes,
               "Run the scenario across processes on loopback: the simulator (`rapteam sim`) and "
               "the proxies (`rapteam proxy`), every unit and the chief a remote RAP of its proxy "
               "(docs/rescue.md, \"The team as many processes\")");
  run.add_option("--transport", transport,
                 "--processes: how the proxies talk: tcp (mutual TLS) or mqtt (a Mosquitto broker "
                 "of the run's own)")
      ->check(CLI::IsMember({"tcp", "mqtt"}))
      ->capture_default_str();
  run.add_option("--step-seconds", step_seconds,
                 "--processes: wall-clock seconds per step (the team's clock runs the step's 30 s "
                 "in it)")
      ->check(CLI::Range(0.001, 3600.0))
      ->capture_default_str();
  run.add_option("--proxies-per-process", proxies_per_process,
                 "--processes: proxies hosted by each proxy process")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  run.add_option("--keep-files", keep,
                 "--processes: DIR for the generated roster, keys, statuses and record, kept "
                 "after the run (default: a temporary folder, removed)");
}

ProcessRun ProcessRunOptions::hook(const std::shared_ptr<ProcessRunOptions>& self) const {
  return ProcessRun{
      .asked = [self] { return self->processes; },
      .run =
          [self](const rt::ScenarioFile& file,
                 const std::function<void(int, int, const std::string&)>& progress) {
            try {
              return run_processes(*self, file, progress);
            } catch (const Stopped& e) {
              std::fprintf(stderr, "rapteam run: %s; every process of the run stopped\n", e.what());
              throw CLI::RuntimeError(command::kExitFailed);
            }
          }};
}

}  // namespace rapteam::cli
