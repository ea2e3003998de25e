// Running a team that is not the rescue team without writing C++ (`rapteam run --roster TEAM.xml
// --plans DIR --script EVENTS.xml`): a roster, plans and a <TeamScript> (plans/schema/
// team-script.xsd; docs/testing-plans.md, "Running a team from the command line") of what happens
// to the team, in order. Every RAP is a ScriptedRap that behaves as the script's <Rap> steps say
// (accept, reject or stay silent, after a delay), on the simulated clock and the in-process
// transport: the same run every time. The run yields a trace people read (plans established and
// ended, roles held and released, every message, with the simulated time) and a JSON summary.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <rapteam/core/diagnostic.hpp>

namespace rapteam::testing {

/// The root element of a team script, for `rapteam validate` to recognise the document.
inline constexpr std::string_view kTeamScriptRoot = "TeamScript";

/// Checks a team script alone (its schema and its numbers): every mistake located.
std::vector<Diagnostic> check_team_script(const std::filesystem::path& script);

struct TeamScriptOptions {
  /// The network's seed, in place of the script's <Setup Seed>.
  std::optional<std::uint64_t> seed;
  /// Called with each trace line as the run makes it ("12.000s plan ... established").
  std::function<void(const std::string&)> trace;
  /// Bound on the tasks one <Settle/> may run: a team that keeps itself busy is reported.
  std::size_t settle_limit = 1'000'000;
};

struct TeamScriptResult {
  /// Mistakes in the roster, the plans or the script (each located, with a did-you-mean where a
  /// RAP, plan or role is misnamed): nothing ran.
  std::vector<Diagnostic> errors;
  /// Steps that could not be done as written once the team ran (a <Settle/> that never went
  /// idle, an <Answer> with no offer waiting): FILE:LINE:COL and what happened.
  std::vector<std::string> problems;
  /// {"roster", "plans", "script", "simulated_seconds", "steps", "messages",
  ///  "messages_by_type", "plans_known": [{"plan", "state"}], "roles": [{"plan", "role",
  ///  "holder"}], "raps": [{"id", "offers", "accepted", "rejected", "holding"}], "problems"}
  std::string summary_json;
  /// The same, for people.
  std::string summary_text;
  bool ok() const { return errors.empty() && problems.empty(); }
};

/// Loads the roster, the plans (files, or folders whose *.xml plan files are all loaded, in name
/// order) and the script, checks them together, and runs the script. Never throws for a bad file.
TeamScriptResult run_team_script(const std::filesystem::path& roster,
                                 const std::vector<std::filesystem::path>& plans,
                                 const std::filesystem::path& script,
                                 const TeamScriptOptions& options = {});

}  // namespace rapteam::testing
