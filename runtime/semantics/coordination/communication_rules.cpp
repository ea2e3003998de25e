// communicate? (seed 003, Algorithm 1, lines 2-4), as STEAM decides it: tell teammates a fact
// when the expected cost of their not knowing it exceeds the cost of the messages.
#include <algorithm>
#include <cmath>
#include <set>

#include <rapteam/semantics/semantics.hpp>

namespace rapteam::proxy {

// The decision-theoretic rule of STEAM (Tambe 1997; Pynadath and Tambe 2002): communicate when
// p_unknown x cost_of_miscoordination > cost of communicating. The cost of miscoordination is a
// cost to the team as a whole, the cost of communicating is paid per message, so the same fact
// is broadcast in a squad and not in a team of thousands (docs/communication.md).
bool Semantics::communicate(const top::TeamSpec* team, std::size_t recipients, double news) const {
  const top::CommunicationPolicy policy =
      team != nullptr ? team->communication : top::CommunicationPolicy{};
  return policy.p_unknown * news * policy.cost_of_miscoordination >
         static_cast<double>(recipients) * policy.cost_of_message;
}

void Semantics::note_load_change(const state::PlanInstance& plan, std::size_t role) {
  state_.capability_told.load_roles.insert(RoleRef{plan.id, plan.label(role)});
}

// The news a capability report carries, against the last one this proxy sent (STEAM's
// p_unknown: the chance that a teammate does not know it and miscoordinates):
// - its RAP failed or came back, or a capability it reports changed: 1;
// - its load changed: 1, unless the role messages (role-accepted, role-released, done,
//   plan-ended) told every recipient that acts on those roles' holders (needs_holder);
// - its state changed (a position, a tank): the largest change it makes to the RAP's capability
//   c_i(state, role) for a domain role of an active plan this proxy knows, from the capability
//   model; 0 for a model that ignores the state.
double Semantics::capability_news(const CapabilityReport& now,
                                  const std::vector<std::size_t>& recipients) const {
  const CapabilityTold& told = state_.capability_told;
  if (!told.sent) {
    return 1.0;  // a first report: the teammates know nothing of this RAP yet
  }
  const CapabilityReport& before = told.report;
  if (now.available != before.available || now.capabilities != before.capabilities) {
    return 1.0;
  }
  if (now.load != before.load) {
    // News to a recipient that acts on the holder of a role whose holding changed (needs_holder)
    // and that the role messages did not reach: it is not a member of the plan.
    const auto& raps = team_.roster().raps();
    if (told.load_roles.empty()) {
      return 1.0;  // no role message explains it
    }
    for (const RoleRef& ref : told.load_roles) {
      const state::PlanInstance* plan = state_.plans.find(ref.plan);
      const auto role = plan != nullptr ? plan->role_index(ref.label) : std::nullopt;
      if (!role) {
        return 1.0;
      }
      for (std::size_t rap : recipients) {
        if (!plan->members.contains(raps[rap].id) && needs_holder(*plan, raps[rap].id)) {
          return 1.0;
        }
      }
    }
  }
  if (now.state == before.state || capabilities_.per_capability_only()) {
    return 0.0;
  }
  // The capability teammates compute from the last report, against the one they would compute
  // from this one, for every role of an active plan this RAP could do.
  const top::RapSpec& me = *state_.me.spec;
  const state::KnownRap* known = state_.team.find(state_.me.index);
  state::KnownRap as_told;
  if (known != nullptr) {
    as_told = *known;
  }
  as_told.state = before.state;
  double news = 0.0;
  for (const auto& [id, plan] : state_.plans.all()) {
    if (!plan.active() || news >= 1.0) {
      continue;
    }
    for (std::size_t role = 0; role < plan.plan->roles.size(); ++role) {
      const auto status = plan.roles[role].status;
      const std::string& capability = plan.plan->roles[role].capability;
      if ((status != state::RoleState::Status::Open &&
           status != state::RoleState::Status::Assigned) ||
          me.capability(capability) <= 0) {
        continue;
      }
      const double c_now = capabilities_.capability({me, known, capability, plan, state_.beliefs});
      const double c_told =
          capabilities_.capability({me, &as_told, capability, plan, state_.beliefs});
      if (std::isfinite(c_now) && std::isfinite(c_told)) {
        news = std::max(news, std::min(1.0, std::abs(c_now - c_told)));
      }
    }
  }
  return news;
}

// CapabilityInformation: this RAP's capabilities, load or state changed. It goes when
// communicate? says the news is worth the messages, and at most once per capability_interval
// per proxy; a change held back by the interval is weighed again when it ends.
void Semantics::communicate_capability() {
  const top::RapSpec& me = *state_.me.spec;
  CapabilityTold& told = state_.capability_told;
  const TimePoint now = effects_.now();
  if ((told.sent || told.experts_sent) && now - told.at < params_.capability_interval) {
    if (told.timer == 0) {
      told.timer = effects_.schedule(told.at + params_.capability_interval - now,
                                     Timer{Timer::Kind::CapabilityReport, {}, 0});
    }
    return;
  }
  CapabilityReport report;
  report.rap = me.id;
  report.load = static_cast<std::uint32_t>(state_.me.roles.size());
  report.capacity = static_cast<std::uint32_t>(me.capacity);
  report.available = state_.me.available;
  if (const auto* own = state_.team.find(state_.me.index)) {
    report.capabilities = own->capabilities;
    report.state = own->state;
  }
  // Teammates that decide allocations (the roster's allocation experts: the fire chief) see the
  // team only through these reports, so any change is news to them; to the others, a change is
  // news as far as it moves what they compute from it (capability_news). A first report is
  // always news: nobody knows anything of this RAP yet.
  const auto& raps = team_.roster().raps();
  std::vector<std::size_t> experts;
  std::vector<std::size_t> peers;
  std::set<std::size_t> listed;
  for (const std::string& team_name : me.teams) {
    const auto& members = team_.roster().members(team_name);
    const std::size_t others = members.size() - (members.empty() ? 0 : 1);
    const top::TeamSpec* team = team_.roster().find_team(team_name);
    // Decide on the count first: a team of thousands is not listed for a report never sent.
    if (others == 0 || !communicate(team, others)) {
      continue;
    }
    std::vector<std::size_t> team_experts;
    std::vector<std::size_t> team_peers;
    for (std::size_t rap : members) {
      if (rap != state_.me.index && !listed.contains(rap)) {
        (raps[rap].allocation_expert ? team_experts : team_peers).push_back(rap);
      }
    }
    const double expert_news = !told.experts_sent || report != told.experts_report ? 1.0 : 0.0;
    if (!team_experts.empty() && communicate(team, team_experts.size(), expert_news)) {
      experts.insert(experts.end(), team_experts.begin(), team_experts.end());
      listed.insert(team_experts.begin(), team_experts.end());
    }
    if (!team_peers.empty() &&
        communicate(team, team_peers.size(), capability_news(report, team_peers))) {
      peers.insert(peers.end(), team_peers.begin(), team_peers.end());
      listed.insert(team_peers.begin(), team_peers.end());
    }
  }
  if (experts.empty() && peers.empty()) {
    return;
  }
  for (std::size_t rap : experts) {
    send(Message{{}, raps[rap].id, msg::CapabilityInfo{report}});
  }
  for (std::size_t rap : peers) {
    send(Message{{}, raps[rap].id, msg::CapabilityInfo{report}});
  }
  told.at = now;
  if (!experts.empty()) {
    told.experts_sent = true;
    told.experts_report = report;
  }
  if (!peers.empty()) {
    told.sent = true;
    told.report = std::move(report);
    told.load_roles.clear();
  }
}

// RoleProgress: progress goes to the plan's members when communicate? says so; "done" always
// goes, since a Sequence constraint waits for it and the members must not keep waiting.
void Semantics::communicate_progress(const state::PlanInstance& plan, std::size_t role, bool done) {
  std::vector<RapId> recipients;
  for (const RapId& member : plan.members) {
    if (member != my_id()) {
      recipients.push_back(member);
    }
  }
  if (recipients.empty() || (!done && !communicate(team_of(plan), recipients.size()))) {
    return;
  }
  const auto& state = plan.roles[role];
  for (const RapId& rap : recipients) {
    send(Message{
        {}, rap, msg::RoleProgress{plan.id, plan.label(role), my_id(), state.progress, done}});
  }
}

}  // namespace rapteam::proxy
