// A RAP whose behaviour a test scripts: it answers offers as told (accept, reject, or never), after
// a delay if asked to, records everything its proxy tells it, and acts (fails, gives a role up,
// finishes one, assigns as an allocation expert) when the test says so. Plan tests use it for
// every kind of RAP; a person who "does not answer" is a ScriptedRap that stays silent.
#pragma once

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

  /// The roles it holds now (told and not revoked), by kind.
  std::vector<RoleInfo> holding(RoleKind kind = RoleKind::Domain) const;
  bool holds(const RoleRef& role) const;

  /// Acting as the RAP (each is an event for its proxy, handled when the executor runs).
  RapContext& context();
  void answer(OfferId offer, bool accept);
  void fail(const std::string& reason = "failed") { context().failed(reason); }
  void give_up(const RoleRef& role, const std::string& reason = "gave up") {
    context().give_up(role, reason);
  }
  void done(const RoleRef& role) { context().done(role); }
  void assign(const RoleRef& role, const RapId& rap) { context().assign(role, rap); }
  /// Drops an allocation role it holds; it no longer counts as holding it.
  void drop(const RoleRef& role);
  void observe(Belief belief) { context().observe(std::move(belief)); }

 private:
  RapContext* context_ = nullptr;
  Answer answer_ = Answer::Accept;
  Duration delay_{};
  std::vector<Offer> offers_;
  std::vector<Told> told_;
  std::vector<Revocation> revocations_;
  std::vector<TeammateFree> teammates_free_;
};

/// The adapter name of a ScriptedRap in a roster.
inline constexpr std::string_view kScriptedAdapter = "scripted";

/// Registers kScriptedAdapter (a ScriptedRap; it takes no parameters) into `registry`.
void register_adapters(proxy::AdapterRegistry& registry);

/// A registry with kScriptedAdapter alone, which also serves RAPs that name no adapter: what a
/// TeamHarness builds its team with unless told otherwise.
[[nodiscard]] std::shared_ptr<const proxy::AdapterRegistry> scripted_registry();

}  // namespace rapteam::testing
