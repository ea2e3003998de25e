#include <functional>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include <rapteam/proxy/proxy.hpp>
#include <rapteam/semantics/proxy_state.hpp>
#include <rapteam/semantics/semantics.hpp>

namespace rapteam::proxy {

namespace {

// The null check comes before anything reads the team context.
ProxyConfig checked(ProxyConfig config) {
  if (!config.team) {
    throw std::invalid_argument("a proxy needs a team context");
  }
  if (config.team->roster().find_rap(config.id) == nullptr) {
    throw std::invalid_argument(fmt::format("RAP '{}' is not in the roster", config.id));
  }
  if (!config.capabilities) {
    config.capabilities = std::make_shared<const allocation::RosterCapabilityModel>();
  }
  return config;
}

}  // namespace

// The Effects of the Semantics, routed to the injected seams. With a journal, while an input is
// handled its messages and RAP calls are buffered, so that they act only once the input is
// committed (write-ahead); while the journal is replayed they are muted, because they acted
// before. Without a journal they act at once, as the rules make them (so an adapter that reads
// RapContext::teammates() from inside offer() sees the state mid-settle, as it always did).
class Proxy::Hooks final : public Effects {
 public:
  explicit Hooks(Proxy& proxy) : proxy_(proxy) {}

  void send(Message message) override;
  void ask_rap(OfferId offer, const RoleInfo& role) override {
    rap_call([offer, role](RapAdapter& a) { a.offer(offer, role); });
  }
  void withdraw_offer(OfferId offer) override {
    rap_call([offer](RapAdapter& a) { a.withdraw(offer); });
  }
  void tell_rap(const RoleInfo& role) override {
    rap_call([role](RapAdapter& a) { a.assigned(role); });
  }
  void revoke_rap(const RoleInfo& role, RevokeReason reason) override {
    rap_call([role, reason](RapAdapter& a) { a.revoked(role, reason); });
  }
  void tell_teammate_free(const RapId& teammate, std::vector<RoleRef> roles) override {
    // Moved, not copied: an expert's proxy may hold thousands of roles a teammate is free for.
    rap_call(
        [teammate, roles = std::move(roles)](RapAdapter& a) { a.teammate_free(teammate, roles); });
  }
  Executor::TimerId schedule(Duration delay, Timer timer) override;
  void cancel(Executor::TimerId id) override;
  TimePoint now() const override;
  void log(LogLevel level, std::string_view text) override;

 private:
  void rap_call(std::function<void(RapAdapter&)> call);
  Proxy& proxy_;
};

// What the adapter sees. Every call becomes an event of its own, so an adapter may call back from
// inside offer() or assigned() without re-entering the proxy's reasoning.
class Proxy::Context final : public RapContext {
 public:
  explicit Context(Proxy& proxy) : proxy_(proxy) {}

  const RapId& rap() const override { return proxy_.config_.id; }
  TimePoint now() const override { return proxy_.services_.executor.now(); }
  Executor& executor() override { return proxy_.services_.executor; }

  void observe(Belief belief) override {
    Event e = of(Event::Kind::Observation);
    e.belief = std::move(belief);
    proxy_.enqueue(std::move(e));
  }
  void answer(OfferId offer, bool accept) override {
    Event e = of(Event::Kind::Answer);
    e.offer = offer;
    e.accept = accept;
    proxy_.enqueue(std::move(e));
  }
  void progress(const RoleRef& role, double fraction) override {
    Event e = of(Event::Kind::Progress);
    e.role = role;
    e.value = fraction;
    proxy_.enqueue(std::move(e));
  }
  void done(const RoleRef& role) override {
    Event e = of(Event::Kind::Done);
    e.role = role;
    proxy_.enqueue(std::move(e));
  }
  void give_up(const RoleRef& role, std::string reason) override {
    Event e = of(Event::Kind::GiveUp);
    e.role = role;
    e.text = std::move(reason);
    proxy_.enqueue(std::move(e));
  }
  void report_capability(std::string capability, double value) override {
    Event e = of(Event::Kind::Capability);
    e.text = std::move(capability);
    e.value = value;
    proxy_.enqueue(std::move(e));
  }
  void report_state(std::vector<Field> state) override {
    Event e = of(Event::Kind::State);
    e.fields = std::move(state);
    proxy_.enqueue(std::move(e));
  }
  void failed(std::string reason) override {
    Event e = of(Event::Kind::RapFailed);
    e.text = std::move(reason);
    proxy_.enqueue(std::move(e));
  }
  void assign(const RoleRef& role, const RapId& rap) override {
    Event e = of(Event::Kind::Assign);
    e.role = role;
    e.peer = rap;
    proxy_.enqueue(std::move(e));
  }
  void drop(const RoleRef& role) override {
    Event e = of(Event::Kind::Drop);
    e.role = role;
    proxy_.enqueue(std::move(e));
  }
  void decide(const std::string& plan, std::optional<Termination> end) override {
    Event e = of(Event::Kind::Decide);
    e.text = plan;
    e.end = end;
    proxy_.enqueue(std::move(e));
  }
  std::vector<TeammateView> teammates(const RoleRef& role) const override;

 private:
  static Event of(Event::Kind kind) {
    Event e;
    e.kind = kind;
    return e;
  }
  Proxy& proxy_;
};

// The state and rules behind the proxy's narrow face, with the seams they act through.
struct Proxy::Impl {
  Impl(Proxy& proxy, const ProxyConfig& config)
      : state(config.team->input_fields()),
        hooks(proxy),
        semantics(state, *config.team, config.params, *config.capabilities, hooks),
        context(proxy) {
    state.me.spec = config.team->roster().find_rap(config.id);
    state.me.index = *config.team->roster().rap_index(config.id);
    state.team.attach(*config.team);
  }

  /// A timer the rules set, by the proxy's own number for it: numbers, unlike the executor's
  /// ids, come out the same when the journal is replayed.
  struct PendingTimer {
    TimePoint due;
    Timer timer;
    Executor::TimerId scheduled = 0;  // on the executor; 0 while replaying
  };
  /// One effect of the input being handled: a message (an index into `outbox`) or a RAP call.
  struct Action {
    std::size_t message = 0;
    std::function<void(RapAdapter&)> rap_call;  // empty for a message
  };

  ProxyState state;
  Hooks hooks;
  Semantics semantics;
  Context context;
  std::map<std::uint64_t, PendingTimer> timers;
  std::uint64_t next_timer = 0;
  bool replaying = false;
  TimePoint replay_now{};  // the time of the input being replayed
  /// The proxy's clock is its executor's plus this. A process started again reads 0 on its new
  /// executor, and the proxy's time must not go back past its journal's last input: after
  /// recovery the offset carries its clock on from there (0 in a simulation, whose clock goes on).
  Duration offset{0};
  TimePoint now(const Executor& executor) const {
    return replaying ? replay_now : executor.now() + offset;
  }
  std::vector<Message> outbox;
  std::vector<Action> actions;
  std::vector<Message> observed;  // what the input being handled sent, for the observer
};

void Proxy::Hooks::send(Message message) {
  Impl& impl = *proxy_.impl_;
  if (impl.replaying) {
    return;
  }
  message.from = proxy_.config_.id;
  if (proxy_.services_.observer != nullptr) {
    impl.observed.push_back(message);
  }
  if (proxy_.services_.journal == nullptr) {
    // Nothing to commit first: sent at once, as the rules make it.
    proxy_.services_.transport.send(std::move(message));
    return;
  }
  impl.outbox.push_back(std::move(message));
  impl.actions.push_back(Impl::Action{impl.outbox.size() - 1, {}});
}

void Proxy::Hooks::rap_call(std::function<void(RapAdapter&)> call) {
  Impl& impl = *proxy_.impl_;
  if (impl.replaying || !proxy_.adapter_) {
    return;
  }
  if (proxy_.services_.journal == nullptr) {
    call(*proxy_.adapter_);  // as sent: at once without a journal
    return;
  }
  impl.actions.push_back(Impl::Action{0, std::move(call)});
}

Executor::TimerId Proxy::Hooks::schedule(Duration delay, Timer timer) {
  Impl& impl = *proxy_.impl_;
  const std::uint64_t number = ++impl.next_timer;
  Impl::PendingTimer pending{now() + delay, std::move(timer), 0};
  if (!impl.replaying) {
    pending.scheduled = proxy_.services_.executor.schedule_at(
        pending.due - impl.offset,
        [alive = std::weak_ptr<bool>(proxy_.alive_), proxy = &proxy_, number] {
          if (auto token = alive.lock(); token && *token) {
            Event e;
            e.kind = Event::Kind::Timer;
            e.timer = number;
            proxy->run(std::move(e));
          }
        });
  }
  impl.timers.emplace(number, std::move(pending));
  return number;
}

void Proxy::Hooks::cancel(Executor::TimerId id) {
  Impl& impl = *proxy_.impl_;
  auto it = impl.timers.find(id);
  if (it == impl.timers.end()) {
    return;
  }
  if (it->second.scheduled != 0) {
    proxy_.services_.executor.cancel(it->second.scheduled);
  }
  impl.timers.erase(it);
}

TimePoint Proxy::Hooks::now() const {
  return proxy_.impl_->now(proxy_.services_.executor);
}

void Proxy::Hooks::log(LogLevel level, std::string_view text) {
  // A replay says again what was said when the inputs were first handled.
  if (!proxy_.impl_->replaying) {
    proxy_.services_.log.write(level, proxy_.config_.id, text);
  }
}

std::vector<TeammateView> Proxy::Context::teammates(const RoleRef& role) const {
  return proxy_.impl_->semantics.teammates(role);
}

Proxy::Proxy(ProxyConfig config, ProxyServices services, std::unique_ptr<RapAdapter> adapter)
    : config_(checked(std::move(config))),
      services_(services),
      adapter_(std::move(adapter)),
      impl_(std::make_unique<Impl>(*this, config_)),
      alive_(std::make_shared<bool>(false)) {}

Proxy::~Proxy() {
  *alive_ = false;
  if (started_) {
    services_.transport.detach(config_.id);
  }
}

void Proxy::start() {
  if (started_) {
    return;
  }
  started_ = true;
  *alive_ = true;
  std::vector<Message> unsent;
  if (services_.journal != nullptr) {
    JournalContents contents = services_.journal->load();
    unsent = std::move(contents.unsent);
    recover(std::move(contents));
  }
  services_.transport.attach(config_.id, [this](Message message) { handle(message); });
  services_.transport.on_peer_status(
      config_.id, [this](const RapId& peer, PeerStatus status) { peer_status(peer, status); });
  if (adapter_) {
    adapter_->attach(impl_->context);
  }
  if (recovered_ > 0) {
    impl_->semantics.retell_rap();
    for (Message& message : unsent) {
      impl_->hooks.send(std::move(message));
    }
    act();
  }
  impl_->observed.clear();  // the observer hears of inputs handled from now on
}

void Proxy::recover(JournalContents contents) {
  Impl& impl = *impl_;
  impl.replaying = true;
  for (const Event& event : contents.events) {
    impl.replay_now = event.at;
    apply(event);
  }
  impl.replaying = false;
  recovered_ = contents.events.size();
  if (!contents.events.empty() && contents.events.back().at > services_.executor.now()) {
    impl.offset = contents.events.back().at - services_.executor.now();
  }
  // The timers still pending, on the executor now; one that fell due while the proxy was down
  // fires at once (the executor runs a task due in the past now).
  for (auto& [number, pending] : impl.timers) {
    pending.scheduled = services_.executor.schedule_at(
        pending.due - impl.offset, [alive = std::weak_ptr<bool>(alive_), this, number = number] {
          if (auto token = alive.lock(); token && *token) {
            Event e;
            e.kind = Event::Kind::Timer;
            e.timer = number;
            run(std::move(e));
          }
        });
  }
}

void Proxy::stop() {
  if (!started_) {
    return;
  }
  started_ = false;
  *alive_ = false;
  services_.transport.detach(config_.id);
}

RapContext& Proxy::context() {
  return impl_->context;
}

void Proxy::enqueue(Event event) {
  services_.executor.post(
      [alive = std::weak_ptr<bool>(alive_), this, event = std::move(event)]() mutable {
        if (auto token = alive.lock(); token && *token) {
          run(std::move(event));
        }
      });
}

void Proxy::run(Event event) {
  Impl& impl = *impl_;
  event.at = impl.now(services_.executor);
  apply(event);
  if (services_.journal != nullptr) {
    try {
      services_.journal->commit(event, impl.outbox);
    } catch (...) {
      // Not committed: nothing of it acts (the proxy is expected to stop; docs/journal.md).
      impl.outbox.clear();
      impl.actions.clear();
      throw;
    }
  }
  act();
  if (services_.observer != nullptr) {
    std::vector<Message> sent = std::move(impl.observed);
    impl.observed.clear();
    services_.observer->handled(event, sent);
  }
}

void Proxy::act() {
  Impl& impl = *impl_;
  std::vector<Message> outbox = std::move(impl.outbox);
  std::vector<Impl::Action> actions = std::move(impl.actions);
  impl.outbox.clear();
  impl.actions.clear();
  for (Impl::Action& action : actions) {
    if (action.rap_call) {
      if (adapter_) {
        action.rap_call(*adapter_);
      }
    } else {
      services_.transport.send(std::move(outbox[action.message]));
    }
  }
  if (services_.journal != nullptr && !outbox.empty()) {
    services_.journal->sent();
  }
}

void Proxy::apply(const Event& e) {
  Semantics& s = impl_->semantics;
  using Kind = Event::Kind;
  switch (e.kind) {
    case Kind::Message:
      if (!e.message) {
        return;
      }
      if (s.believes_failed(e.message->from)) {
        // A message is a sign of life: a peer that sends again is back, whether or not the
        // transport has said so yet (docs/role-allocation.md, "When a teammate's proxy fails").
        s.on_peer_back(e.message->from);
      }
      s.on_message(*e.message);
      break;
    case Kind::PeerFailed:
      s.on_peer_failed(e.peer);
      break;
    case Kind::PeerBack:
      s.on_peer_back(e.peer);
      break;
    case Kind::Observation:
      s.on_observation(e.belief);
      break;
    case Kind::Injected:
      s.on_injected(e.belief, e.origin);
      break;
    case Kind::Answer:
      s.on_rap_answer(e.offer, e.accept);
      break;
    case Kind::Progress:
      s.on_rap_progress(e.role, e.value, false);
      break;
    case Kind::Done:
      s.on_rap_progress(e.role, 1.0, true);
      break;
    case Kind::GiveUp:
      s.on_rap_give_up(e.role, e.text);
      break;
    case Kind::Capability:
      s.on_rap_capability(e.text, e.value);
      break;
    case Kind::State:
      s.on_rap_state(e.fields);
      break;
    case Kind::RapFailed:
      s.on_rap_failed(e.text);
      break;
    case Kind::Assign:
      s.on_rap_assign(e.role, e.peer);
      break;
    case Kind::Drop:
      s.on_rap_drop(e.role);
      break;
    case Kind::Decide:
      s.on_rap_decide(e.text, e.end);
      break;
    case Kind::Leave:
      s.on_leaving(e.text);
      break;
    case Kind::Timer: {
      auto it = impl_->timers.find(e.timer);
      if (it == impl_->timers.end()) {
        return;  // cancelled after it was due
      }
      const Timer timer = std::move(it->second.timer);
      impl_->timers.erase(it);
      s.on_timer(timer);
      break;
    }
  }
  s.settle();
}

void Proxy::inject(Belief belief, state::Origin origin) {
  Event e;
  e.kind = Event::Kind::Injected;
  e.belief = std::move(belief);
  e.origin = origin;
  enqueue(std::move(e));
}

void Proxy::leave(std::string reason) {
  Event e;
  e.kind = Event::Kind::Leave;
  e.text = std::move(reason);
  enqueue(std::move(e));
}

void Proxy::handle(const Message& message) {
  if (!*alive_) {
    return;
  }
  Event e;
  e.kind = Event::Kind::Message;
  e.message = message;
  run(std::move(e));
}

// The transport calls this on the proxy's executor, between messages: an event like a message.
void Proxy::peer_status(const RapId& peer, PeerStatus status) {
  if (!*alive_) {
    return;
  }
  Event e;
  e.kind = status == PeerStatus::Failed ? Event::Kind::PeerFailed : Event::Kind::PeerBack;
  e.peer = peer;
  run(std::move(e));
}

// --- queries -------------------------------------------------------------------------------------

const ProxyCounters& Proxy::counters() const {
  return impl_->state.counters;
}

const state::BeliefRecord* Proxy::belief(std::string_view cls, std::string_view id) const {
  return impl_->state.beliefs.find(cls, id);
}

void Proxy::for_each_belief(const std::function<void(const state::BeliefRecord&)>& visit) const {
  impl_->state.beliefs.for_each(visit);
}

const state::PlanInstance* Proxy::plan(std::string_view id) const {
  return impl_->state.plans.find(id);
}

const std::map<std::string, state::PlanInstance, std::less<>>& Proxy::plans() const {
  return impl_->state.plans.all();
}

std::size_t Proxy::active_plan_count() const {
  return impl_->state.plans.active_count();
}

std::optional<RapId> Proxy::holder(const RoleRef& role) const {
  const state::PlanInstance* instance = plan(role.plan);
  if (instance == nullptr) {
    return std::nullopt;
  }
  const auto index = instance->role_index(role.label);
  if (!index || *index >= instance->roles.size()) {
    return std::nullopt;
  }
  const state::RoleState& role_state = instance->roles[*index];
  if (role_state.status != state::RoleState::Status::Assigned &&
      role_state.status != state::RoleState::Status::Done) {
    return std::nullopt;
  }
  return role_state.holder;
}

const std::set<RoleRef>& Proxy::roles_held() const {
  return impl_->state.me.roles;
}

std::vector<TaskView> Proxy::tasks() const {
  std::vector<TaskView> out;
  out.reserve(impl_->state.tasks.size());
  for (const auto& [role, task] : impl_->state.tasks) {
    out.push_back(TaskView{role, task.level, task.stage, task.round, task.asked});
  }
  return out;
}

std::vector<RapId> Proxy::peers_believed_failed() const {
  std::vector<RapId> out;
  out.reserve(impl_->state.absent.size());
  for (const auto& [peer, absent] : impl_->state.absent) {
    out.push_back(peer);
  }
  return out;
}

}  // namespace rapteam::proxy
