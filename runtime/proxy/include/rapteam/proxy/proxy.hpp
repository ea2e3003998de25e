// A proxy (seed 003, Figure 3): the five components around one RAP. State, Coordination,
// Adjustable Autonomy and role allocation (the runtime's internal ProxyState and Semantics, which
// this header does not expose), Communication (an injected Transport) and the RAP Interface (an
// injected RapAdapter). Every event - a message, an observation or answer from the RAP, a timer -
// is handled one at a time on the injected Executor and followed by the settle loop, so the same
// proxy code runs in a simulation of thousands or alone, whatever Transport and Executor it is
// given.
//
// What a proxy holds is read through its queries, never its internals.
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/allocation/capability_model.hpp>
#include <rapteam/coordination/params.hpp>
#include <rapteam/interfaces/executor.hpp>
#include <rapteam/interfaces/log_sink.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/interfaces/transport.hpp>
#include <rapteam/proxy/event_journal.hpp>
#include <rapteam/semantics/views.hpp>
#include <rapteam/state/blackboard.hpp>
#include <rapteam/state/plan_instance.hpp>
#include <rapteam/state/team_context.hpp>

namespace rapteam::proxy {

struct ProxyConfig {
  RapId id;                                        ///< the RAP this proxy serves
  std::shared_ptr<const state::TeamContext> team;  ///< plans and roster, shared
  coordination::Params params;
  std::shared_ptr<const allocation::CapabilityModel> capabilities;  ///< null: the roster's
};

/// Told of every input a proxy handled (its rules fired, its state settled, its effects acted):
/// what a live view of the team (rapteam::web's team view) or a trace is fed by.
class EventObserver {
 public:
  virtual ~EventObserver() = default;
  /// On the proxy's executor, right after `event` was handled; `sent` are the messages its
  /// handling sent, in order. Never called for the inputs a journal replays at start(). May read
  /// the proxy's queries; must not call into the proxy otherwise.
  virtual void handled(const Event& event, const std::vector<Message>& sent) = 0;
};

/// The seams a proxy is given: time and timers, the network, the log, and optionally a journal
/// and an observer.
struct ProxyServices {
  Executor& executor;
  Transport& transport;
  LogSink& log;
  /// Null: nothing is made durable. Otherwise every input is committed to it before the proxy
  /// acts on it, and start() first recovers what it holds (docs/journal.md). Must outlive the
  /// proxy.
  EventJournal* journal = nullptr;
  /// Null: nobody watches. Must outlive the proxy.
  EventObserver* observer = nullptr;
};

class Proxy {
 public:
  /// `adapter` may be null (a proxy with no RAP attached yet never gets answers when it asks).
  /// Throws std::invalid_argument when `config.team` is null or `config.id` is not in its roster.
  Proxy(ProxyConfig config, ProxyServices services, std::unique_ptr<RapAdapter> adapter);
  ~Proxy();
  Proxy(const Proxy&) = delete;
  Proxy& operator=(const Proxy&) = delete;

  /// Attaches to the transport (messages that arrived earlier are delivered now) and the adapter.
  /// With a journal: first replays every input it holds (no effect acts: no message is sent, the
  /// RAP is not called), sets again the timers still pending (one overdue fires at once), then,
  /// attached, tells the RAP what it holds and asks it again what is open (Semantics::retell_rap)
  /// and sends the last input's messages when the journal cannot tell they were sent.
  void start();
  /// Detaches from the transport; later messages are dropped and pending timers do nothing.
  void stop();
  /// A clean shutdown's first half: hands its RAP's roles and the role-allocation roles it holds
  /// to teammates and tells the teammates it shares plans with that its RAP is gone (an event of
  /// its own; the messages are sent when it runs). Call stop() once the transport sent them.
  void leave(std::string reason = "its proxy is shutting down");
  bool started() const { return started_; }

  /// Puts a belief on the blackboard as if `origin` had posted it (a test, a scenario driver).
  /// Handled as an event of its own, after whatever is already due.
  void inject(Belief belief, state::Origin origin = state::Origin::Rap);

  const RapId& id() const { return config_.id; }
  RapAdapter* adapter() { return adapter_.get(); }
  /// Gives up the adapter (the proxy then has none): a simulation that "crashes" a proxy keeps
  /// its RAP, which outlives its proxy, for the proxy restarted from the journal.
  std::unique_ptr<RapAdapter> release_adapter() { return std::move(adapter_); }
  /// The inputs start() replayed from the journal (0 without one, or on a new journal).
  std::size_t recovered_events() const { return recovered_; }
  /// The context the adapter talks through (tests may call it as the RAP would).
  RapContext& context();

  // Queries: what tests, tools and adapters may read of what the proxy holds. Each answers as of
  // the last event handled (events run whole, so never half-way through one). A pointer or
  // reference returned stays valid until the next event runs on the executor or the proxy is
  // destroyed; copy what must outlive that.

  /// The counts this proxy has kept since it was built (each only grows).
  const ProxyCounters& counters() const;
  /// The belief of class `cls` with identity `id` on this proxy's blackboard (sensed, injected or
  /// learnt from a teammate), or null if it has none.
  const state::BeliefRecord* belief(std::string_view cls, std::string_view id) const;
  /// Calls `visit` for every belief on the blackboard, in no particular order.
  void for_each_belief(const std::function<void(const state::BeliefRecord&)>& visit) const;
  /// The plan instance with this id (state::plan_instance_id) as this proxy knows it - active or
  /// ended, with its roles, their holders and states - or null if it never knew it.
  const state::PlanInstance* plan(std::string_view id) const;
  /// Every plan instance this proxy knows, active and ended, by id.
  const std::map<std::string, state::PlanInstance, std::less<>>& plans() const;
  /// How many of the plan instances it knows are active.
  std::size_t active_plan_count() const;
  /// The RAP this proxy believes holds `role` (assigned to it, or done by it); empty when the
  /// role is open or waiting, or the plan or label is unknown here.
  std::optional<RapId> holder(const RoleRef& role) const;
  /// The domain roles this proxy's own RAP holds now (roles it took and has not released).
  const std::set<RoleRef>& roles_held() const;
  /// The role-allocation roles (seed 003, Algorithm 3) this proxy holds now, one per role at
  /// most, in role order; empty when it is allocating nothing.
  std::vector<TaskView> tasks() const;
  /// The teammates whose proxies this proxy believes failed (the transport said
  /// PeerStatus::Failed and nothing since said they are back), in id order.
  std::vector<RapId> peers_believed_failed() const;

 private:
  class Context;
  class Hooks;
  struct Impl;

  /// Runs `event` as its own task on the executor, then settles; does nothing once stopped.
  void enqueue(Event event);
  void handle(const Message& message);
  void peer_status(const RapId& peer, PeerStatus status);
  /// Handles one input now: applies it and settles, commits it, then acts on its effects.
  void run(Event event);
  /// The input's state changes (the rules, then settle), effects buffered or muted.
  void apply(const Event& event);
  /// Performs the buffered effects of the input just committed, in the order the rules made them.
  void act();
  void recover(JournalContents contents);

  ProxyConfig config_;
  ProxyServices services_;
  std::unique_ptr<RapAdapter> adapter_;
  std::unique_ptr<Impl> impl_;   // the ProxyState, the Semantics and the seams they act through
  std::shared_ptr<bool> alive_;  // tasks on the executor check it: a stopped proxy does nothing
  bool started_ = false;
  std::size_t recovered_ = 0;
};

}  // namespace rapteam::proxy
