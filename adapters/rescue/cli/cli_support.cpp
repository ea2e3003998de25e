#include "cli_support.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>

#include <fmt/format.h>
#include <unistd.h>

#include <rapteam/rescue_cli/commands.hpp>
#include <rapteam/rescue_team/scenario_file.hpp>

namespace rapteam::cli::rescue {

void fail(std::string_view command, const std::string& message, int status) {
  std::fprintf(stderr, "rapteam %.*s: %s\n", static_cast<int>(command.size()), command.data(),
               message.c_str());
  throw CLI::RuntimeError(status);
}

rescue_team::ScenarioFile read_scenario(std::string_view command,
                                        const std::optional<std::string>& path) {
  if (!path) {
    rescue_team::ScenarioFile f;
    f.scenario = rapteam::rescue::default_scenario();
    return f;
  }
  auto loaded = rescue_team::load_scenario(*path);
  if (!loaded.ok()) {
    for (const auto& e : loaded.errors) {
      std::fprintf(stderr, "%s\n", e.str().c_str());
    }
    fail(command, fmt::format("{} has {} error{}", *path, loaded.errors.size(),
                              loaded.errors.size() == 1 ? "" : "s"));
  }
  return std::move(*loaded.value);
}

std::string now_stamp() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

Progress::Progress(std::string command)
    : command_(std::move(command)), tty_(isatty(fileno(stderr)) != 0) {}

void Progress::update(std::size_t done, std::size_t total, const std::string& what) {
  if (tty_) {
    std::fprintf(stderr, "\r\033[Krapteam %s: %zu/%zu %s", command_.c_str(), done, total,
                 what.c_str());
    std::fflush(stderr);
    shown_ = true;
    return;
  }
  const std::size_t decile = total > 0 ? done * 10 / total : 10;
  if (decile != last_decile_ || done == total) {
    last_decile_ = decile;
    std::fprintf(stderr, "rapteam %s: %zu/%zu %s\n", command_.c_str(), done, total, what.c_str());
  }
}

void Progress::finish() {
  if (tty_ && shown_) {
    std::fprintf(stderr, "\n");
  }
}

std::string format_summary(const rescue_team::RunSummary& s) {
  std::string out;
  out += fmt::format(
      "scenario '{}', seed {}: {} brigade{}, {} robot{}, {} paramedic{}, fire chief {}, maxAsked "
      "{}\n",
      s.scenario, s.seed, s.brigades, s.brigades == 1 ? "" : "s", s.robots,
      s.robots == 1 ? "" : "s", s.paramedics, s.paramedics == 1 ? "" : "s", s.chief, s.max_asked);
  out += fmt::format("  steps                          {}\n", s.steps);
  out += fmt::format("  share of city destroyed        {:.2f} %\n", 100.0 * s.destroyed_share);
  out += fmt::format("  RoboCup Rescue score           {:.2f}\n", s.robocup_score);
  out += fmt::format("  civilians saved                {} of {} ({} alive)\n", s.civilians_rescued,
                     s.civilians, s.civilians_alive);
  out += fmt::format("  plans created                  {}\n", s.plans_created);
  out +=
      fmt::format("  roles created / allocated      {} / {}\n", s.roles_created, s.roles_allocated);
  // The chief's roles are role-allocation roles, one per escalation to him: a role that comes
  // back to him counts again, so they may outnumber the roles created.
  out += fmt::format(
      "  fire chief's roles             {} role-allocation roles escalated to him (each "
      "escalation\n"
      "                                 counts: one role may reach him many times)\n",
      s.chief_roles);
  out += fmt::format("  tasks he performed             {} ({:.0f} % of his roles)\n",
                     s.chief_performed, 100.0 * s.chief_performed_share);
  out +=
      fmt::format("  escalations, allocation passes {}, {}\n", s.escalations, s.allocation_passes);
  out += fmt::format("  messages sent                  {} ({:.1f} per allocated role)\n",
                     s.messages, s.messages_per_allocated_role);
  for (const auto& [type, n] : s.messages_by_type) {
    out += fmt::format("    {:<28} {}\n", type, n);
  }
  return out;
}

void write_file(std::string_view command, const std::filesystem::path& file,
                const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    fail(command, fmt::format("cannot write {}", file.string()));
  }
}

}  // namespace rapteam::cli::rescue
