// Coordination (seed 003, Algorithm 1) and joint commitments as STEAM operationalises them:
// instantiating plans per binding, establishing and joining commitments, opening roles under
// their constraints, sub-plans, postconditions, ending commitments everywhere, time limits.
#include <algorithm>

#include <fmt/format.h>

#include <rapteam/semantics/semantics.hpp>

#include "../stable_hash.hpp"

namespace rapteam::proxy {

namespace {

using Status = state::RoleState::Status;

/// The binding a belief gives a template: the belief's values of the template's input keys, or
/// nothing when it lacks one of them.
std::optional<Binding> binding_from(const Belief& belief, const std::vector<std::string>& keys) {
  Binding binding;
  binding.reserve(keys.size());
  for (const auto& key : keys) {
    const Value* v = belief.get(key);
    if (v == nullptr) {
      return std::nullopt;
    }
    binding.push_back(Field{key, *v});
  }
  return binding;
}

Binding restrict_binding(const Binding& binding, const std::vector<std::string>& keys) {
  Binding out;
  for (const auto& field : binding) {
    if (std::find(keys.begin(), keys.end(), field.name) != keys.end()) {
      out.push_back(field);
    }
  }
  return out;
}

bool in_constraint(const top::RoleConstraint& c, std::size_t role) {
  return std::find(c.roles.begin(), c.roles.end(), role) != c.roles.end();
}

}  // namespace

// Algorithm 1, lines 5 and 8: does this belief start a team plan, or end one? `may_start` is
// false for evidence relayed with a plan-ended: Algorithm 1 starts plans on a proxy's own beliefs,
// and a teammate's reason for ending a plan must not make every member the owner of whatever plan
// that reason starts (the teammate that saw it starts that plan and establishes it).
void Semantics::coordinate_belief(const state::BeliefRecord& record, bool may_start) {
  if (may_start) {
    start_plans(record);
  }
  // endTeamPlan α?(b): the active plans this belief is about may have ended, or may now start a
  // sub-plan.
  const Belief& belief = record.belief;
  for (const top::PlanTemplate& plan : team_.plans().templates()) {
    auto binding = binding_from(belief, team_.input_keys(plan));
    if (!binding) {
      continue;
    }
    state::PlanInstance* instance = state_.plans.active_for(plan.name, *binding);
    if (instance == nullptr || !instance->member) {
      continue;
    }
    check_postconditions(*instance);
    if (instance->active() && instance->instantiated_here) {
      start_subplans(*instance);
    }
  }
}

// startTeamPlan α?(b): a precondition group holds for the binding this belief carries.
void Semantics::start_plans(const state::BeliefRecord& record) {
  const Belief& belief = record.belief;
  for (const top::PlanTemplate* plan : team_.top_level_templates()) {
    for (const top::Condition& group : plan->preconditions) {
      if (!group.belief_class.empty() && group.belief_class != belief.cls()) {
        continue;
      }
      auto binding = binding_from(belief, team_.input_keys(*plan));
      if (!binding) {
        continue;
      }
      if (params_.instantiation == coordination::Params::Instantiation::SensedOnly &&
          record.origin != state::Origin::Rap) {
        continue;
      }
      if (state_.plans.active_for(plan->name, *binding) != nullptr) {
        break;  // one plan per binding: it exists already
      }
      // A plan that ended is started again only by a change made after it ended, so that a
      // plan ending at once (its postcondition already true) is not restarted forever.
      const auto incarnation = state_.plans.next_incarnation(plan->name, *binding);
      if (incarnation > 1) {
        const auto* last =
            state_.plans.find(state::plan_instance_id(plan->name, *binding, incarnation - 1));
        if (last != nullptr && last->ended_at_version >= record.version) {
          break;
        }
      }
      if (holds(group, *binding, TimePoint::min(), nullptr)) {
        instantiate(*plan, std::move(*binding), "");
        break;
      }
    }
  }
}

void Semantics::instantiate(const top::PlanTemplate& plan, Binding binding,
                            const std::string& parent) {
  state::PlanInstance instance;
  instance.plan = &plan;
  instance.incarnation = state_.plans.next_incarnation(plan.name, binding);
  instance.id = state::plan_instance_id(plan.name, binding, instance.incarnation);
  instance.binding = std::move(binding);
  instance.parent = parent;
  instance.member = true;
  instance.instantiated_here = true;
  instance.members.insert(my_id());
  instance.started_at = effects_.now();
  instance.roles.resize(plan.roles.size() + (plan.time_limit ? 1 : 0));
  if (plan.time_limit) {
    instance.roles.back().status = Status::Waiting;
  }
  const std::string id = instance.id;
  state_.plans.add(std::move(instance));
  ++state_.counters.plans_instantiated;
  if (!parent.empty()) {
    if (auto* parent_plan = state_.plans.find(parent)) {
      parent_plan->children.push_back(id);
    }
  }
  log(LogLevel::Debug, fmt::format("instantiated {}", id));
  push(PlanStarted{id});
}

// establishJointCommitment (Algorithm 1, line 6): the team learns of the plan when communicate?
// says the chance of miscoordination is worth the messages.
void Semantics::establish(state::PlanInstance& plan) {
  if (!plan.instantiated_here) {
    return;
  }
  const top::TeamSpec* team = team_of(plan);
  const auto& members = team_.roster().members(plan.plan->team);
  const auto& my_teams = state_.me.spec->teams;
  const bool in_team =
      std::find(my_teams.begin(), my_teams.end(), plan.plan->team) != my_teams.end();
  const std::size_t others = members.size() - (in_team ? 1 : 0);
  if (others == 0) {
    return;
  }
  // Decide on the count first: a team of thousands is not listed for a message never sent.
  if (!communicate(team, others)) {
    // The whole team is not worth telling, but other proxies may have instantiated the same plan
    // at the same time (they saw the same fire). One teammate, the same for every proxy that
    // instantiates this plan (the roster's member list, the same everywhere, indexed by a stable
    // hash of the plan id), is told instead; it becomes a member of each of their instances, so
    // their claims on roles meet there and conflicts are resolved as if the team had been told.
    // One message per instantiation, and O(1) work, whatever the team's size. It is sent when
    // this event is handled (tell_rendezvous), not now: when the plan's first role-allocation
    // pass goes to that teammate (select starts its ties there), the pass carries the plan and
    // its members, and the plan-established would tell it nothing new (issue 11).
    const std::size_t meet =
        members[detail::stable_hash(plan.id, plan.plan->team) % members.size()];
    if (meet != state_.me.index) {
      plan.members.insert(team_.roster().raps()[meet].id);
      rendezvous_due_.emplace_back(plan.id, meet);
    }
    return;
  }
  // communicate? said the team is worth telling; of it, only the teammates that may act on the
  // plan are told (seed 003 section 4: "incapable RAPs may never know anything about it"). The
  // decision was taken on the whole team, so a smaller audience never turns a "no" into a "yes".
  std::vector<RapId> recipients;
  recipients.reserve(others);
  for (std::size_t rap : members) {
    if (rap != state_.me.index && told_of_plan(*plan.plan, rap)) {
      recipients.push_back(team_.roster().raps()[rap].id);
    }
  }
  plan.members.insert(recipients.begin(), recipients.end());
  const PlanDescriptor descriptor = plan.descriptor();
  for (const RapId& rap : recipients) {
    send(Message{{}, rap, msg::PlanEstablished{descriptor}});
  }
}

bool Semantics::told_of_plan(const top::PlanTemplate& plan, std::size_t rap) const {
  const top::RapSpec& spec = team_.roster().raps()[rap];
  if (spec.allocation_expert) {
    return true;  // it may be asked to allocate any role of the plan, or to decide its time limit
  }
  // The plan and the sub-plans it may start, each once (a template may be reached twice).
  std::vector<const top::PlanTemplate*> tree{&plan};
  bool any_role = false;
  for (std::size_t i = 0; i < tree.size(); ++i) {
    for (const top::RoleSpec& role : tree[i]->roles) {
      any_role = true;
      if (spec.capability(role.capability) > 0) {
        return true;
      }
    }
    for (const auto& ref : tree[i]->subplans) {
      const top::PlanTemplate* child = team_.plans().find(ref.template_name);
      if (child != nullptr && std::find(tree.begin(), tree.end(), child) == tree.end()) {
        tree.push_back(child);
      }
    }
  }
  return !any_role;
}

std::optional<std::size_t> Semantics::rendezvous(const top::PlanTemplate& plan,
                                                 const std::string& plan_id) const {
  const auto& members = team_.roster().members(plan.team);
  if (members.size() < 2 || communicate(team_.roster().find_team(plan.team), members.size() - 1)) {
    return std::nullopt;
  }
  return members[detail::stable_hash(plan_id, plan.team) % members.size()];
}

void Semantics::tell_rendezvous() {
  const auto due = std::move(rendezvous_due_);
  rendezvous_due_.clear();
  for (const auto& [id, meet] : due) {
    const state::PlanInstance* plan = state_.plans.find(id);
    if (plan == nullptr || !plan->active()) {
      continue;  // it ended while this event was handled: its plan-ended told the teammate
    }
    send(Message{{}, team_.roster().raps()[meet].id, msg::PlanEstablished{plan->descriptor()}});
  }
}

state::PlanInstance* Semantics::join(const PlanDescriptor& descriptor, const RapId& from,
                                     bool member) {
  if (state::PlanInstance* known = state_.plans.find(descriptor.id)) {
    if (known->active()) {
      known->members.insert(descriptor.members.begin(), descriptor.members.end());
      known->members.insert(from);
      if (member && !known->member) {
        known->member = true;
        known->members.insert(my_id());
      }
    }
    return known;
  }
  const top::PlanTemplate* plan = team_.plans().find(descriptor.template_name);
  if (plan == nullptr) {
    log(LogLevel::Warning, fmt::format("{} sent plan {} of template '{}', which this proxy does "
                                       "not have; ignored",
                                       from, descriptor.id, descriptor.template_name));
    return nullptr;
  }
  // The identity must be the one the template and binding give; anything else is malformed.
  std::uint32_t incarnation = 1;
  const std::string base = state::plan_instance_id(plan->name, descriptor.binding, 1);
  if (descriptor.id != base) {
    const auto hash = descriptor.id.rfind('#');
    if (hash == std::string::npos || descriptor.id.compare(0, hash, base) != 0 ||
        !std::all_of(descriptor.id.begin() + static_cast<std::ptrdiff_t>(hash) + 1,
                     descriptor.id.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
        descriptor.id.size() - hash > 9 || descriptor.id.size() == hash + 1) {
      log(LogLevel::Warning, fmt::format("{} sent plan id '{}', which does not match its template "
                                         "and binding; ignored",
                                         from, descriptor.id));
      return nullptr;
    }
    incarnation = static_cast<std::uint32_t>(std::stoul(descriptor.id.substr(hash + 1)));
  }
  if (state_.plans.ended(descriptor.id)) {
    return nullptr;  // we heard it ended before we ever knew it
  }
  state::PlanInstance instance;
  instance.id = descriptor.id;
  instance.plan = plan;
  instance.binding = descriptor.binding;
  instance.incarnation = incarnation;
  instance.parent = descriptor.parent;
  instance.members.insert(descriptor.members.begin(), descriptor.members.end());
  instance.members.insert(from);
  instance.known_from = from;
  instance.member = member;
  if (member) {
    instance.members.insert(my_id());
  }
  instance.started_at = descriptor.started_at;
  instance.roles.resize(plan->roles.size() + (plan->time_limit ? 1 : 0));
  for (const auto& constraint : plan->constraints) {
    if (constraint.kind == top::RoleConstraint::Kind::Sequence) {
      for (std::size_t i = 1; i < constraint.roles.size(); ++i) {
        instance.roles[constraint.roles[i]].status = Status::Waiting;
      }
    }
  }
  if (plan->time_limit) {
    instance.roles.back().status = Status::Waiting;
  }
  return &state_.plans.add(std::move(instance));
}

// The plan's roles need RAPs (Algorithm 1, line 7: ALLOCATEROLE role(α)). A Sequence opens only
// its first role; XOR roles are all allocated and the first filled withdraws the others; AND roles
// are allocated as usual and start together (tell_rap).
void Semantics::start_roles(state::PlanInstance& plan) {
  if (!plan.instantiated_here) {
    return;
  }
  const auto& roles = plan.plan->roles;
  for (const auto& constraint : plan.plan->constraints) {
    if (constraint.kind == top::RoleConstraint::Kind::Sequence) {
      for (std::size_t i = 1; i < constraint.roles.size(); ++i) {
        plan.roles[constraint.roles[i]].status = Status::Waiting;
      }
    }
  }
  for (std::size_t i = 0; i < roles.size(); ++i) {
    if (plan.roles[i].status == Status::Open) {
      push(RoleOpened{RoleRef{plan.id, roles[i].label}});
    }
  }
  if (plan.plan->time_limit) {
    plan.time_limit_timer = effects_.schedule(plan.plan->time_limit->limit,
                                              Timer{Timer::Kind::TimeLimit, {plan.id, {}}, 0});
  }
}

// Sub-plans start with their parent, under the parent's binding restricted to the child's
// inputs (the whole binding for a child without inputs: TeamContext::input_keys), when their own
// preconditions hold (at once if they have none). Each <SubPlan> starts at most once per parent
// instance: a child that ended is not started again by the next belief about the binding (for a
// child without preconditions that would be any belief at all, its own evidence included).
void Semantics::start_subplans(state::PlanInstance& plan) {
  for (const auto& ref : plan.plan->subplans) {
    const top::PlanTemplate* child = team_.plans().find(ref.template_name);
    if (child == nullptr) {
      continue;
    }
    const bool started =
        std::any_of(plan.children.begin(), plan.children.end(), [&](const std::string& id) {
          const auto* known = state_.plans.find(id);
          return known != nullptr && known->plan == child;
        });
    if (started) {
      continue;
    }
    Binding binding = restrict_binding(plan.binding, team_.input_keys(*child));
    if (state_.plans.active_for(child->name, binding) != nullptr) {
      continue;
    }
    const bool ready = child->preconditions.empty() ||
                       std::any_of(child->preconditions.begin(), child->preconditions.end(),
                                   [&](const top::Condition& c) {
                                     return holds(c, binding, TimePoint::min(), nullptr);
                                   });
    if (ready) {
      instantiate(*child, std::move(binding), plan.id);
    }
  }
}

// endTeamPlan α? (Algorithm 1, line 8): the first postcondition that holds ends the plan.
void Semantics::check_postconditions(state::PlanInstance& plan) {
  if (!plan.active() || !plan.member) {
    return;
  }
  for (const top::Postcondition& post : plan.plan->postconditions) {
    // Only what was learned since the plan started counts: a teammate that still remembers the
    // last fire here going out must not end the plan for the fire that burns now.
    std::vector<Evidence> evidence;
    if (!holds(post.condition, plan.binding, plan.started_at, &evidence)) {
      continue;
    }
    switch (post.type) {
      case Termination::Achieved:
        terminate_achieved(plan, std::move(evidence));
        break;
      case Termination::Unachievable:
        terminate_unachievable(plan, std::move(evidence));
        break;
      case Termination::Irrelevant:
        terminate_irrelevant(plan, std::move(evidence));
        break;
    }
    return;
  }
}

// STEAM: a member that comes to believe the goal is reached makes it mutually believed.
void Semantics::terminate_achieved(state::PlanInstance& plan, std::vector<Evidence> evidence) {
  end_commitment(plan, Termination::Achieved, std::move(evidence), {});
}

// STEAM: a member that comes to believe the goal cannot be reached tells the team.
void Semantics::terminate_unachievable(state::PlanInstance& plan, std::vector<Evidence> evidence) {
  end_commitment(plan, Termination::Unachievable, std::move(evidence), {});
}

// STEAM: a member that comes to believe the goal no longer matters tells the team.
void Semantics::terminate_irrelevant(state::PlanInstance& plan, std::vector<Evidence> evidence) {
  end_commitment(plan, Termination::Irrelevant, std::move(evidence), {});
}

// endJointCommitment (Algorithm 1, line 9): the plan ends here, every member is told (each
// relays to the members it knows that the message did not list), its roles are released and the
// RAPs that held them told, its sub-plans end with it.
void Semantics::end_commitment(state::PlanInstance& plan, Termination how,
                               std::vector<Evidence> evidence, std::vector<RapId> told) {
  if (!plan.active()) {
    return;
  }
  plan.ended = how;
  plan.ended_at_version = state_.beliefs.version();
  state_.plans.mark_ended(plan);
  if (plan.time_limit_timer != 0) {
    effects_.cancel(plan.time_limit_timer);
    plan.time_limit_timer = 0;
  }
  bool my_load_changed = false;
  std::vector<std::pair<std::size_t, std::uint32_t>> loads_before;  // of the roles' holders
  for (const auto& role : plan.roles) {
    if (role.status == Status::Assigned) {
      const std::size_t holder = index_of(role.holder);
      loads_before.emplace_back(holder, expected_load(holder));
    }
  }
  for (std::size_t i = 0; i < plan.roles.size(); ++i) {
    const RoleRef ref{plan.id, plan.label(i)};
    auto& role = plan.roles[i];
    if (role.status == Status::Assigned && role.holder == my_id()) {
      release_own_role(plan, i, RevokeReason::PlanEnded);
      my_load_changed = true;
    } else if (role.status == Status::Assigned) {
      state_.team.note_released(ref, index_of(role.holder));
    }
    drop_task(ref, RevokeReason::PlanEnded);
    state_.team.resolve_pass(ref);
  }
  log(LogLevel::Info, fmt::format("{} ended: {}", plan.id, to_string(how)));

  std::vector<RapId> recipients;
  for (const RapId& member : plan.members) {
    if (member != my_id() && std::find(told.begin(), told.end(), member) == told.end()) {
      recipients.push_back(member);
    }
  }
  if (std::find(told.begin(), told.end(), my_id()) == told.end()) {
    told.push_back(my_id());
  }
  told.insert(told.end(), recipients.begin(), recipients.end());
  std::sort(told.begin(), told.end());
  for (const RapId& rap : recipients) {
    send(Message{{}, rap, msg::PlanEnded{plan.id, how, told, evidence}});
  }
  // Sub-plans end with their parent: their purpose went with it.
  const std::vector<std::string> children = plan.children;
  for (const std::string& child_id : children) {
    if (auto* child = state_.plans.find(child_id); child != nullptr && child->active()) {
      end_commitment(*child, Termination::Irrelevant, {}, {});
    }
  }
  if (my_load_changed) {
    push(OwnStateChanged{});
  }
  retry_held_roles(loads_before);
}

// A time-limited plan that outlived its limit becomes a meta-reasoning question: a coordination
// role that allocation experts are capable of, allocated like any other role. If nobody decides
// within the limit again, the template's default applies.
void Semantics::time_limit_reached(state::PlanInstance& plan) {
  plan.time_limit_timer = 0;
  if (!plan.active() || !plan.plan->time_limit) {
    return;
  }
  auto& role = plan.roles.back();
  if (role.status != Status::Waiting) {
    return;
  }
  log(LogLevel::Info, fmt::format("{} reached its time limit of {}", plan.id,
                                  format_duration(plan.plan->time_limit->limit)));
  role.status = Status::Open;
  const RoleRef ref{plan.id, std::string(state::kTimeLimitRole)};
  push(RoleOpened{ref});
  plan.time_limit_timer =
      effects_.schedule(plan.plan->time_limit->limit, Timer{Timer::Kind::DecisionTimeout, ref, 0});
}

void Semantics::apply_time_limit_default(state::PlanInstance& plan) {
  if (!plan.active() || !plan.plan->time_limit) {
    return;
  }
  switch (plan.plan->time_limit->otherwise) {
    case top::TimeoutDefault::Continue:
      continue_after_time_limit(plan);
      break;
    case top::TimeoutDefault::Unachievable:
      end_commitment(plan, Termination::Unachievable, {}, {});
      break;
    case top::TimeoutDefault::Irrelevant:
      end_commitment(plan, Termination::Irrelevant, {}, {});
      break;
  }
}

// The plan goes on: its time-limit role goes back to waiting and the limit starts again.
void Semantics::continue_after_time_limit(state::PlanInstance& plan) {
  const std::size_t index = plan.roles.size() - 1;
  const RoleRef ref{plan.id, std::string(state::kTimeLimitRole)};
  if (plan.roles[index].status == Status::Assigned && plan.roles[index].holder == my_id()) {
    release_own_role(plan, index, RevokeReason::Withdrawn);
  }
  drop_task(ref, RevokeReason::Withdrawn);
  clear_holder(plan, index);
  plan.roles[index] = state::RoleState{};
  plan.roles[index].status = Status::Waiting;
  if (plan.time_limit_timer != 0) {
    effects_.cancel(plan.time_limit_timer);
    plan.time_limit_timer = 0;
  }
  if (plan.instantiated_here) {
    plan.time_limit_timer = effects_.schedule(plan.plan->time_limit->limit,
                                              Timer{Timer::Kind::TimeLimit, {plan.id, {}}, 0});
  }
}

void Semantics::on_rap_decide(const std::string& plan_id, std::optional<Termination> end) {
  state::PlanInstance* plan = state_.plans.find(plan_id);
  if (plan == nullptr || !plan->active() || !plan->plan->time_limit) {
    log(LogLevel::Warning, fmt::format("decision on {} ignored: no such time-limited plan is "
                                       "active here",
                                       plan_id));
    return;
  }
  if (end) {
    end_commitment(*plan, *end, {}, {});
    return;
  }
  for (const RapId& member : plan->members) {
    if (member != my_id()) {
      send(Message{{}, member, msg::PlanDecision{plan->id, std::nullopt, my_id()}});
    }
  }
  continue_after_time_limit(*plan);
}

void Semantics::withdraw_xor_siblings(state::PlanInstance& plan, std::size_t role) {
  for (const auto& constraint : plan.plan->constraints) {
    if (constraint.kind != top::RoleConstraint::Kind::Xor || !in_constraint(constraint, role)) {
      continue;
    }
    const auto& taken = plan.roles[role];
    for (std::size_t sibling : constraint.roles) {
      if (sibling == role) {
        continue;
      }
      auto& other = plan.roles[sibling];
      const RoleRef ref{plan.id, plan.label(sibling)};
      if (other.status == Status::Assigned) {
        // Both were filled at once: the earlier stays, as in resolve_conflict.
        const bool other_first = other.assigned_at < taken.assigned_at ||
                                 (other.assigned_at == taken.assigned_at && sibling < role);
        if (other_first) {
          continue;
        }
        if (other.holder == my_id()) {
          release_own_role(plan, sibling, RevokeReason::Withdrawn);
        } else {
          state_.team.note_released(ref, index_of(other.holder));
        }
      }
      if (other.status != Status::Done) {
        other.status = Status::Withdrawn;
        other.holder.clear();
        drop_task(ref, RevokeReason::Withdrawn);
      }
    }
  }
}

// A Sequence: the role after one that is done is opened (by the proxy whose RAP finished it,
// which learns first; the others only mark it open).
void Semantics::open_sequence_successor(state::PlanInstance& plan, std::size_t role,
                                        bool allocate_here) {
  for (const auto& constraint : plan.plan->constraints) {
    if (constraint.kind != top::RoleConstraint::Kind::Sequence) {
      continue;
    }
    auto it = std::find(constraint.roles.begin(), constraint.roles.end(), role);
    if (it == constraint.roles.end() || it + 1 == constraint.roles.end()) {
      continue;
    }
    auto& next = plan.roles[*(it + 1)];
    if (next.status == Status::Waiting) {
      next.status = Status::Open;
      if (allocate_here) {
        push(RoleOpened{RoleRef{plan.id, plan.label(*(it + 1))}});
      }
    }
  }
}

}  // namespace rapteam::proxy
