// A proxy (seed 003, Figure 3): the five components around one RAP. State (the ProxyState),
// Coordination, Adjustable Autonomy and role allocation (the Semantics), Communication (an
// injected Transport) and the RAP Interface (an injected RapAdapter). Every event - a message, an
// observation or answer from the RAP, a timer - is handled one at a time on the injected Executor
// and followed by the settle loop, so the same proxy code runs in a simulation of thousands or
// alone, whatever Transport and Executor it is given.
#pragma once

#include <memory>
#include <string>

#include <rapteam/allocation/capability_model.hpp>
#include <rapteam/coordination/params.hpp>
#include <rapteam/interfaces/executor.hpp>
#include <rapteam/interfaces/log_sink.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/interfaces/transport.hpp>
#include <rapteam/semantics/proxy_state.hpp>
#include <rapteam/semantics/semantics.hpp>
#include <rapteam/state/team_context.hpp>

namespace rapteam::proxy {

struct ProxyConfig {
  RapId id;                                        ///< the RAP this proxy serves
  std::shared_ptr<const state::TeamContext> team;  ///< plans and roster, shared
  coordination::Params params;
  std::shared_ptr<const allocation::CapabilityModel> capabilities;  ///< null: the roster's
};

/// The seams a proxy is given: time and timers, the network, the log.
struct ProxyServices {
  Executor& executor;
  Transport& transport;
  LogSink& log;
};

class Proxy {
 public:
  /// `adapter` may be null (a proxy with no RAP attached yet never gets answers when it asks).
  /// Throws std::invalid_argument when `config.id` is not in the roster.
  Proxy(ProxyConfig config, ProxyServices services, std::unique_ptr<RapAdapter> adapter);
  ~Proxy();
  Proxy(const Proxy&) = delete;
  Proxy& operator=(const Proxy&) = delete;

  /// Attaches to the transport (messages that arrived earlier are delivered now) and the adapter.
  void start();
  /// Detaches from the transport; later messages are dropped and pending timers do nothing.
  void stop();
  bool started() const { return started_; }

  /// Puts a belief on the blackboard as if `origin` had posted it (a test, a scenario driver).
  /// Handled as an event of its own, after whatever is already due.
  void inject(Belief belief, state::Origin origin = state::Origin::Rap);

  const RapId& id() const { return config_.id; }
  const ProxyState& state() const { return state_; }
  const Semantics& semantics() const { return semantics_; }
  RapAdapter* adapter() { return adapter_.get(); }
  /// The context the adapter talks through (tests may call it as the RAP would).
  RapContext& context();

 private:
  class Context;
  class Hooks;

  /// Runs `event` as its own task on the executor, then settles; does nothing once stopped.
  template <typename F>
  void enqueue(F&& event);
  void handle(const Message& message);

  ProxyConfig config_;
  ProxyServices services_;
  std::unique_ptr<RapAdapter> adapter_;
  std::shared_ptr<const allocation::CapabilityModel> capabilities_;
  ProxyState state_;
  std::unique_ptr<Hooks> hooks_;
  Semantics semantics_;
  std::unique_ptr<Context> context_;
  std::shared_ptr<bool> alive_;  // tasks on the executor check it: a stopped proxy does nothing
  bool started_ = false;
};

}  // namespace rapteam::proxy
