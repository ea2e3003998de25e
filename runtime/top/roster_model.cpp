#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include <rapteam/top/roster_model.hpp>

namespace rapteam::top {

std::string_view to_string(RapKind k) {
  switch (k) {
    case RapKind::Robot:
      return "robot";
    case RapKind::Agent:
      return "agent";
    case RapKind::Person:
      return "person";
  }
  return "?";
}

std::string MaxAsked::str() const {
  switch (kind) {
    case Kind::Count:
      return fmt::format("{}", static_cast<long long>(value));
    case Kind::Percent:
      return fmt::format("{:g}%", value);
    case Kind::Infinite:
      return "infinite";
  }
  return "?";
}

std::optional<MaxAsked> MaxAsked::parse(std::string_view text) {
  if (text == "infinite" || text == "inf" || text == "\xE2\x88\x9E") {
    return infinite();
  }
  const bool percent = !text.empty() && text.back() == '%';
  if (percent) {
    text.remove_suffix(1);
  }
  double value = 0;
  const auto* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value) || value < 0) {
    return std::nullopt;
  }
  if (percent) {
    // A share of the team above all of it means nothing: refused here, for every reader.
    return value <= 100.0 ? std::optional(MaxAsked::percent(value)) : std::nullopt;
  }
  // A count is an int (a team has fewer RAPs than that); a larger one would not convert.
  if (value != std::floor(value) || value > std::numeric_limits<int>::max()) {
    return std::nullopt;
  }
  return MaxAsked::count(static_cast<int>(value));
}

double RapSpec::capability(std::string_view name) const {
  auto it = capabilities.find(name);
  return it == capabilities.end() ? 0.0 : it->second;
}

Roster::Roster(std::vector<TeamSpec> teams, std::vector<RapSpec> raps,
               std::optional<BrokerSpec> broker)
    : teams_(std::move(teams)), raps_(std::move(raps)), broker_(std::move(broker)) {
  for (std::size_t i = 0; i < teams_.size(); ++i) {
    team_by_name_.emplace(teams_[i].name, i);
    members_[teams_[i].name];
  }
  for (std::size_t i = 0; i < raps_.size(); ++i) {
    rap_by_id_.emplace(raps_[i].id, i);
    for (const auto& team : raps_[i].teams) {
      members_[team].push_back(i);
    }
  }
}

const TeamSpec* Roster::find_team(std::string_view name) const {
  auto it = team_by_name_.find(name);
  return it == team_by_name_.end() ? nullptr : &teams_[it->second];
}

const RapSpec* Roster::find_rap(std::string_view id) const {
  auto it = rap_by_id_.find(id);
  return it == rap_by_id_.end() ? nullptr : &raps_[it->second];
}

std::optional<std::size_t> Roster::rap_index(std::string_view id) const {
  auto it = rap_by_id_.find(id);
  if (it == rap_by_id_.end()) {
    return std::nullopt;
  }
  return it->second;
}

const std::vector<std::size_t>& Roster::members(std::string_view team) const {
  static const std::vector<std::size_t> none;
  auto it = members_.find(team);
  return it == members_.end() ? none : it->second;
}

}  // namespace rapteam::top
