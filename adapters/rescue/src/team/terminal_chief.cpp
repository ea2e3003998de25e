#include <algorithm>
#include <charconv>
#include <string>

#include <fmt/format.h>

#include <rapteam/rescue_team/chief.hpp>
#include <rapteam/rescue_team/names.hpp>

namespace rapteam::rescue_team {

namespace {

std::string trim(std::string s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) {
    return {};
  }
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

std::string roles_text(const std::vector<RoleRef>& roles) {
  if (roles.empty()) {
    return "-";
  }
  std::string out;
  for (const auto& r : roles) {
    if (!out.empty()) {
      out += ", ";
    }
    out += r.str();
  }
  return out;
}

}  // namespace

TerminalChief::TerminalChief(std::string id, std::istream& in, std::ostream& out,
                             RoleJournal& journal,
                             std::shared_ptr<const RescueCapabilityModel> model)
    : id_(std::move(id)), in_(in), out_(out), journal_(journal), model_(std::move(model)) {}

void TerminalChief::offer(OfferId offer, const RoleInfo& role) {
  context_->answer(offer, role.kind == RoleKind::Allocation);
}

void TerminalChief::assigned(const RoleInfo& role) {
  if (role.kind != RoleKind::Allocation) {
    return;
  }
  journal_.add(role.role, id_, "chief-task", role.level);
  pending_.push_back(role);
  // He asks the camera over the city for the fire of each task he holds, as the simulated chief
  // does: the frames are what he then sees of its severity.
  if (watcher_ != nullptr && role.name == capability::fight_fire) {
    if (const auto building = bound_building(role.binding)) {
      watcher_->watch(role.role, *building);
    }
  }
}

void TerminalChief::revoked(const RoleInfo& role, RevokeReason /*reason*/) {
  if (role.kind == RoleKind::Allocation && watcher_ != nullptr) {
    watcher_->unwatch(role.role);
  }
  std::erase_if(pending_, [&](const RoleInfo& r) { return r.role == role.role; });
}

void TerminalChief::between_steps(int step) {
  if (quit_ || pending_.empty()) {
    return;
  }
  out_ << fmt::format("\n== step {}: {} role-allocation task{} for the fire chief ==\n", step,
                      pending_.size(), pending_.size() == 1 ? "" : "s");
  std::vector<RoleInfo> still;
  for (std::size_t t = 0; t < pending_.size(); ++t) {
    const RoleInfo& task = pending_[t];
    const auto views = context_->teammates(task.role);
    out_ << fmt::format("\ntask {}/{}: {} (priority {:.2f})\n", t + 1, pending_.size(),
                        task.role.str(), task.priority);
    out_ << fmt::format("  {:>3}  {:<14} {:>10} {:>8}  {}\n", "#", "teammate", "distance", "water",
                        "current roles");
    const auto building = bound_building(task.binding);
    for (std::size_t i = 0; i < views.size(); ++i) {
      const auto& v = views[i];
      const auto x = state_number(v.state, field::x);
      const auto y = state_number(v.state, field::y);
      const auto water = state_number(v.state, field::water);
      std::string distance = "?";
      if (x && y && building) {
        distance = fmt::format("{:.0f} m", model_->distance_to(*x, *y, *building));
      }
      out_ << fmt::format("  {:>3}  {:<14} {:>10} {:>8}  {}{}\n", i + 1, v.id, distance,
                          water ? fmt::format("{:.0f}", *water) : std::string("-"),
                          roles_text(v.roles), v.available ? "" : " (out of action)");
    }
    out_ << "  choose a number, d = drop, Enter = hold, q = hold all and stop asking: "
         << std::flush;
    std::string line;
    if (!std::getline(in_, line)) {
      quit_ = true;
    }
    line = trim(line);
    if (quit_ || line == "q") {
      quit_ = true;
      still.insert(still.end(), pending_.begin() + static_cast<std::ptrdiff_t>(t), pending_.end());
      break;
    }
    if (line.empty()) {
      still.push_back(task);
      continue;
    }
    if (line == "d") {
      journal_.add(task.role, id_, "chief-dropped", task.level);
      context_->drop(task.role);
      continue;
    }
    std::size_t pick = 0;
    const auto [ptr, ec] = std::from_chars(line.data(), line.data() + line.size(), pick);
    if (ec != std::errc() || ptr != line.data() + line.size() || pick < 1 || pick > views.size()) {
      out_ << fmt::format("  '{}' is not one of 1-{}, d, q or Enter; the task is held\n", line,
                          views.size());
      still.push_back(task);
      continue;
    }
    const RapId& chosen = views[pick - 1].id;
    journal_.add(task.role, id_, "chief-assigned", task.level, chosen);
    context_->assign(task.role, chosen);
    out_ << fmt::format("  {} goes to {}\n", task.role.str(), chosen);
  }
  pending_ = std::move(still);
}

}  // namespace rapteam::rescue_team
