// Everything a proxy holds at run time, in one place: its beliefs, the plans it knows, what it
// knows of its team, its own RAP, and the coordination tasks under way. The Semantics change it.
// Internal to the runtime (not installed): tests, tools and adapters read it through the queries
// of rapteam::proxy::Proxy.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <rapteam/core/time.hpp>
#include <rapteam/interfaces/executor.hpp>
#include <rapteam/interfaces/message.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/semantics/views.hpp>
#include <rapteam/state/blackboard.hpp>
#include <rapteam/state/plan_instance.hpp>
#include <rapteam/state/team_knowledge.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::proxy {

/// A role-allocation role this proxy holds (seed 003, Algorithm 3): r' (level 1) allocates the
/// domain role `role`; r'' (level 2) allocates r'; and so on.
struct AllocationTask {
  using Stage = TaskStage;
  RoleRef role;
  std::uint32_t level = 1;
  std::vector<RapId> asked;  ///< asked(r) at this level, in order
  RapId passed_by;  ///< the proxy that passed it here (it counts the pass until it hears back)
  std::uint32_t round = 0;  ///< maxAsked = infinite: completed rounds of the capable RAPs
  Stage stage = Stage::Deciding;
  OfferId offer = 0;
  Executor::TimerId timer = 0;
  RapId assigned_to;            ///< Performing: the RAP given the role, until it answers
  std::set<RapId> refused;      ///< Performing: RAPs that refused an assignment
  bool told_rap = false;        ///< Performing: the expert RAP was told it has the task
  bool proxy_performs = false;  ///< Performing: the proxy decides (autonomous, or took control)
  bool holding = false;         ///< Performing: held because nobody capable is free
  bool dropped = false;         ///< Waiting: its expert dropped it; it goes back to the team
  /// Waiting: a finite maxAsked round ended with nobody taking the role; the next round waits
  /// for news that may change an answer (docs/role-allocation.md, "When nobody takes a role").
  bool held = false;
  /// This round began without asking this proxy's RAP (it had just given the role up, failed
  /// or been displaced): its end is not every answer, so one more round follows after the delay.
  bool own_rap_skipped = false;
  TimePoint round_ended_at{};  ///< Waiting: when the last round ended
  /// The plan instance and role index of `role`, once a rule that runs per task on every load
  /// change (Semantics::retry_held_roles) looked them up: plan instances are never removed from
  /// the PlanTable, so the pointer stays valid. Null until then.
  state::PlanInstance* plan = nullptr;
  std::size_t index = 0;
};

/// An offer this proxy's RAP was asked about and declined (it said no, or its proxy said no for
/// it after the timeout): what could change the answer. The RAP is not asked about that role
/// again until one of these changed, and never sooner than the recirculation delay after `at`.
struct Refusal {
  TimePoint at{};
  std::size_t load = 0;     ///< roles it held (allocation tasks it performed, for level >= 2)
  double capability = 0.0;  ///< its capability for the role then
  double priority = 0.0;    ///< the role's priority then
};

/// An offer waiting for the RAP's answer.
struct PendingOffer {
  RoleRef role;
  std::uint32_t level = 1;
  Executor::TimerId timeout = 0;
};

/// This proxy's own RAP.
struct OwnRap {
  std::size_t index = 0;  ///< in the roster
  const top::RapSpec* spec = nullptr;
  bool available = true;
  std::set<RoleRef> roles;  ///< domain roles it holds (its reported capabilities and state are
                            ///< kept in the TeamKnowledge entry of its own index)
};

/// A teammate whose proxy this proxy believes failed (its transport said PeerStatus::Failed;
/// docs/role-allocation.md, "When a teammate's proxy fails"): what to give back when it is back.
struct AbsentPeer {
  bool was_available = true;    ///< KnownRap::available before the failure
  std::set<std::string> plans;  ///< active plans it was dropped from as a member
};

/// CapabilityInformation (communicate_capability): what this proxy last told its teams, so that
/// the news of a later change is measured against what they know (docs/communication.md).
struct CapabilityTold {
  bool sent = false;        ///< a report went out to the teammates that are not allocation experts
  CapabilityReport report;  ///< the last of those
  bool experts_sent = false;        ///< a report went out to the allocation experts
  CapabilityReport experts_report;  ///< the last of those
  TimePoint at{};
  /// The roles whose holding by its RAP changed since the report: the members that need their
  /// holder heard it from the role messages (role-accepted, role-released, done, plan-ended).
  std::set<RoleRef> load_roles;
  Executor::TimerId timer = 0;  ///< the rate bound's timer, when a change waits for it
};

struct ProxyState {
  explicit ProxyState(std::set<std::string, std::less<>> indexed_fields)
      : beliefs(std::move(indexed_fields)) {}

  state::Blackboard beliefs;
  state::PlanTable plans;
  state::TeamKnowledge team;
  OwnRap me;
  std::map<RoleRef, AllocationTask> tasks;  ///< at most one per role
  /// Indexes of `tasks` for the rules that run on every change of a teammate's load
  /// (Semantics::retry_held_roles), so that they do not walk every task: an allocation expert's
  /// proxy may hold thousands. Each holds every role whose task is in its condition and may
  /// still hold roles whose task left it since; the rules check the task and drop those.
  std::set<RoleRef> held_rounds;      ///< Waiting and held: a finite maxAsked round ended
  std::set<RoleRef> proxy_performed;  ///< Performing and proxy_performs
  std::map<OfferId, PendingOffer> offers;
  /// The offers its RAP declined, by role and level (level 1: the domain role).
  std::map<std::pair<RoleRef, std::uint32_t>, Refusal> refusals;
  OfferId next_offer = 1;
  CapabilityTold capability_told;
  ProxyCounters counters;
  /// Teammates believed failed, by id (Semantics::on_peer_failed).
  std::map<RapId, AbsentPeer> absent;
  /// Roles a failed teammate held that another member was to reallocate (it was the plan's
  /// repairer, not this proxy): tried here if that member fails too.
  std::set<RoleRef> awaiting_repair;
};

}  // namespace rapteam::proxy
