// check_plans_against_roster: what only plans and roster together can show (seed 003: a role is
// allocated among the capable RAPs of the plan's team, so a role none of them can fill would wait
// forever).
#include <algorithm>
#include <limits>
#include <set>

#include <fmt/format.h>

#include <rapteam/top/loader.hpp>

namespace rapteam::top {

namespace {

/// "; did you mean 'x'?" when `word` is a likely typo of one of `candidates`; otherwise the nearest
/// of them by edit distance ("; the nearest ... is 'x'"), so that the message always names what
/// there is; empty when there are no candidates.
std::string nearest(std::string_view word, const std::vector<std::string>& candidates,
                    std::string_view what) {
  if (candidates.empty()) {
    return {};
  }
  if (const auto best = did_you_mean(word, candidates)) {
    return fmt::format("; did you mean '{}'?", *best);
  }
  const std::string* closest = nullptr;
  std::size_t distance = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    if (const auto d = edit_distance(word, c); d < distance) {
      distance = d;
      closest = &c;
    }
  }
  return fmt::format("; the nearest {} is '{}'", what, *closest);
}

/// "; did you mean 'x'?" when `word` is a likely typo of one of `candidates`, else empty.
std::string did_you_mean_hint(std::string_view word, const std::vector<std::string>& candidates) {
  const auto best = did_you_mean(word, candidates);
  return best ? fmt::format("; did you mean '{}'?", *best) : std::string();
}

}  // namespace

std::vector<Diagnostic> check_plans_against_roster(const PlanLibrary& plans, const Roster& roster) {
  std::vector<Diagnostic> errors;
  std::vector<std::string> team_names;
  for (const auto& t : roster.teams()) {
    team_names.push_back(t.name);
  }
  for (const auto& plan : plans.templates()) {
    if (roster.find_team(plan.team) == nullptr) {
      const auto best = did_you_mean(plan.team, team_names);
      errors.push_back(
          {plan.team_where,
           fmt::format("plan '{}' is for unknown team '{}'{}", plan.name, plan.team,
                       best ? fmt::format("; did you mean '{}'?", *best)
                       : team_names.empty()
                           ? std::string("; the roster defines no team")
                           : fmt::format("; the roster defines {}", fmt::join(team_names, ", ")))});
      continue;
    }
    const auto& members = roster.members(plan.team);
    for (const auto& role : plan.roles) {
      // A capability of 0 is "cannot" (seed 003, 4.1.1: c_i in [0, 1], 0 = incapable).
      const bool fillable = std::any_of(members.begin(), members.end(), [&](std::size_t i) {
        return roster.raps()[i].capability(role.capability) > 0.0;
      });
      if (!fillable) {
        const std::string which =
            role.label == role.name ? std::string() : fmt::format(" ({})", role.label);
        // What the team's RAPs can do, for the hint: a misspelt capability is the common cause.
        std::set<std::string> offered;
        for (const std::size_t i : members) {
          for (const auto& [name, value] : roster.raps()[i].capabilities) {
            if (value > 0.0) {
              offered.insert(name);
            }
          }
        }
        // A RAP outside the team that has it: the membership is what is missing, not the name.
        std::string outside;
        for (const auto& rap : roster.raps()) {
          if (rap.capability(role.capability) > 0.0) {
            outside = fmt::format("; RAP '{}' has it, but is not a member of team '{}'", rap.id,
                                  plan.team);
            break;
          }
        }
        errors.push_back(
            {role.where,
             fmt::format("role '{}'{} needs capability '{}', which no RAP of team '{}' has{}",
                         role.name, which, role.capability, plan.team,
                         !outside.empty()
                             ? outside
                             : nearest(role.capability, {offered.begin(), offered.end()},
                                       fmt::format("capability team '{}' has", plan.team)))});
      }
    }
  }
  return errors;
}

std::vector<Diagnostic> check_capabilities_used(const PlanLibrary& plans, const Roster& roster) {
  std::set<std::string, std::less<>> needed;
  for (const auto& plan : plans.templates()) {
    for (const auto& role : plan.roles) {
      needed.insert(role.capability);
    }
  }
  const std::vector<std::string> candidates(needed.begin(), needed.end());
  std::vector<Diagnostic> warnings;
  std::set<std::string, std::less<>> reported;  // once per capability, at its first listing
  for (const auto& rap : roster.raps()) {
    for (const auto& [name, value] : rap.capabilities) {
      if (needed.contains(name) || !reported.insert(name).second) {
        continue;
      }
      const auto at = rap.capability_where.find(name);
      warnings.push_back(
          {at != rap.capability_where.end() ? at->second : rap.where,
           // A likely typo gets its did-you-mean; a capability only other plans use (a roster
           // validated with some of its plans) gets no hint, since no name is nearer the truth.
           fmt::format("RAP '{}' lists capability '{}', which no plan needs{}", rap.id, name,
                       did_you_mean_hint(name, candidates)),
           Diagnostic::Severity::Warning});
    }
  }
  return warnings;
}

}  // namespace rapteam::top
