// The RAP Interface (seed 003, Figure 3): how a proxy talks to its robot, agent or person. An
// adapter implements RapAdapter; the proxy gives it a RapContext to answer and report through.
// Every call either way is asynchronous from the proxy's point of view: an adapter may answer an
// offer at once, later, or never (a person who does not respond), and the proxy copes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/belief.hpp>
#include <rapteam/core/time.hpp>
#include <rapteam/interfaces/executor.hpp>
#include <rapteam/interfaces/message.hpp>

namespace rapteam {

/// A domain role comes from a team plan; an allocation role is the coordination task of finding
/// a RAP for a domain role (seed 003, Algorithm 3); a meta-reasoning role is the question of what
/// to do with a plan that outlived its time limit.
enum class RoleKind { Domain, Allocation, MetaReasoning };

/// A role as the RAP sees it.
struct RoleInfo {
  RoleKind kind = RoleKind::Domain;
  RoleRef role;               ///< the domain role (for an allocation role: the one to allocate)
  std::string name;           ///< "FightFire"
  std::string capability;     ///< the capability it needs
  double priority = 0.5;      ///< p_r (seed 003, 4.1.2) as the proxy knows it
  std::string plan_template;  ///< "Fight Fire"
  Binding binding;            ///< the plan's inputs, e.g. location = "b3"
  std::uint32_t level = 0;    ///< allocation roles: 1 allocates `role`, 2 allocates that, ...
};

/// What a proxy knows of a teammate: what an allocation expert (a fire chief) sees when choosing.
struct TeammateView {
  RapId id;
  std::string kind;         ///< robot, agent, person
  double capability = 0.0;  ///< c_i for the role in question, as this proxy estimates it
  std::uint32_t load = 0;
  std::uint32_t capacity = 0;
  bool available = true;
  std::vector<RoleRef> roles;  ///< the roles it is known to hold
  std::vector<Field> state;    ///< its last reported state (position, water, ...)
};

using OfferId = std::uint64_t;

/// Why a RAP no longer has a role: its plan ended; another RAP has it now (a conflict was
/// resolved, or a more important role displaced it); it was withdrawn (an XOR sibling was filled,
/// the proxy took control back); or, for an allocation role, the role it was allocating is filled.
/// PartnerLost is the one revocation that is not for good: a role under an AND constraint must not
/// go on alone, and a partner role lost its holder (given up, failed, reassigned by an expert), so
/// the RAP stops; it still holds the role (it counts towards its load), and is told assigned()
/// again, for the same role, once every partner is assigned again (docs/role-allocation.md).
enum class RevokeReason { PlanEnded, Reassigned, Withdrawn, Filled, PartnerLost };

/// What an adapter can tell its proxy. Calls may come at any time after attach(); the proxy
/// queues them and handles each after whatever it is doing now.
class RapContext {
 public:
  virtual ~RapContext() = default;

  virtual const RapId& rap() const = 0;
  virtual TimePoint now() const = 0;
  /// The proxy's executor, for adapters that act later (a simulated person's response delay).
  virtual Executor& executor() = 0;

  /// An observation: the belief goes on the proxy's blackboard.
  virtual void observe(Belief belief) = 0;
  /// The RAP's answer to an offer. Answers after the offer was withdrawn are ignored.
  virtual void answer(OfferId offer, bool accept) = 0;
  /// Progress on a held role, in [0, 1]; done() when finished (a sequence waits for it).
  virtual void progress(const RoleRef& role, double fraction) = 0;
  virtual void done(const RoleRef& role) = 0;
  /// The RAP will not (or cannot) go on with a role it accepted: the role goes back to allocation.
  virtual void give_up(const RoleRef& role, std::string reason) = 0;
  /// CapabilityInformation: the RAP's capability for something changed, or its state did.
  virtual void report_capability(std::string capability, double value) = 0;
  virtual void report_state(std::vector<Field> state) = 0;
  /// The RAP failed or left the team: every role it holds goes back to allocation.
  virtual void failed(std::string reason) = 0;

  /// For allocation roles the RAP holds (an allocation expert): give the role to `rap` (anyone,
  /// busy or not), or drop it (the role stays unfilled). Doing nothing holds it.
  virtual void assign(const RoleRef& role, const RapId& rap) = 0;
  virtual void drop(const RoleRef& role) = 0;
  /// For meta-reasoning roles (a time-limited plan's question): `end` empty goes on with the
  /// plan (its time limit starts again); `end` set ends it that way, for every member.
  virtual void decide(const std::string& plan, std::optional<Termination> end) = 0;
  /// What the proxy knows of the teammates that could take `role`, most capable first.
  virtual std::vector<TeammateView> teammates(const RoleRef& role) const = 0;
};

/// Implemented once per kind of RAP. An adapter is attached to exactly one proxy.
class RapAdapter {
 public:
  virtual ~RapAdapter() = default;

  /// Called once when the proxy starts; the context outlives the adapter's use of it.
  virtual void attach(RapContext& context) = 0;
  /// "Ask RAP" (Algorithm 2, line 5): the proxy asks whether the RAP takes `role`; answer with
  /// context.answer(offer, ...). The proxy may withdraw the offer (transfer of control on timeout,
  /// or the plan ended).
  virtual void offer(OfferId offer, const RoleInfo& role) = 0;
  virtual void withdraw(OfferId /*offer*/) {}
  /// "Tell RAP it has b" (Algorithm 2, line 11): the RAP has `role` and may start it. Roles under
  /// an AND constraint are told only once all of them are assigned.
  virtual void assigned(const RoleInfo& role) = 0;
  /// The RAP no longer has `role` (or, with RevokeReason::PartnerLost, must pause it).
  virtual void revoked(const RoleInfo& role, RevokeReason reason) = 0;
  /// For an allocation expert that performs its role-allocation roles itself (Perform="ask", or
  /// "ask-then-decide" until its proxy takes control back) and holds some: its proxy learned that
  /// the load of `teammate` fell (it finished or gave up a role, a plan it worked on ended, it
  /// reported a lower load) and that it now has a free slot. `roles` are the held allocation
  /// roles (each names the domain role to fill) that `teammate` could take, in the order they
  /// reached the expert. The expert may now assign one (RapContext::assign); doing nothing keeps
  /// holding them. Called once per fall of the teammate's load, never when the expert holds no
  /// role it could take. The default does nothing: an adapter that ignores it can still look at
  /// RapContext::teammates() whenever it likes.
  virtual void teammate_free(const RapId& /*teammate*/, const std::vector<RoleRef>& /*roles*/) {}
};

}  // namespace rapteam
