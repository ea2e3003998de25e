// The operational semantics of a proxy: every rule of seed 003's Algorithms 1-3 and of STEAM's
// joint commitments, each a named function traced to the section it implements. A newcomer finds
// "what happens when a postcondition holds" by its name (terminate_achieved) and "what happens when
// a RAP says no" by its (conclude). The Proxy feeds events in; the rules change the ProxyState and
// act through Effects (messages, the RAP, timers). This header is internal to the runtime (it is
// not installed): the world outside sees a proxy through rapteam::proxy::Proxy's queries.
//
// Processing is the architecture's loop: an event posts beliefs or changes; every change triggers
// Coordination and Adjustable Autonomy, whose results are changes in turn, until nothing changes.
// Changes are handled first in, first out, so a run is deterministic. More than
// Params::settle_bound changes from one event stop the loop with an error (logged and counted;
// the proxy keeps running).
//
// The index of the rules, in the order a plan meets them: each rule, the seed section it
// implements (seed 003 unless said otherwise), and the tests that cover it (tests/runtime/proxy/,
// Suite.Name).
//
//   Coordination (section 3.2, Algorithm 1; STEAM's joint commitments)
//     instantiate            a precondition holds for a new binding (startTeamPlan?, line 1)
//                            Instantiation.OnePlanPerBurningBuilding,
//                            Instantiation.AChangedBeliefAboutTheSameBuildingMakesNoSecondPlan,
//                            Instantiation.ABeliefThatDoesNotMatchThePreconditionStartsNothing,
//                            Instantiation.OnlySensedBeliefsInstantiateUnderTheSensedOnlyPolicy,
//                            Instantiation.EvidenceRelayedWithPlanEndedStartsNoPlanAtTheReceivers,
//                            Instantiation.OrOfAndPreconditions,
//                            Instantiation.AFireThatBurnsAgainAfterItsPlanEndedGetsANewIncarnation
//     establish              establishJointCommitment (line 2): tell the team, if communicate?
//                            says so. Instantiation.TwoProxiesThatSeeTheSameFireAtOnceEndUpWith...
//     join                   a teammate established a plan: take part in its commitment
//                            Instantiation.TwoProxiesThatSeeTheSameFireAtOnceEndUpWith...
//     start_roles            open the plan's roles (Sequence and XOR constraints)
//                            Constraints.XorFillsExactlyOneOfItsRoles
//     start_subplans         a parent's sub-plans, under its binding, once each per parent
//                            SubPlans.AChildRunsUnderTheParentsBindingRestrictedToItsOwnInputs,
//                            SubPlans.AChildWithoutInputsRunsUnderTheParentsWholeBinding,
//                            SubPlans.AChildThatEndedIsNotStartedAgainUnderTheSameParent,
//                            Termination.SubPlansEndWithTheirParent
//     open_sequence_successor the next role of a Sequence opens when the one before is done
//                            Constraints.ASequenceAllocatesTheNextRoleWhenThePreviousIsDone
//     terminate_achieved     an achieved postcondition holds (endTeamPlan?, line 5)
//                            Termination.AchievedSeenByOneHolderEndsItForEveryMember,
//                            Termination.APostconditionAboutAnotherFireDoesNotEndThisPlan,
//                            Termination.AnAndPostconditionEndsThePlanOnlyWhenEveryPartHolds
//     terminate_unachievable an unachievable postcondition holds. Termination.Unachievable
//     terminate_irrelevant   an irrelevant postcondition holds. Termination.Irrelevant
//     end_commitment         endJointCommitment (line 6): tell every member, release roles, end
//                            sub-plans (as irrelevant). Termination.SubPlansEndWithTheirParent,
//                            SubPlans.ASubPlanEndsIrrelevantWhenItsParentEndsWhateverTheParentsType,
//                            Termination.ALateAcceptanceOfAnEndedPlanIsTurnedAway
//     time_limit_reached     a time-limited plan becomes a meta-reasoning question
//                            Constraints.ATimeLimitWithNoExpertAppliesItsDefault,
//                            Constraints.ATimeLimitQuestionGoesToTheExpertWhoDecides
//     communicate            communicate? (lines 3-4; STEAM's rule): p_unknown x
//                            cost_of_miscoordination > recipients x cost_of_message
//                            Communication.CapabilityIsToldOnlyWhenMiscoordinationCostsMore,
//                            Communication.ProgressIsToldOnlyWhenMiscoordinationCostsMore,
//                            Communication.DoneIsToldWhateverTheCost
//     communicate_capability CapabilityInformation, sent when communicate? weighs its news
//                            (capability_news) above the messages' cost, at most once per
//                            capability_interval; any change is news to allocation experts, a
//                            first report to everyone. MessageEconomy.ATeammatesFirstReportIs...,
//                            MessageEconomy.AnAllocationExpertHearsEveryStateChangeTheOthers...,
//                            MessageEconomy.ALoadChangeTheRoleMessagesAlreadyToldGoesOnlyTo...,
//                            MessageEconomy.AStateChangeIsReportedOnlyWhenItMovesTheCapability...,
//                            MessageEconomy.CapabilityReportsAreRateBoundedPerProxyAndTheLast...
//     communicate_progress   RoleProgress, sent when communicate? says so (done always; same tests)
//   Role allocation (section 4, Algorithm 3)
//     allocate               an unassigned role gets a role-allocation role held here (lines 1-4)
//                            Allocation.MostCapableFirst
//     pursue                 offer the role to this proxy's own RAP (lines 5-7)
//                            Allocation.MostCapableFirst
//     conclude               the RAP's answer: take the role, pass it on, or escalate (8-15)
//                            Autonomy.APersonWhoRejectsHasTheRolePassedOn
//     pass_on                give the role-allocation role to select(capable \ asked) (line 12)
//                            Allocation.MaxAskedHundredPercentAsksEveryCapableRapOnceThenEscalates
//     escalate               de-assign and allocate the role-allocation role itself (14-15), at
//                            most MaxMetaLevel levels up
//                            Allocation.MaxAskedZeroEscalatesToTheChiefWithoutOfferingPeers,
//                            Allocation.EscalationStopsAtMaxMetaLevel
//     wait_and_retry         nobody left to ask: keep the role; maxAsked = infinite tries again
//                            after the recirculation delay, a finite maxAsked holds it until
//                            something changes (recirculate_held_roles)
//                            Allocation.EscalationStopsAtMaxMetaLevel,
//                            AllocationOffers.AtHundredPercentARoundThatEndsWithEveryExpert...
//     new_round              a new round from the domain level with everyone askable again
//                            Allocation.MaxAskedInfiniteNeverEscalatesAndKeepsCirculating,
//                            AllocationOffers.WhenEveryExpertDeclinesTheyAreNotAskedAgainAnd...
//     select                 the most capable free RAP not yet asked; busy ones after every free
//                            one. AllocationOffers.SelectOffersTheRoleToEveryFreeRapBeforeABusyOne
//     perform_allocation     an expert's RAP (or proxy) assigns, holds or drops the role (4.2)
//                            Allocation.APersonChiefAssignsHoldsAndDrops,
//                            Allocation.TheChiefHoldsARoleUntilABrigadeIsFree
//     retry_held_roles       holding: a teammate's load fell, so held roles are tried again (an
//                            autonomous expert) or the expert is told who is free (teammate_free)
//                            AllocationExperts.AnAutonomousExpertAssignsAHeldRoleWhen...,
//                            AllocationExperts.AHeldRoleTheExpertsProxyOncePassedOnIsAssigned...,
//                            AllocationExperts.AnExpertWhoseOwnRapFinishesItsRoleAssigns...,
//                            AllocationExperts.AnExpertWhoAsksItsPersonIsToldWhenATeammate...
//     return_to_team         dropping: after RecirculationDelay the dropped role is passed to the
//                            most able capable RAP, a new round (Algorithm 3, lines 1-4)
//                            AllocationExperts.ADroppedRoleGoesBackToTheTeamAfterTheRecirculation...,
//                            AllocationExperts.ADroppedRoleNobodyTakesComesBackToTheExpert...,
//                            AllocationExperts.ADroppedRoleGoesBackToTheTeamAfterTheDelayWithout...,
//                            AllocationExperts.AnExpertWhoDroppedARoleIsNotAskedItAgainWhile...
//     take_back_allocation   the expert's transfer of control: its RAP did not act in time, the
//                            proxy performs the allocation as an autonomous expert would, once
//                            Autonomy.AnAskThenDecideExpertWhoDoesNotActHasItsProxyAssign
//     expert_assign          give a role to a chosen RAP directly ("new role"); the RAP's proxy
//                            refuses one outside the plan's team or incapable of the role
//                            Allocation.AnExpertMayAssignABusyBrigadeWhoseOldRoleIsReallocated,
//                            AllocationExperts.AnAssignmentToARapOutsideThePlansTeamIsRefused...
//     reallocate_on_failure  a RAP rejected a role later, failed or left: allocate it again
//                            Allocation.AFailedRapsRoleIsReallocated,
//                            Allocation.ARapThatGivesItsRoleUpLaterHasItReallocated,
//                            Allocation.AFailedRapIsNotChosenAgain
//     resolve_claim          role-accepted from a teammate: STEAM's one holder per role - the
//                            winning claim is recorded and relayed, a losing claimant is told
//                            Instantiation.TwoProxiesThatSeeTheSameFireAtOnceEndUpWith...,
//                            Instantiation.ManyProxiesSeeingOneFireAgreeOnOneHolderAndEach...
//     resolve_conflict       two RAPs claim one role: the earlier claim keeps it (same tests)
//     on_peer_failed         STEAM repair: a teammate's proxy failed (PeerStatus::Failed); its
//                            RAP's roles go back to allocation from the plan's repairer
//                            PeerFailure.AFailedProxysRoleIsReallocatedByTheRemainingMember,
//                            PeerFailure.AFailedProxysRapIsNotOfferedRolesWhileFailed,
//                            PeerFailure.AFailedProxyIsDroppedFromTheJointCommitment,
//                            PeerFailure.ARoleAllocationRolePassedToAFailedProxyIsAllocatedAgain
//     on_peer_back           a teammate's proxy is back (PeerStatus::Back): a member again, told
//                            its plans' state by their repairer
//                            PeerFailure.ARestartedProxyRejoinsAndLearnsItsPlansAndRoleHolders,
//                            PeerFailure.AProxyThatWasAwayKeepsItsRoleOverTheLaterReplacement
//     on_leaving             a clean shutdown: roles handed back, teammates told
//                            PeerFailure.AProxyThatLeavesHandsItsRolesToTheTeam
//   Adjustable autonomy (section 3.2, Algorithm 2)
//     offer_to_rap           a role offer: ask the RAP or decide (shouldRAPbeAsked?, lines 2-9)
//                            Autonomy.APersonIsAskedAndAccepts,
//                            Autonomy.WithAlwaysAskThePersonIsWaitedFor
//     may_ask_again          a RAP that declined is not asked again until something changed
//                            AllocationOffers.ARapThatRejectedIsNotOfferedTheSameRoleAgainUntil...
//     has_room_for           Capacity holds whoever decides
//                            AllocationOffers.CapacityHoldsForARapWhoIsAsked
//     accept_autonomously    "accept autonomously?": capability (at least MinCapability),
//                            priority (4.1.2), load
//                            AllocationOffers.AProxyAcceptsARoleWhoseCapabilityIsExactlyMin...
//                            Autonomy.AnAgentAtCapacitySwapsForAClearlyMoreImportantRole,
//                            Priority.APriorityBeliefAboutThePlansBindingOverridesTheRolePriority
//     take_back_control      transfer of control: the RAP did not answer in time
//                            Autonomy.TheProxyTakesControlBackWhenThePersonDoesNotAnswerInTime,
//                            Autonomy.AnAnswerAfterTheTimeoutIsIgnored
//     tell_rap               a new role: tell the RAP it has it (lines 10-11; AND waits)
//                            Autonomy.APersonIsAskedAndAccepts
//     start_together         the AND start: roles under an AND constraint start once every
//                            partner is assigned. Constraints.AndRolesStartOnlyWhenBothAreAssigned
//     hold_and_partners      the AND hold: a role that loses its holder pauses its started
//                            partners, who keep their roles and start again with the new holder
//                            AllocationExperts.AnAndPartnerIsHeldWhenTheExpertReassigns...
//   Priorities (section 4.1.2)
//     priority_of            a role's priority: the plan's, unless a Priority belief about the
//                            plan's binding overrides it (rapteam/semantics/priority.hpp)
//                            Priority.APriorityBeliefAboutThePlansBindingOverridesTheRolePriority
//   The loop
//     settle                 process changes until none is left (the settle bound)
//                            SettleBound.APlanSetThatDoesNotSettleStopsWithAnErrorAndTheProxyGoesOn,
//                            Determinism.TheSameSeedGivesTheSameMessageTraceTwice
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <rapteam/allocation/capability_model.hpp>
#include <rapteam/coordination/params.hpp>
#include <rapteam/interfaces/executor.hpp>
#include <rapteam/interfaces/log_sink.hpp>
#include <rapteam/interfaces/message.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/semantics/proxy_state.hpp>
#include <rapteam/state/team_context.hpp>

namespace rapteam::proxy {

/// A timer the semantics set.
struct Timer {
  enum class Kind {
    OfferTimeout,      ///< transfer of control: the RAP did not answer (Algorithm 2)
    RetryAllocation,   ///< a waiting role-allocation role tries again
    PerformTimeout,    ///< an expert RAP did not act on an allocation role in time
    TimeLimit,         ///< a plan's time limit ran out
    DecisionTimeout,   ///< nobody answered a plan's time-limit question
    CapabilityReport,  ///< the capability rate bound's interval ended
  };
  Kind kind;
  RoleRef role;  ///< for role timers; plan-only timers use role.plan
  OfferId offer = 0;
};

/// What the semantics does to the world outside the ProxyState. Implemented by the Proxy.
class Effects {
 public:
  virtual ~Effects() = default;
  virtual void send(Message message) = 0;  ///< `from` is filled in by the proxy
  virtual void ask_rap(OfferId offer, const RoleInfo& role) = 0;
  virtual void withdraw_offer(OfferId offer) = 0;
  virtual void tell_rap(const RoleInfo& role) = 0;
  virtual void revoke_rap(const RoleInfo& role, RevokeReason reason) = 0;
  /// RapAdapter::teammate_free: `teammate` has a free slot for the allocation roles `roles`.
  virtual void tell_teammate_free(const RapId& teammate, std::vector<RoleRef> roles) = 0;
  /// Runs `timer` on this proxy after `delay` (through its event loop, then settles).
  virtual Executor::TimerId schedule(Duration delay, Timer timer) = 0;
  virtual void cancel(Executor::TimerId id) = 0;
  virtual TimePoint now() const = 0;
  virtual void log(LogLevel level, std::string_view text) = 0;
};

class Semantics {
 public:
  Semantics(ProxyState& state, const state::TeamContext& team, const coordination::Params& params,
            const allocation::CapabilityModel& capabilities, Effects& effects);

  // Events from the RAP (RapContext) ------------------------------------------------------------
  void on_observation(Belief belief);
  void on_rap_answer(OfferId offer, bool accept);
  void on_rap_progress(const RoleRef& role, double fraction, bool done);
  void on_rap_give_up(const RoleRef& role, const std::string& reason);
  void on_rap_capability(const std::string& capability, double value);
  void on_rap_state(std::vector<Field> state);
  void on_rap_failed(const std::string& reason);
  void on_rap_assign(const RoleRef& role, const RapId& rap);
  void on_rap_drop(const RoleRef& role);
  void on_rap_decide(const std::string& plan, std::optional<Termination> end);
  /// Beliefs put on the blackboard by the proxy's owner (a test, a scenario), as if sensed.
  void on_injected(Belief belief, state::Origin origin);

  // Events from teammates and timers --------------------------------------------------------------
  void on_message(const Message& message);
  void on_timer(const Timer& timer);

  // Teammates' proxies failing and coming back (peer_rules.cpp; STEAM repair) --------------------
  /// The transport believes `peer`'s proxy failed: its RAP is offered nothing, it is dropped from
  /// the joint commitments, and the roles it held (or role-allocation roles passed to it) go back
  /// to allocation from one member of each plan (the plan's repairer).
  void on_peer_failed(const RapId& peer);
  /// `peer` answers again: a member again, and told the state of its plans by their repairer.
  void on_peer_back(const RapId& peer);
  /// Whether this proxy believes `peer` failed (between on_peer_failed and on_peer_back).
  bool believes_failed(const RapId& peer) const { return state_.absent.contains(peer); }
  /// This proxy is leaving on purpose (a clean shutdown): its RAP's roles and the allocation
  /// roles it holds are handed to teammates, and the teammates it shares plans with are told its
  /// RAP is no longer available.
  void on_leaving(const std::string& reason);

  /// Processes queued changes until none is left (or the settle bound is hit).
  void settle();

  // Recovery (recovery/recovery_rules.cpp; docs/journal.md) ---------------------------------------
  /// After the state was rebuilt from a journal: tells the RAP each role it was told to start and
  /// still holds, each allocation role it performs, and asks it again each open offer.
  void retell_rap();

  /// What the proxy knows of the teammates that could take `role`, most capable first.
  std::vector<TeammateView> teammates(const RoleRef& role) const;
  /// The RoleInfo of a role of a known plan (for adapters and tests).
  std::optional<RoleInfo> role_info(const RoleRef& role, RoleKind kind, std::uint32_t level) const;

 private:
  // Changes: what happened inside the proxy, queued until settle() hands them to the rules.
  struct BeliefChanged {
    std::string cls, id;
    /// False for the evidence a plan-ended carries: it tells this proxy why a plan ended (and may
    /// end others), but starts no plan here (docs/top-language.md, "Instantiation").
    bool may_start = true;
  };
  struct PlanStarted {
    std::string plan;
  };
  struct RoleOpened {
    RoleRef role;
  };
  struct TaskReady {
    RoleRef role;
  };
  struct RoleTaken {
    RoleRef role;
  };
  struct HolderKnown {
    RoleRef role;
  };
  struct OwnStateChanged {};
  using Change = std::variant<BeliefChanged, PlanStarted, RoleOpened, TaskReady, RoleTaken,
                              HolderKnown, OwnStateChanged>;
  void push(Change change) { changes_.push_back(std::move(change)); }
  void dispatch(const Change& change);

  // Coordination (Algorithm 1, STEAM) ------------------------------------------------------------
  void coordinate_belief(const state::BeliefRecord& record, bool may_start);
  void start_plans(const state::BeliefRecord& record);
  void instantiate(const top::PlanTemplate& plan, Binding binding, const std::string& parent);
  void establish(state::PlanInstance& plan);
  /// Whether the teammate at roster index `rap` is told when a plan of template `plan` is
  /// announced to its team (docs/communication.md, "Who hears of a plan"): it is an allocation
  /// expert, or it can do a role of the plan or of a sub-plan it may start (transitively), or
  /// the plan and its sub-plans have no roles at all (the commitment is all there is).
  bool told_of_plan(const top::PlanTemplate& plan, std::size_t rap) const;
  /// The plan's rendezvous teammate (roster index) as a member of the plan's team sees it: where
  /// simultaneous instantiations meet in a team the plan is not announced to
  /// (docs/communication.md); nullopt when it is announced.
  std::optional<std::size_t> rendezvous(const top::PlanTemplate& plan,
                                        const std::string& plan_id) const;
  /// Tells the rendezvous teammates still due their plan-established (establish), at the end of
  /// settle: those a role-allocation pass of the plan already reached are not told again.
  void tell_rendezvous();
  state::PlanInstance* join(const PlanDescriptor& descriptor, const RapId& from, bool member);
  void start_roles(state::PlanInstance& plan);
  void start_subplans(state::PlanInstance& plan);
  void check_postconditions(state::PlanInstance& plan);
  void terminate_achieved(state::PlanInstance& plan, std::vector<Evidence> evidence);
  void terminate_unachievable(state::PlanInstance& plan, std::vector<Evidence> evidence);
  void terminate_irrelevant(state::PlanInstance& plan, std::vector<Evidence> evidence);
  void end_commitment(state::PlanInstance& plan, Termination how, std::vector<Evidence> evidence,
                      std::vector<RapId> told);
  void time_limit_reached(state::PlanInstance& plan);
  void apply_time_limit_default(state::PlanInstance& plan);
  void continue_after_time_limit(state::PlanInstance& plan);
  void communicate_capability();
  /// How much `now` is news to `recipients` against the last report (CapabilityTold), in [0, 1]:
  /// the p_unknown weight communicate? gives a capability report (docs/communication.md).
  double capability_news(const CapabilityReport& now,
                         const std::vector<std::size_t>& recipients) const;
  /// Its RAP's load changed by `role`: the role messages tell the members that need its holder.
  void note_load_change(const state::PlanInstance& plan, std::size_t role);
  void communicate_progress(const state::PlanInstance& plan, std::size_t role, bool done);
  /// communicate? (STEAM's rule): p_unknown x news x cost_of_miscoordination > recipients x
  /// cost_of_message; `news` in [0, 1] is how likely the recipients do not know it yet.
  bool communicate(const top::TeamSpec* team, std::size_t recipients, double news = 1.0) const;

  // Role allocation (Algorithm 3) ----------------------------------------------------------------
  void allocate(const RoleRef& role);
  void pursue(AllocationTask& task);
  void conclude(const RoleRef& role, bool accepted);
  void pass_on(AllocationTask& task);
  void escalate(AllocationTask& task);
  void wait_and_retry(AllocationTask& task);
  /// Held rounds (finite maxAsked, nobody took the role) start again, no sooner than the
  /// recirculation delay after they ended: this proxy learned something that may change an
  /// answer (a load fell, a capability or a priority changed).
  void recirculate_held_roles();
  void perform_allocation(AllocationTask& task);
  void perform_allocation_autonomously(AllocationTask& task);
  void expert_assign(AllocationTask& task, const RapId& rap);
  /// Dropping: the expert gave the role back; after the recirculation delay it is passed to the
  /// most able capable RAP as a new round at the domain level.
  void return_to_team(AllocationTask& task);
  /// Holding: this proxy learned that teammates' loads may have fallen (`before`: each one's
  /// expected load before the news). Held roles the proxy performs are tried again; an expert who
  /// performs them himself is told of each teammate that now has a free slot for one of them.
  void retry_held_roles(const std::vector<std::pair<std::size_t, std::uint32_t>>& before);
  void reallocate_on_failure(const RoleRef& role, const std::string& reason);
  /// maxAsked = infinite: a Waiting task starts a new round (its retry timer ran out).
  void new_round(AllocationTask& task);
  /// The expert's transfer of control: its RAP did not act on `task` in time.
  void take_back_allocation(AllocationTask& task);
  /// A teammate's role-accepted: keeps one holder per role (STEAM), relaying the winning claim to
  /// members the sender did not reach and telling a losing claimant who holds the role.
  void resolve_claim(const RapId& from, const msg::RoleAccepted& claim);
  /// Returns true when `claimant`'s claim (taken `at`) wins over the current holder's.
  bool resolve_conflict(state::PlanInstance& plan, std::size_t role, const RapId& claimant,
                        TimePoint at);
  void on_allocation_pass(const RapId& from, const msg::AllocationPass& pass);
  void on_role_assigned(const RapId& from, const msg::RoleAssigned& assigned);

  /// select(capable(r) \ asked(r)) (Algorithm 3, line 12): the most capable teammate not yet
  /// asked, from what this proxy knows; ties broken by a rotation derived from the role, so that
  /// equally capable RAPs share the load. Empty when there is nobody.
  std::optional<std::size_t> select(const state::PlanInstance& plan, std::size_t role,
                                    std::uint32_t level, const std::vector<RapId>& asked) const;
  /// |capable(r)|: the RAPs of the plan's team that could ever take the role (at `level`).
  std::size_t capable_count(const state::PlanInstance& plan, std::size_t role,
                            std::uint32_t level) const;
  /// Whether |asked(r) ∩ capable(r)| < maxAsked, i.e. whether to pass on rather than escalate.
  bool may_pass_on(const AllocationTask& task, const state::PlanInstance& plan,
                   std::size_t role) const;

  // Adjustable autonomy (Algorithm 2) -----------------------------------------------------------
  enum class Decision { Accepted, Rejected, Asked };
  Decision offer_to_rap(AllocationTask& task, state::PlanInstance& plan, std::size_t role);
  bool accept_autonomously(const state::PlanInstance& plan, std::size_t role, std::uint32_t level,
                           std::optional<RoleRef>* displace);
  /// Capacity, whoever decides: true when the RAP has a free slot for the role, or the role is
  /// worth a swap (then `displace` names the held role to give up).
  bool has_room_for(const state::PlanInstance& plan, std::size_t role, std::uint32_t level,
                    std::optional<RoleRef>* displace);
  /// Whether the RAP may be asked about the role (again): never declined it, or something that
  /// may change its answer changed since, and at least the recirculation delay passed.
  bool may_ask_again(const AllocationTask& task, const state::PlanInstance& plan,
                     std::size_t role) const;
  void note_refusal(const RoleRef& role, std::uint32_t level);
  /// What counts as the RAP's load for an offer at `level`: domain roles held at level 1,
  /// allocation tasks performed above.
  std::size_t own_load(std::uint32_t level) const;
  Duration recirculation_delay(const state::PlanInstance& plan) const;
  void take_back_control(OfferId offer);
  void tell_rap(const RoleRef& role);
  /// The AND start: the holder of `role` is now known, so roles of this RAP under an AND
  /// constraint with it that waited for their partners may start.
  void start_together(const RoleRef& role);
  /// The AND hold: `role` lost its holder, so this RAP's roles under an AND constraint with it
  /// that were told to start are paused (RevokeReason::PartnerLost) and kept; start_together
  /// tells them again once every partner is assigned.
  void hold_and_partners(state::PlanInstance& plan, std::size_t role);

  // Shared bookkeeping --------------------------------------------------------------------------
  /// This RAP takes the role (unless an earlier claim holds it) and announces it to the members;
  /// `extra` also hears it (the proxy that passed the role here).
  void take_role(state::PlanInstance& plan, std::size_t role, const RapId& extra);
  void set_holder(state::PlanInstance& plan, std::size_t role, const RapId& holder, TimePoint at);
  void clear_holder(state::PlanInstance& plan, std::size_t role);
  void release_own_role(state::PlanInstance& plan, std::size_t role, RevokeReason reason);
  /// Ends this proxy's allocation task for `role`, withdrawing an offer and telling an expert
  /// RAP that held it, for `reason`.
  void drop_task(const RoleRef& role, RevokeReason reason);
  void send_role_accepted(const state::PlanInstance& plan, std::size_t role,
                          std::vector<RapId> told, const RapId& extra);
  /// Whether the teammate `rap` acts on who holds the roles of `plan`: it can do a role of the
  /// plan, it is an allocation expert, it holds a role of the plan, this proxy heard of the plan
  /// from it (PlanInstance::known_from), or it is the plan's rendezvous teammate in a team the
  /// plan is not announced to. A change of this RAP's load by such a role is news to them unless
  /// the role messages reached them (capability_news).
  bool needs_holder(const state::PlanInstance& plan, const RapId& rap) const;
  /// Relays a teammate's RoleAccepted to the members it did not reach.
  void send_role_accepted_as(const state::PlanInstance& plan, const msg::RoleAccepted& m,
                             const RapId& from);
  void withdraw_xor_siblings(state::PlanInstance& plan, std::size_t role);
  void open_sequence_successor(state::PlanInstance& plan, std::size_t role, bool allocate_here);

  // Peer failure (peer_rules.cpp) ----------------------------------------------------------------
  /// Whether this proxy repairs `plan` for the teammates believed failed: it is the first, in id
  /// order, of the plan's members it knows that it does not believe failed (itself included).
  bool repairs(const state::PlanInstance& plan) const;
  /// Tells `peer`, back, the state of `plan`: plan-established, then role-accepted per filled
  /// role and role-progress (done) per finished one.
  void brief_rejoined(const state::PlanInstance& plan, const RapId& peer);

  // Queries ------------------------------------------------------------------------------------
  const top::TeamSpec* team_of(const state::PlanInstance& plan) const;
  top::MaxAsked max_asked(const top::TeamSpec* team) const;
  bool is_allocation_role(const state::PlanInstance& plan, std::size_t role,
                          std::uint32_t level) const;
  std::string capability_name(const state::PlanInstance& plan, std::size_t role,
                              std::uint32_t level) const;
  double capability_of(std::size_t rap, const state::PlanInstance& plan, std::size_t role,
                       std::uint32_t level) const;
  /// The same, given what this proxy knows of `rap` (state::TeamKnowledge::find(rap)).
  double capability_of(std::size_t rap, const state::KnownRap* known,
                       const state::PlanInstance& plan, std::size_t role,
                       std::uint32_t level) const;
  /// The role's priority in [0, 1]: the plan's, or a Priority belief's about the plan's binding.
  double priority_of(const state::PlanInstance& plan, std::size_t role) const;
  double value_of(const RoleRef& role) const;  ///< capability x priority of an own role
  /// Whether every key of `condition` holds on beliefs about `binding` updated at or after
  /// `since`; the witnesses are added to `evidence` when given.
  bool holds(const top::Condition& condition, const Binding& binding, TimePoint since,
             std::vector<Evidence>* evidence) const;
  RoleInfo make_role_info(const state::PlanInstance& plan, std::size_t role, RoleKind kind,
                          std::uint32_t level) const;
  std::size_t index_of(const RapId& rap) const;
  /// The load this proxy expects `rap` to have (its own RAP's: the domain roles it holds).
  std::uint32_t expected_load(std::size_t rap) const;
  /// Whether `rap` is a member of the team that `plan` is for.
  bool in_team(std::size_t rap, const top::PlanTemplate& plan) const;
  const RapId& my_id() const { return state_.me.spec->id; }
  std::pair<state::PlanInstance*, std::size_t> find_role(const RoleRef& role);
  void log(LogLevel level, std::string text) { effects_.log(level, text); }
  /// Every message the rules send goes through here: it is queued, and flush_outbox sends the
  /// event's messages, in order, at the end of settle.
  void send(Message message) { outbox_.push_back(std::move(message)); }
  /// Sends the queued messages; where several carry one piece of news to one teammate they
  /// travel as one (docs/communication.md, "One message for the same news"): role-allocation
  /// passes of one plan to the same teammate at the same level with the same asked set and
  /// round become one pass (AllocationPass::also), and a pass stands in for an earlier
  /// plan-established of its plan and role-released of its roles by this proxy to that teammate,
  /// taking the place of the first of them.
  void flush_outbox();

  ProxyState& state_;
  const state::TeamContext& team_;
  const coordination::Params& params_;
  const allocation::CapabilityModel& capabilities_;
  Effects& effects_;
  std::deque<Change> changes_;
  bool settling_ = false;
  // Plans whose rendezvous teammate (roster index) is yet to be told (establish); emptied by
  // tell_rendezvous.
  std::vector<std::pair<std::string, std::size_t>> rendezvous_due_;
  TimePoint passes_expired_at_{};
  std::vector<Message> outbox_;  // the messages of the event being handled (send)
};

}  // namespace rapteam::proxy
