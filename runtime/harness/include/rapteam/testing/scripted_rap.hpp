// A RAP whose behaviour a test scripts: it answers offers as told (accept, reject, or never), after
// a delay if asked to, records everything its proxy tells it, and acts (fails, gives a role up,
// finishes one, assigns as an allocation expert) when the test says so. Plan tests use it for
// every kind of RAP; a person who "does not answer" is a ScriptedRap that stays silent.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/proxy/adapter_registry.hpp>

namespace rapteam::testing {

class ScriptedRap final : public RapAdapter {
 public:
  enum class Answer { Accept, Reject, Silent };

  struct Offer {
    OfferId id = 0;
    RoleInfo role;
    TimePoint at{};
    bool withdrawn = false;
    std::optional<bool> answered;
  };
  struct Revocation {
    RoleInfo role;
    RevokeReason reason;
    TimePoint at{};
  };
  struct Told {
    RoleInfo role;
    TimePoint at{};
  };
  /// RapAdapter::teammate_free: a teammate became free for some of its allocation roles.
  struct TeammateFree {
    RapId teammate;
    std::vector<RoleRef> roles;
    TimePoint at{};
  };

  /// How it answers offers from now on, and after how long.
  void answer_offers(Answer answer, Duration delay = Duration::zero()) {
    answer_ = answer;
    delay_ = delay;
  }

  // RapAdapter
  void attach(RapContext& context) override { context_ = &context; }
  void offer(OfferId offer, const RoleInfo& role) override;
  void withdraw(OfferId offer) override;
  void assigned(const RoleInfo& role) override;
  void revoked(const RoleInfo& role, RevokeReason reason) override;
  void teammate_free(const RapId& teammate, const std::vector<RoleRef>& roles) override {
    teammates_free_.push_back(TeammateFree{teammate, roles, context().now()});
  }

  /// Everything its proxy told it, in order.
  const std::vector<Offer>& offers() const { return offers_; }
  const std::vector<Told>& told() const { return told_; }
  const std::vector<Revocation>& revocations() const { return revocations_; }
  const std::vector<TeammateFree>& teammates_free() const { return teammates_free_; }

  /// The roles it holds now, by kind, in the order it was told them: told, and since then neither
  /// revoked by its proxy (a pause, RevokeReason::PartnerLost, too, until it is told again) nor let
  /// go by the RAP itself (give_up(), done(), drop(), or fail(), which lets go of every role). A
  /// role told again later counts again.
  std::vector<RoleInfo> holding(RoleKind kind = RoleKind::Domain) const;
  bool holds(const RoleRef& role) const;

  /// Called with a line for every call its proxy makes on it and every action it takes ("offer 3
  /// Fight Fire[location=b3]/Primary (domain)", "accepts offer 3"), as it happens: a test's trace.
  void on_event(std::function<void(const std::string&)> observer) {
    observer_ = std::move(observer);
  }

  /// Acting as the RAP (each is an event for its proxy, handled when the executor runs).
  RapContext& context();
  void answer(OfferId offer, bool accept);
  void fail(const std::string& reason = "failed");
  void give_up(const RoleRef& role, const std::string& reason = "gave up");
  void done(const RoleRef& role);
  void progress(const RoleRef& role, double fraction);
  void assign(const RoleRef& role, const RapId& rap);
  /// Drops an allocation role it holds; it no longer counts as holding it.
  void drop(const RoleRef& role);
  /// Answers a time-limited plan's question (a meta-reasoning role): nullopt goes on with it.
  void decide(const std::string& plan, std::optional<Termination> end);
  void report_capability(const std::string& capability, double value);
  void report_state(std::vector<Field> state);
  void observe(Belief belief) { context().observe(std::move(belief)); }

 private:
  RapContext* context_ = nullptr;
  Answer answer_ = Answer::Accept;
  Duration delay_{};
  std::vector<Offer> offers_;
  std::vector<Told> told_;
  std::vector<Revocation> revocations_;
  std::vector<TeammateFree> teammates_free_;
  std::vector<RoleInfo> held_;  // told, not revoked, not let go
  std::function<void(const std::string&)> observer_;

  void note(const std::string& line) const;
  void let_go(const RoleRef& role, RoleKind kind);
};

/// The adapter name of a ScriptedRap in a roster.
inline constexpr std::string_view kScriptedAdapter = "scripted";

/// Registers kScriptedAdapter (a ScriptedRap; it takes no parameters) into `registry`.
void register_adapters(proxy::AdapterRegistry& registry);

/// A registry with kScriptedAdapter alone, which also serves RAPs that name no adapter: what a
/// TeamHarness builds its team with unless told otherwise.
[[nodiscard]] std::shared_ptr<const proxy::AdapterRegistry> scripted_registry();

}  // namespace rapteam::testing
