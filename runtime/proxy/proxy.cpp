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

// The Effects of the Semantics, routed to the injected seams.
class Proxy::Hooks final : public Effects {
 public:
  explicit Hooks(Proxy& proxy) : proxy_(proxy) {}

  void send(Message message) override {
    message.from = proxy_.config_.id;
    proxy_.services_.transport.send(std::move(message));
  }
  void ask_rap(OfferId offer, const RoleInfo& role) override {
    if (proxy_.adapter_) {
      proxy_.adapter_->offer(offer, role);
    }
  }
  void withdraw_offer(OfferId offer) override {
    if (proxy_.adapter_) {
      proxy_.adapter_->withdraw(offer);
    }
  }
  void tell_rap(const RoleInfo& role) override {
    if (proxy_.adapter_) {
      proxy_.adapter_->assigned(role);
    }
  }
  void revoke_rap(const RoleInfo& role, RevokeReason reason) override {
    if (proxy_.adapter_) {
      proxy_.adapter_->revoked(role, reason);
    }
  }
  void tell_teammate_free(const RapId& teammate, const std::vector<RoleRef>& roles) override {
    if (proxy_.adapter_) {
      proxy_.adapter_->teammate_free(teammate, roles);
    }
  }
  Executor::TimerId schedule(Duration delay, Timer timer) override;
  void cancel(Executor::TimerId id) override { proxy_.services_.executor.cancel(id); }
  TimePoint now() const override { return proxy_.services_.executor.now(); }
  void log(LogLevel level, std::string_view text) override {
    proxy_.services_.log.write(level, proxy_.config_.id, text);
  }

 private:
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
    proxy_.enqueue(
        [b = std::move(belief)](Semantics& s) mutable { s.on_observation(std::move(b)); });
  }
  void answer(OfferId offer, bool accept) override {
    proxy_.enqueue([=](Semantics& s) { s.on_rap_answer(offer, accept); });
  }
  void progress(const RoleRef& role, double fraction) override {
    proxy_.enqueue([=](Semantics& s) { s.on_rap_progress(role, fraction, false); });
  }
  void done(const RoleRef& role) override {
    proxy_.enqueue([=](Semantics& s) { s.on_rap_progress(role, 1.0, true); });
  }
  void give_up(const RoleRef& role, std::string reason) override {
    proxy_.enqueue([=](Semantics& s) { s.on_rap_give_up(role, reason); });
  }
  void report_capability(std::string capability, double value) override {
    proxy_.enqueue([=](Semantics& s) { s.on_rap_capability(capability, value); });
  }
  void report_state(std::vector<Field> state) override {
    proxy_.enqueue([f = std::move(state)](Semantics& s) mutable { s.on_rap_state(std::move(f)); });
  }
  void failed(std::string reason) override {
    proxy_.enqueue([=](Semantics& s) { s.on_rap_failed(reason); });
  }
  void assign(const RoleRef& role, const RapId& rap) override {
    proxy_.enqueue([=](Semantics& s) { s.on_rap_assign(role, rap); });
  }
  void drop(const RoleRef& role) override {
    proxy_.enqueue([=](Semantics& s) { s.on_rap_drop(role); });
  }
  void decide(const std::string& plan, std::optional<Termination> end) override {
    proxy_.enqueue([=](Semantics& s) { s.on_rap_decide(plan, end); });
  }
  std::vector<TeammateView> teammates(const RoleRef& role) const override;

 private:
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

  ProxyState state;
  Hooks hooks;
  Semantics semantics;
  Context context;
};

Executor::TimerId Proxy::Hooks::schedule(Duration delay, Timer timer) {
  return proxy_.services_.executor.schedule_after(
      delay, [alive = std::weak_ptr<bool>(proxy_.alive_), proxy = &proxy_, timer] {
        if (auto token = alive.lock(); token && *token) {
          proxy->impl_->semantics.on_timer(timer);
          proxy->impl_->semantics.settle();
        }
      });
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
  services_.transport.attach(config_.id, [this](Message message) { handle(message); });
  services_.transport.on_peer_status(
      config_.id, [this](const RapId& peer, PeerStatus status) { peer_status(peer, status); });
  if (adapter_) {
    adapter_->attach(impl_->context);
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

template <typename F>
void Proxy::enqueue(F&& event) {
  services_.executor.post(
      [alive = std::weak_ptr<bool>(alive_), this, event = std::forward<F>(event)]() mutable {
        if (auto token = alive.lock(); token && *token) {
          event(impl_->semantics);
          impl_->semantics.settle();
        }
      });
}

void Proxy::inject(Belief belief, state::Origin origin) {
  enqueue([b = std::move(belief), origin](Semantics& s) mutable {
    s.on_injected(std::move(b), origin);
  });
}

void Proxy::leave(std::string reason) {
  enqueue([r = std::move(reason)](Semantics& s) { s.on_leaving(r); });
}

void Proxy::handle(const Message& message) {
  if (!*alive_) {
    return;
  }
  if (impl_->semantics.believes_failed(message.from)) {
    // A message is a sign of life: a peer that sends again is back, whether or not the
    // transport has said so yet (docs/role-allocation.md, "When a teammate's proxy fails").
    impl_->semantics.on_peer_back(message.from);
  }
  impl_->semantics.on_message(message);
  impl_->semantics.settle();
}

// The transport calls this on the proxy's executor, between messages: an event like a message.
void Proxy::peer_status(const RapId& peer, PeerStatus status) {
  if (!*alive_) {
    return;
  }
  if (status == PeerStatus::Failed) {
    impl_->semantics.on_peer_failed(peer);
  } else {
    impl_->semantics.on_peer_back(peer);
  }
  impl_->semantics.settle();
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
    out.push_back(TaskView{role, task.level, task.stage, task.round});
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
