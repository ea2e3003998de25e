// `rapteam proxy --roster TEAM.xml --plans DIR --proxy ID [--proxy ID]... --transport KIND`: runs
// proxies on the real clock (net::AsioExecutor), each with the RAP its roster entry names
// attached through the adapter registry (scripted RAPs by default, as in plan tests), until
// SIGINT or SIGTERM, --duration or --until-idle. A shutdown is clean: every proxy hands its RAP's
// roles back to the team and tells its teammates (Proxy::leave), the transport gets a moment to
// send that, and the proxies stop. Logs go to stderr as JSON lines; --json prints a status line
// per second on stdout. docs/deployment.md says how a team across machines is run with it.
//
// The transports (built by proxy_network.cpp): memory (the proxies of this process through the
// in-process transport), tcp (net::TcpLink between the roster's <Endpoint>s, mutual TLS with the
// keys of `rapteam keys`) and mqtt (net::MqttLink through the roster's <Broker>, each proxy with
// its <Credentials>); a network link is wrapped in net::ReliableTransport, one per process, which
// watches every teammate (--fault-* puts a fault-injecting link under it, for tests). --epoch
// starts the clock at the time since the team's epoch, so that a team's processes share a clock.
#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/net/asio_executor.hpp>
#include <rapteam/net/remote_rap.hpp>
#include <rapteam/proxy/proxy.hpp>
#include <rapteam/testing/plan_test_model.hpp>
#include <rapteam/testing/scripted_rap.hpp>
#include <rapteam/top/loader.hpp>

#include "commands.hpp"
#include "proxy_journal.hpp"
#include "proxy_network.hpp"
#include "proxy_team_view.hpp"
#include "scaled_executor.hpp"
#if RAPTEAM_WITH_SDV
#include "proxy_crowd_page.hpp"
#endif

namespace rapteam::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct ProxyCommandOptions {
  std::string roster;
  std::vector<std::string> plans;
  std::vector<std::string> proxies;
  std::string transport = "memory";
  std::vector<std::string> senses;
  bool json = false;
  double duration = 0.0;    // 0: until a signal
  double until_idle = 0.0;  // 0: off
  double grace = 0.5;
  std::string log_level = "info";
  std::string keys;        // --transport tcp: the folder `rapteam keys` wrote
  bool plain_tcp = false;  // --plain-tcp-for-loopback-benchmarks
  double failure_time = to_seconds(net::ReliableParams{}.failure_time);
  ProxyJournalOptions journal;   // --journal FILE (proxy_journal.hpp)
  double fault_drop = 0.0;       // --fault-drop: for tests
  double fault_duplicate = 0.0;  // --fault-duplicate
  std::uint64_t fault_seed = 1;  // --fault-seed
  std::optional<double> epoch;   // --epoch: the team's clock epoch, Unix seconds
  TeamViewOptions web;           // --web-port, --web-address, --web-token-file
  double time_scale = 1.0;       // --time-scale: the proxies' clock runs this much faster
  std::string final_status;      // --final-status FILE
  std::string capability_file;   // --rescue-scenario FILE (with a capability-model hook)
  std::optional<std::uint16_t> crowd_web_port;  // --crowd-web-port: the crowd RAPs' voting pages

  NetworkOptions network() const {
    return {roster,
            proxies,
            transport,
            keys,
            plain_tcp,
            failure_time,
            net::Faults{.drop = fault_drop, .duplicate = fault_duplicate, .seed = fault_seed}};
  }
};

[[noreturn]] void usage(const std::string& message) {
  std::fprintf(stderr, "rapteam proxy: %s\n", message.c_str());
  throw CLI::RuntimeError(command::kExitUsage);
}

/// --sense AT:RAP:CLASS:ID[:FIELD=VALUE,...]: at AT seconds, RAP (run here) senses the belief.
struct Sensing {
  double at = 0.0;
  RapId rap;
  Belief belief;
};

Sensing parse_sense(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (int i = 0; i < 4; ++i) {
    const auto colon = text.find(':', start);
    if (colon == std::string::npos) {
      if (i == 3) {
        parts.push_back(text.substr(start));
        start = text.size() + 1;
        break;
      }
      usage(fmt::format("--sense '{}': expected AT:RAP:CLASS:ID[:FIELD=VALUE,...]", text));
    }
    parts.push_back(text.substr(start, colon - start));
    start = colon + 1;
  }
  Sensing s;
  try {
    std::size_t used = 0;
    s.at = std::stod(parts[0], &used);
    if (used != parts[0].size() || !(s.at >= 0.0 && s.at <= kMaxInputSeconds)) {
      throw std::invalid_argument("not a time");
    }
  } catch (const std::exception&) {
    usage(fmt::format("--sense '{}': '{}' is not a time in seconds from 0", text, parts[0]));
  }
  s.rap = parts[1];
  s.belief = Belief(parts[2], parts[3]);
  if (start <= text.size()) {
    const std::string fields = text.substr(start);
    std::size_t from = 0;
    while (from <= fields.size()) {
      const auto comma = std::min(fields.find(',', from), fields.size());
      const std::string field = fields.substr(from, comma - from);
      const auto eq = field.find('=');
      if (eq == std::string::npos || eq == 0) {
        usage(fmt::format("--sense '{}': '{}' is not FIELD=VALUE", text, field));
      }
      s.belief.set(field.substr(0, eq), *testing::field_value(field.substr(eq + 1), ""));
      from = comma + 1;
    }
  }
  return s;
}

/// Where this process's clock starts: at 0 (times count from its own start), or with --epoch at
/// the time since the team's epoch by this machine's system clock, from where the steady clock
/// takes over. Every process given the same --epoch then tells time on one clock (logs, status
/// lines, the times in messages such as a role's claim), as far as the machines' system clocks
/// agree (NTP). An epoch after the system clock's now (a clock behind, or an epoch chosen too
/// late) or more than kMaxInputSeconds before it is bad usage: times stay at or above 0 and
/// within what input may ask for.
Duration clock_start(const std::optional<double>& epoch) {
  if (!epoch) {
    return Duration::zero();
  }
  const auto now_us =
      std::chrono::duration_cast<Duration>(std::chrono::system_clock::now().time_since_epoch());
  // Unix seconds are beyond checked_seconds()'s range; compared as doubles first (the option's
  // check keeps them at or above 0), so that the conversion below cannot overflow.
  if (!(*epoch <= to_seconds(now_us))) {
    usage(fmt::format(
        "--epoch {}: later than this machine's system clock ({:.6f}): give every proxy of the "
        "team the same epoch, at or before the first one starts, and keep the machines' clocks "
        "in step (NTP)",
        *epoch, to_seconds(now_us)));
  }
  const Duration epoch_us(std::llround(*epoch * 1e6));
  if (epoch_us > now_us) {
    return Duration::zero();  // within the microsecond its rounding moved it
  }
  if (now_us - epoch_us > seconds(kMaxInputSeconds)) {
    usage(
        fmt::format("--epoch {}: more than {:g} seconds ago (about 31 years): choose a recent one, "
                    "such as the team's start",
                    *epoch, kMaxInputSeconds));
  }
  return now_us - epoch_us;
}

/// Log lines as JSON objects on stderr, one per line: {"time", "level", "proxy", "message"}.
class JsonLog final : public LogSink {
 public:
  JsonLog(const Executor& clock, LogLevel least) : clock_(clock), least_(least) {}
  void write(LogLevel level, std::string_view proxy, std::string_view text) override {
    if (level < least_) {
      return;
    }
    static constexpr const char* names[] = {"debug", "info", "warning", "error"};
    const json line = {{"time", to_seconds(clock_.now())},
                       {"level", names[static_cast<int>(level)]},
                       {"proxy", proxy},
                       {"message", text}};
    std::fprintf(stderr, "%s\n", line.dump().c_str());
    std::fflush(stderr);
  }

 private:
  const Executor& clock_;
  LogLevel least_;
};

/// A transport seen through one proxy's eyes: what it sent and received, counted, and what its
/// transport said of its peers, passed on. Every proxy of the process gets its own.
class CountingTransport final : public Transport {
 public:
  explicit CountingTransport(Transport& inner) : inner_(inner) {}
  void attach(const RapId& proxy, Handler handler) override {
    inner_.attach(proxy, [this, h = std::move(handler)](Message message) {
      ++received_;
      h(std::move(message));
    });
  }
  void detach(const RapId& proxy) override { inner_.detach(proxy); }
  void send(Message message) override {
    ++sent_;
    ++sent_by_type_[static_cast<std::size_t>(message.type())];
    inner_.send(std::move(message));
  }
  void on_peer_status(const RapId& proxy, PeerHandler handler) override {
    inner_.on_peer_status(proxy, std::move(handler));
  }
  std::uint64_t sent() const { return sent_; }
  std::uint64_t received() const { return received_; }
  std::uint64_t sent(MessageType type) const {
    return sent_by_type_[static_cast<std::size_t>(type)];
  }

 private:
  std::array<std::uint64_t, kMessageTypeCount> sent_by_type_{};
  Transport& inner_;
  std::uint64_t sent_ = 0;
  std::uint64_t received_ = 0;
};

struct Running {
  std::unique_ptr<CountingTransport> transport;
  std::unique_ptr<proxy::EventJournal> journal;  // outlives its proxy
  std::unique_ptr<proxy::Proxy> proxy;
};

json status_of(const Running& r) {
  json plans = json::array();
  for (const auto& [id, plan] : r.proxy->plans()) {
    plans.push_back(
        {{"plan", id},
         {"state", plan.active() ? std::string("active") : std::string(to_string(*plan.ended))},
         {"roles", plan.plan != nullptr ? plan.plan->roles.size() : 0}});
  }
  json by_type = json::object();
  for (std::size_t t = 0; t < kMessageTypeCount; ++t) {
    if (const auto n = r.transport->sent(static_cast<MessageType>(t)); n > 0) {
      by_type[std::string(to_string(static_cast<MessageType>(t)))] = n;
    }
  }
  const auto& c = r.proxy->counters();
  const json counters = {{"plans_instantiated", c.plans_instantiated},
                         {"roles_accepted", c.roles_accepted},
                         {"allocation_roles_taken", c.allocation_roles_taken},
                         {"allocations_performed", c.allocations_performed},
                         {"escalations", c.escalations},
                         {"offers_to_rap", c.offers_to_rap},
                         {"rap_timeouts", c.rap_timeouts},
                         {"conflicts_resolved", c.conflicts_resolved}};
  json roles = json::array();
  for (const RoleRef& role : r.proxy->roles_held()) {
    roles.push_back(role.str());
  }
  return {{"id", r.proxy->id()},
          {"plans_active", r.proxy->active_plan_count()},
          {"plans", plans},
          {"roles_held", roles},
          {"messages_sent", r.transport->sent()},
          {"messages_received", r.transport->received()},
          {"messages_by_type", by_type},
          {"counters", counters},
          {"peers_failed", r.proxy->peers_believed_failed()}};
}

int run_proxies(const ProxyCommandOptions& o,
                const std::shared_ptr<const proxy::AdapterRegistry>& registry,
                const CapabilityModelMaker& capability_models) {
  // Usage first (exit 2), then the files' contents (exit 1).
  if (o.proxies.empty()) {
    usage("name the proxies to run: --proxy ID (repeat it for several)");
  }
  if (!o.journal.file.empty() && o.proxies.size() != 1) {
    usage("--journal FILE is one proxy's journal: give exactly one --proxy with it");
  }
  std::vector<std::string> files = {o.roster};
  for (const auto& p : o.plans) {
    if (!fs::is_directory(p)) {
      files.push_back(p);
    }
  }
  command::require_readable_files(files);
  std::vector<Sensing> senses;
  for (const auto& text : o.senses) {
    senses.push_back(parse_sense(text));
  }
  const std::map<std::string, LogLevel> levels = {{"debug", LogLevel::Debug},
                                                  {"info", LogLevel::Info},
                                                  {"warning", LogLevel::Warning},
                                                  {"error", LogLevel::Error}};

  auto roster = top::load_roster(o.roster);
  std::vector<Diagnostic> errors = roster.errors;
  const auto plan_paths = top::plan_files({o.plans.begin(), o.plans.end()});
  Loaded<top::PlanLibrary> library;
  if (plan_paths.empty()) {
    errors.push_back({SourceLocation{o.plans.empty() ? "--plans" : o.plans.front(), 0, 0},
                      "no plan file (<TeamPlanTemplate> or <TeamPlans>) to run"});
  } else {
    library = top::load_plans(plan_paths);
    errors.insert(errors.end(), library.errors.begin(), library.errors.end());
  }
  if (errors.empty()) {
    errors = top::check_plans_against_roster(*library.value, *roster.value);
    const auto adapter_errors = registry->check(*roster.value);
    errors.insert(errors.end(), adapter_errors.begin(), adapter_errors.end());
  }
  if (!errors.empty()) {
    for (const auto& e : errors) {
      std::fprintf(stderr, "%s\n", e.str().c_str());
    }
    std::fprintf(stderr, "rapteam proxy: %zu error%s; nothing ran\n", errors.size(),
                 errors.size() == 1 ? "" : "s");
    return command::kExitFailed;
  }
  std::shared_ptr<const allocation::CapabilityModel> capabilities;
  if (!o.capability_file.empty()) {
    try {
      capabilities = capability_models(o.capability_file);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rapteam proxy: error: %s\n", e.what());
      return command::kExitFailed;
    }
  }
  auto roster_ptr = std::make_shared<const top::Roster>(std::move(*roster.value));
  auto team = std::make_shared<const state::TeamContext>(
      std::make_shared<const top::PlanLibrary>(std::move(*library.value)), roster_ptr);
  std::vector<std::string> ids;
  for (const auto& rap : roster_ptr->raps()) {
    ids.push_back(rap.id);
  }
  std::set<std::string> mine;
  for (const auto& id : o.proxies) {
    if (roster_ptr->find_rap(id) == nullptr) {
      const auto best = did_you_mean(id, ids);
      usage(fmt::format("--proxy '{}' is not a RAP of {}{}", id, o.roster,
                        best ? fmt::format("; did you mean '{}'?", *best) : std::string()));
    }
    if (!mine.insert(id).second) {
      usage(fmt::format("--proxy '{}' is named twice", id));
    }
  }
  for (const auto& s : senses) {
    if (!mine.contains(s.rap)) {
      usage(fmt::format("--sense: '{}' is not a proxy run here (--proxy)", s.rap));
    }
  }

  const Duration start = clock_start(o.epoch);
  const TimePoint begin{start};  // --sense, --duration and --until-idle count from here

  boost::asio::io_context io;
  // The io_context stops when it runs out of work; the links' threads (MQTT) post to it, and a
  // moment without a timer must not end the run: kept until the shutdown is done.
  auto work = boost::asio::make_work_guard(io);
  net::AsioExecutor executor(io, start);
  // The team's clock: the real one, or with --time-scale one that runs faster (the links and
  // the reliable transport stay on the real one: heartbeats and retries are about the network).
  ScaledExecutor scaled(executor, o.time_scale);
  Executor& team_clock = o.time_scale == 1.0 ? static_cast<Executor&>(executor) : scaled;
  JsonLog log(team_clock, levels.at(o.log_level));
  // Opened before the network: a proxy started again on its journal runs as the incarnation it
  // ran as, and its transport keeps its delivery state there (docs/journal.md).
  ProxyJournal journal;
  if (!o.journal.file.empty()) {
    journal = open_proxy_journal(o.journal, o.proxies.front(), *team);
  }
  NetworkOptions network_options = o.network();
  if (journal.incarnation) {
    network_options.incarnation = *journal.incarnation;
  }
  Network network;
  try {
    network = make_network(network_options, *roster_ptr, io, executor, log);
  } catch (const NetworkUsageError& e) {
    usage(e.message);  // exit 2
  } catch (const NetworkError& e) {
    for (const auto& d : e.errors) {
      std::fprintf(stderr, "%s\n", d.str().c_str());
    }
    std::fprintf(stderr, "rapteam proxy: %zu error%s; nothing ran\n", e.errors.size(),
                 e.errors.size() == 1 ? "" : "s");
    return command::kExitFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rapteam proxy: error: --transport %s: %s\n", o.transport.c_str(),
                 e.what());
    return command::kExitFailed;
  }

  // The team view (--web-port) is fed by the proxies' events: its observers exist before them,
  // and it outlives them.
  std::unique_ptr<ProxyTeamView> team_view;
  if (o.web.port) {
    try {
      team_view = std::make_unique<ProxyTeamView>(o.web, *roster_ptr, o.proxies, team_clock, io);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rapteam proxy: error: --web-port: %s\n", e.what());
      return command::kExitFailed;
    }
  }
  std::vector<Running> running;
  for (const auto& id : o.proxies) {
    const top::RapSpec& spec = *roster_ptr->find_rap(id);
    Running r;
    r.transport = std::make_unique<CountingTransport>(network.transport());
    std::unique_ptr<RapAdapter> adapter;
    try {
      // Its hello deadline on the real clock, as the links' timers are (--time-scale).
      adapter = spec.remote            ? net::make_remote_rap(spec, io, log, &executor)
                : spec.adapter.empty() ? std::make_unique<testing::ScriptedRap>()
                                       : registry->make(spec, roster_ptr);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: error: RAP '%s': %s\n", spec.where.str().c_str(), id.c_str(),
                   e.what());
      return command::kExitFailed;
    }
    proxy::ProxyConfig config;
    config.id = id;
    config.team = team;
    config.capabilities = capabilities;
    r.journal = std::move(journal.events);  // the one --proxy of --journal
    if (network.reliable && journal.delivery != nullptr) {
      network.reliable->keep_delivery_state(id, *journal.delivery);
    }
    r.proxy = std::make_unique<proxy::Proxy>(
        std::move(config),
        proxy::ProxyServices{team_clock, *r.transport, log, r.journal.get(),
                             team_view ? team_view->observer(id) : nullptr},
        std::move(adapter));
    running.push_back(std::move(r));
  }

  auto print_status = [&](bool final) {
    if (!o.json && !(final && !o.final_status.empty())) {
      return;
    }
    json line = {{"time", to_seconds(team_clock.now())}, {"proxies", json::array()}};
    if (final) {
      line["final"] = true;
    }
    for (const auto& r : running) {
      line["proxies"].push_back(status_of(r));
    }
    line["transport"] = network_status(network, o.proxies);
    if (final && !o.final_status.empty()) {
      // Written whole under another name first, so that a reader never sees half of it.
      const std::string part = o.final_status + ".part";
      if (std::FILE* f = std::fopen(part.c_str(), "w")) {
        std::fprintf(f, "%s\n", line.dump().c_str());
        std::fclose(f);
        std::error_code ec;
        fs::rename(part, o.final_status, ec);
      }
    }
    if (o.json) {
      std::printf("%s\n", line.dump().c_str());
      std::fflush(stdout);
    }
  };
  auto messages = [&] {
    std::uint64_t n = 0;
    for (const auto& r : running) {
      n += r.transport->sent() + r.transport->received();
    }
    return n;
  };

  bool shutting_down = false;
  int exit_status = command::kExitOk;
  auto shutdown = [&](const std::string& why) {
    if (shutting_down) {
      return;
    }
    shutting_down = true;
    log.write(LogLevel::Info, "", fmt::format("shutting down ({})", why));
    for (auto& r : running) {
      r.proxy->leave(fmt::format("its proxy is shutting down ({})", why));
    }
    executor.schedule_after(seconds(o.grace), [&] {
      for (auto& r : running) {
        r.proxy->stop();  // over a network: a Bye to every peer, and the link closed
      }
      print_status(true);
      // A moment for the link to write the Byes before the io_context stops (TCP writes what
      // was queued on close; MQTT's close waited for the broker already).
      work.reset();
      executor.schedule_after(network.tcp ? std::chrono::milliseconds(200) : Duration::zero(),
                              [&] { io.stop(); });
    });
  };
  if (network.mqtt) {
    // A broker that refuses a proxy (credentials, the ACL, TLS) will not change its mind: say
    // so and stop, exit 1. A broker not reachable yet is retried by the link.
    network.mqtt->on_connection([&](const RapId& id, const net::MqttConnection& c) {
      if (c.state == net::MqttConnection::State::Refused) {
        log.write(LogLevel::Error, id,
                  fmt::format("the broker {}:{} refused it: {}", network.mqtt->config().host,
                              network.mqtt->config().port, c.reason));
        exit_status = command::kExitFailed;
        shutdown("the broker refused " + id);
      } else if (c.state == net::MqttConnection::State::Connected) {
        log.write(LogLevel::Info, id, "connected to the broker");
      }
    });
  }

  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code& ec, int signal) {
    if (!ec) {
      shutdown(signal == SIGINT ? "SIGINT" : "SIGTERM");
    }
  });

  for (auto& r : running) {
    try {
      r.proxy->start();
    } catch (const std::exception& e) {
      // TcpLink::open: the endpoint cannot be listened on, or a key cannot be loaded.
      std::fprintf(stderr, "%s: error: RAP '%s': its proxy cannot start over %s: %s\n",
                   roster_ptr->find_rap(r.proxy->id())->where.str().c_str(), r.proxy->id().c_str(),
                   o.transport.c_str(), e.what());
      return command::kExitFailed;
    }
    if (network.reliable) {
      // Hello now and heartbeats from now on to every teammate, so that one that never answers
      // (or stops answering) is believed failed after the failure time.
      for (const auto& mate : teammates_of(*roster_ptr, r.proxy->id())) {
        network.reliable->watch(r.proxy->id(), mate);
      }
    }
    log.write(
        LogLevel::Info, r.proxy->id(),
        fmt::format("started (transport {}{})", o.transport,
                    network.tcp ? fmt::format(", listening on {}",
                                              network.tcp->local_endpoint(r.proxy->id())->str())
                                : std::string()));
  }
  if (team_view) {
    try {
      std::vector<const proxy::Proxy*> shown;
      for (const auto& r : running) {
        shown.push_back(r.proxy.get());
      }
      team_view->serve(shown, std::cerr);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rapteam proxy: error: --web-port: %s\n", e.what());
      return command::kExitFailed;
    }
  }
#if RAPTEAM_WITH_SDV
  // The voting page of every crowd RAP run here (--crowd-web-port), on the proxies' io_context;
  // destroyed before the proxies, whose RAPs they listen to.
  std::vector<std::unique_ptr<ProxyCrowdPage>> crowd_pages;
  if (o.crowd_web_port) {
    std::vector<Running*> crowds;
    for (auto& r : running) {
      if (dynamic_cast<sdv_adapter::CrowdRap*>(r.proxy->adapter()) != nullptr) {
        crowds.push_back(&r);
      }
    }
    if (crowds.empty()) {
      usage("--crowd-web-port: no --proxy here is a crowd RAP (Adapter=\"sdv.crowd\")");
    }
    if (crowds.size() > 1 && *o.crowd_web_port != 0) {
      usage(
          fmt::format("--crowd-web-port {}: {} crowd RAPs run here and each needs a port of its "
                      "own: give 0 (free ports, each printed)",
                      *o.crowd_web_port, crowds.size()));
    }
    try {
      for (Running* r : crowds) {
        crowd_pages.push_back(std::make_unique<ProxyCrowdPage>(
            CrowdPageOptions{o.web.address, *o.crowd_web_port},
            *roster_ptr->find_rap(r->proxy->id()),
            *dynamic_cast<sdv_adapter::CrowdRap*>(r->proxy->adapter()), executor, io, std::cerr));
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rapteam proxy: error: --crowd-web-port: %s\n", e.what());
      return command::kExitFailed;
    }
  }
#endif
  double last_sense = 0.0;
  for (auto& s : senses) {
    last_sense = std::max(last_sense, s.at);
    proxy::Proxy* target = nullptr;
    for (auto& r : running) {
      if (r.proxy->id() == s.rap) {
        target = r.proxy.get();
      }
    }
    executor.schedule_at(begin + seconds(s.at), [target, belief = s.belief] {
      target->inject(belief, state::Origin::Rap);
    });
  }
  // The status line each second, and the bounds.
  std::function<void()> tick;
  std::uint64_t seen = 0;
  TimePoint quiet_since = begin;
  int ticks = 0;
  tick = [&] {
    if (shutting_down) {
      return;
    }
    ++ticks;
    if (ticks % 10 == 0) {
      print_status(false);
    }
    const TimePoint now = executor.now();
    if (const std::uint64_t n = messages(); n != seen) {
      seen = n;
      quiet_since = now;
    }
    // A message still waiting for its acknowledgement (a retry due, a broker not reached yet) is
    // not idleness: the quiet time starts once every message reached its teammate.
    if (network.reliable && network.reliable->awaiting_acknowledgement() > 0) {
      quiet_since = now;
    }
    if (o.duration > 0 && now >= begin + seconds(o.duration)) {
      shutdown("--duration");
      return;
    }
    if (o.until_idle > 0 && now >= begin + seconds(last_sense) &&
        now - quiet_since >= seconds(o.until_idle)) {
      shutdown("--until-idle");
      return;
    }
    executor.schedule_after(std::chrono::milliseconds(100), tick);
  };
  executor.schedule_after(std::chrono::milliseconds(100), tick);
  io.run();
  if (!o.json) {
    for (const auto& r : running) {
      std::printf("%s: %zu plan(s) known, %llu message(s) sent, %llu received\n",
                  r.proxy->id().c_str(), r.proxy->plans().size(),
                  static_cast<unsigned long long>(r.transport->sent()),
                  static_cast<unsigned long long>(r.transport->received()));
    }
  }
  return exit_status;
}

}  // namespace

void add_proxy_command(CLI::App& app, std::shared_ptr<const proxy::AdapterRegistry> adapters,
                       CapabilityModelMaker capability_models) {
  auto options = std::make_shared<ProxyCommandOptions>();
  auto* cmd = app.add_subcommand(
      "proxy",
      "Run one or more proxies on the real clock, each with its RAP attached through the "
      "adapter registry, until SIGINT/SIGTERM, --duration or --until-idle");
  cmd->add_option("--roster", options->roster, "The team's roster (<Roster>)")->required();
  add_proxy_journal_options(*cmd, options->journal);
  cmd->add_option("--plans", options->plans,
                  "Plan files, or folders whose *.xml plan files are all loaded")
      ->required();
  cmd->add_option("--proxy", options->proxies,
                  "A RAP of the roster whose proxy runs here (repeat for several)")
      ->required();
  cmd->add_option("--transport", options->transport,
                  "memory: the proxies of this process through the in-process transport; tcp: "
                  "direct TCP with mutual TLS between the roster's <Endpoint>s (--keys); mqtt: "
                  "through the roster's <Broker>, each RAP with its <Credentials> "
                  "(docs/deployment.md)")
      ->check(CLI::IsMember({"memory", "tcp", "mqtt"}));
  cmd->add_option("--keys", options->keys,
                  "--transport tcp: the folder `rapteam keys --out DIR` wrote (ca.crt and "
                  "proxies/<id>.crt, .key for the proxies run here)");
  cmd->add_flag("--plain-tcp-for-loopback-benchmarks", options->plain_tcp,
                "--transport tcp without TLS: unencrypted and unauthenticated, for loopback "
                "benchmarks and tests only, never a team");
  cmd->add_option(
         "--failure-time", options->failure_time,
         "Seconds a teammate's proxy may be silent before it is believed failed and its "
         "RAP's roles are reallocated (tcp: heartbeats; mqtt: the broker's keep-alive is "
         "set to two thirds of it, at least 5 s, and a killed proxy's last will goes at once)")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cmd->add_option("--epoch", options->epoch,
                  "The team's clock epoch in Unix seconds (e.g. `date +%s` once, before the "
                  "first proxy starts), the same for every process: times in logs, status lines "
                  "and messages then count from it on every machine (system clocks kept by "
                  "NTP); without it each process counts from its own start")
      ->check(CLI::Range(0.0, 1e11));
  cmd->add_option("--fault-drop", options->fault_drop,
                  "For tests: the probability that a frame sent is lost, injected under the "
                  "reliable transport (net::FaultInjectingLink); memory then runs over "
                  "net::MemoryLink under the reliable transport")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--fault-duplicate", options->fault_duplicate,
                  "For tests: the probability that a frame not lost is sent twice")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--fault-seed", options->fault_seed,
                  "For tests: the seed of the injected faults (the same seed, the same faults "
                  "for the same frames sent)")
      ->capture_default_str();
  cmd->add_option("--sense", options->senses,
                  "AT:RAP:CLASS:ID[:FIELD=VALUE,...]: at AT seconds the RAP (run here) senses "
                  "the belief, e.g. 0.5:brigade-1:Fire:b3:location=b3,extinguished=false");
  cmd->add_flag("--json", options->json,
                "Print a status line per second on stdout (plans, roles held, messages, peers "
                "believed failed), and a last one with \"final\": true");
  cmd->add_option("--duration", options->duration, "Stop after this many seconds (0: never)")
      ->check(CLI::Range(0.0, kMaxInputSeconds));
  cmd->add_option("--until-idle", options->until_idle,
                  "Stop once the last --sense is done, no message was sent or received for "
                  "this many seconds and none awaits a teammate's acknowledgement (0: off)")
      ->check(CLI::Range(0.0, kMaxInputSeconds));
  cmd->add_option("--grace", options->grace,
                  "Seconds a shutdown waits for the proxies' last messages (default 0.5)")
      ->check(CLI::Range(0.0, 60.0));
  cmd->add_option("--web-port", options->web.port,
                  "Serve the read-only team view of every --proxy on this port, on the proxies' "
                  "io_context (0: any free port; each view's address is printed: "
                  "team.html?proxy=ID)")
      ->check(CLI::Range(0, 65535));
#if RAPTEAM_WITH_SDV
  cmd->add_option("--crowd-web-port", options->crowd_web_port,
                  "Serve the voting page of the crowd RAP (Adapter=\"sdv.crowd\") run here on "
                  "this port, on the proxies' io_context (0: any free port; its address is "
                  "printed); its token is the crowd RAP's roster <Web TokenFile>, else a new one")
      ->check(CLI::Range(0, 65535));
#endif
  cmd->add_option("--web-address", options->web.address,
                  "--web-port, --crowd-web-port: the address they listen on (loopback unless "
                  "told)")
      ->capture_default_str();
  cmd->add_option("--web-token-file", options->web.token_file,
                  "--web-port: the file whose first line is its token (default: the RAP's roster "
                  "<Web TokenFile>, else a new one, printed in the address)");
  cmd->add_option("--time-scale", options->time_scale,
                  "The proxies' clock runs this many times as fast as the real one (their "
                  "timers, times in messages and logs; heartbeats stay real): `rapteam run "
                  "--processes` runs 30 s of team time per --step-seconds")
      ->check(CLI::Range(0.001, 100000.0))
      ->capture_default_str();
  cmd->add_option("--final-status", options->final_status,
                  "FILE: at the end, write the last status line (as --json prints it, with "
                  "counters and messages by type) to FILE");
  if (capability_models) {
    cmd->add_option("--rescue-scenario", options->capability_file,
                    "SCENARIO.xml: the proxies estimate capabilities with the rescue team's model "
                    "on this scenario's city (distance and water, docs/rescue.md), as `rapteam "
                    "run` does; `rapteam run --processes` passes it");
  }
  cmd->add_option("--log-level", options->log_level,
                  "Least level logged on stderr (JSON lines): debug, info, warning, error")
      ->check(CLI::IsMember({"debug", "info", "warning", "error"}));
  cmd->footer(
      "A shutdown (SIGINT, SIGTERM, --duration, --until-idle) hands every role back to "
      "the team and tells the teammates before the proxies stop; it exits 0.\nSee "
      "docs/deployment.md.");
  cmd->callback([options, adapters, capability_models] {
    const int status = run_proxies(*options, adapters, capability_models);
    if (status != command::kExitOk) {
      throw CLI::RuntimeError(status);
    }
  });
}

}  // namespace rapteam::cli
