// communicate? (seed 003, Algorithm 1, lines 2-4), as STEAM decides it: tell teammates a fact
// when the expected cost of their not knowing it exceeds the cost of the messages.
#include <set>

#include <rapteam/semantics/semantics.hpp>

namespace rapteam::proxy {

// The decision-theoretic rule of STEAM (Tambe 1997; Pynadath and Tambe 2002): communicate when
// p_unknown x cost_of_miscoordination > cost of communicating. The cost of miscoordination is a
// cost to the team as a whole, the cost of communicating is paid per message, so the same fact
// is broadcast in a squad and not in a team of thousands (docs/communication.md).
bool Semantics::communicate(const top::TeamSpec* team, std::size_t recipients) const {
  const top::CommunicationPolicy policy =
      team != nullptr ? team->communication : top::CommunicationPolicy{};
  return policy.p_unknown * policy.cost_of_miscoordination >
         static_cast<double>(recipients) * policy.cost_of_message;
}

// CapabilityInformation: this RAP's capabilities, load or state changed.
void Semantics::communicate_capability() {
  const top::RapSpec& me = *state_.me.spec;
  CapabilityReport report;
  report.rap = me.id;
  report.load = static_cast<std::uint32_t>(state_.me.roles.size());
  report.capacity = static_cast<std::uint32_t>(me.capacity);
  report.available = state_.me.available;
  if (const auto* own = state_.team.find(state_.me.index)) {
    report.capabilities = own->capabilities;
    report.state = own->state;
  }
  std::set<std::size_t> sent;
  for (const std::string& team_name : me.teams) {
    const auto& members = team_.roster().members(team_name);
    const std::size_t others = members.size() - (members.empty() ? 0 : 1);
    if (others == 0 || !communicate(team_.roster().find_team(team_name), others)) {
      continue;
    }
    for (std::size_t rap : members) {
      if (rap != state_.me.index && sent.insert(rap).second) {
        effects_.send(Message{{}, team_.roster().raps()[rap].id, msg::CapabilityInfo{report}});
      }
    }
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
    effects_.send(Message{
        {}, rap, msg::RoleProgress{plan.id, plan.label(role), my_id(), state.progress, done}});
  }
}

}  // namespace rapteam::proxy
