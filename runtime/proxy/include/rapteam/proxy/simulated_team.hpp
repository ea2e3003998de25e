// A whole team in one process: one proxy per RAP of the roster, all on one simulated executor
// and one in-process transport, each with the adapter a factory makes for it. This is what plan
// tests, `rapteam bench allocate` and scenario runs are built on; the proxies are the same ones a
// deployment would run with its own Transport and Executor.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/comm/in_process_transport.hpp>
#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/proxy/proxy.hpp>

namespace rapteam::proxy {

/// Makes the adapter for a RAP (by its roster entry, typically by its Adapter name); may return
/// null for a RAP that has none.
using AdapterFactory = std::function<std::unique_ptr<RapAdapter>(const top::RapSpec&)>;

struct SimulatedTeamOptions {
  std::uint64_t seed = 1;       ///< the network's loss draws
  comm::LinkConfig link;        ///< every link, unless overridden on the transport
  coordination::Params params;  ///< every proxy's
  std::shared_ptr<const allocation::CapabilityModel> capabilities;  ///< null: the roster's
  LogSink* log = nullptr;                                           ///< null: discard
  bool trace = false;  ///< record every message (InProcessTransport::trace)
  /// Makes the journal of a RAP's proxy (docs/journal.md); null, or a null journal: none. Called
  /// when the team is built and again for each restart(), so that a restarted proxy reads the
  /// same journal anew.
  std::function<std::unique_ptr<EventJournal>(const top::RapSpec&)> journals;
  /// Null, or the observer of each RAP's proxy (ProxyServices::observer; null for none), which
  /// must outlive the team.
  std::function<EventObserver*(const top::RapSpec&)> observers;
};

class SimulatedTeam {
 public:
  SimulatedTeam(std::shared_ptr<const top::PlanLibrary> plans,
                std::shared_ptr<const top::Roster> roster, AdapterFactory adapters,
                SimulatedTeamOptions options = {});

  /// Starts every proxy, in roster order.
  void start();

  /// The proxy of a RAP; throws std::out_of_range for an unknown id.
  Proxy& proxy(std::string_view id);
  const Proxy& proxy(std::string_view id) const;
  std::vector<std::unique_ptr<Proxy>>& proxies() { return proxies_; }
  const std::vector<std::unique_ptr<Proxy>>& proxies() const { return proxies_; }

  comm::SimulatedExecutor& executor() { return executor_; }
  comm::InProcessTransport& transport() { return transport_; }
  const state::TeamContext& context() const { return *context_; }

  /// The proxy of `id` dies (as with SIGKILL): it and its journal are destroyed at once, nothing
  /// of the input it may be handling acts, messages for it are dropped until restart(). Its RAP
  /// (the adapter) outlives it. Throws std::out_of_range for an unknown id.
  void crash(std::string_view id);
  /// Starts `id`'s proxy again, after crash(): a new proxy on a journal made anew, which recovers
  /// from it, with the RAP it had. Throws std::logic_error when it is not crashed.
  void restart(std::string_view id);

  /// The RAP `id` senses `belief` (it goes on that proxy's blackboard as a RAP observation).
  void sense(std::string_view id, Belief belief);

  void run_for(Duration duration) { executor_.run_for(duration); }
  /// Runs until nothing is left to do, or `limit` tasks ran; returns whether it went idle.
  bool run_until_idle(std::size_t limit = 10'000'000);

 private:
  NullLogSink null_log_;
  std::shared_ptr<const state::TeamContext> context_;
  comm::SimulatedExecutor executor_;
  comm::InProcessTransport transport_;
  ProxyConfig config_of(const top::RapSpec& spec) const;
  std::unique_ptr<Proxy> make_proxy(std::size_t index, std::unique_ptr<RapAdapter> adapter);

  SimulatedTeamOptions options_;
  LogSink* log_;
  std::vector<std::unique_ptr<EventJournal>> journals_;  // by roster index; before proxies_
  std::vector<std::unique_ptr<RapAdapter>> crashed_;     // the RAPs of crashed proxies
  std::vector<std::unique_ptr<Proxy>> proxies_;
  std::map<std::string, std::size_t, std::less<>> by_id_;
};

}  // namespace rapteam::proxy
