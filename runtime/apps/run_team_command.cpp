// `rapteam run --roster TEAM.xml --plans DIR --script EVENTS.xml`: any team, not only the rescue
// team, run without writing C++ on the simulated clock with scripted RAPs
// (rapteam/testing/team_script.hpp). The trace goes to stdout as the run makes it, then a summary;
// with --json the trace goes to stderr and stdout gets the summary as one JSON object.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <rapteam/testing/team_script.hpp>

#include "commands.hpp"

namespace rapteam::cli {

namespace {

// Options `run` may already have from a component's own run, read from there when it does.
constexpr const char* kShared[] = {"--json", "--seed", "--help"};

CLI::Option* own_or_shared(CLI::App& run, const std::string& name) {
  return run.get_option_no_throw(name);
}

}  // namespace

void TeamRunOptions::add_to(CLI::App& run) {
  run.add_option("--roster", roster,
                 "Run a team of your own: its roster (<Roster>); needs --plans and --script");
  run.add_option("--plans", plans,
                 "With --roster: plan files, or folders whose *.xml plan files are all loaded");
  run.add_option("--script", script,
                 "With --roster: what happens, in order (<TeamScript>, plans/schema/"
                 "team-script.xsd; docs/testing-plans.md)");
  if (own_or_shared(run, "--json") == nullptr) {
    run.add_flag("--json", json_,
                 "Print the summary as one JSON object (the trace goes to stderr)");
  }
  if (own_or_shared(run, "--seed") == nullptr) {
    run.add_option("--seed", seed_, "The network's seed (in place of the script's <Setup Seed>)")
        ->check(command::seed_check());
  }
  run_ = &run;
}

bool TeamRunOptions::run_if_asked() const {
  const bool asked = roster || !plans.empty() || script;
  if (!asked) {
    return false;
  }
  auto usage = [](const std::string& message) {
    std::fprintf(stderr, "rapteam run: %s\n", message.c_str());
    throw CLI::RuntimeError(command::kExitUsage);
  };
  if (!roster || plans.empty() || !script) {
    usage("a team run needs --roster TEAM.xml, --plans FILE|DIR and --script EVENTS.xml");
  }
  // The other options of `run` belong to a component's own run (the rescue scenario).
  for (const CLI::Option* option : run_->get_options()) {
    const std::string name = option->get_name();
    const bool mine = name == "--roster" || name == "--plans" || name == "--script";
    const bool shared =
        std::find(std::begin(kShared), std::end(kShared), name) != std::end(kShared);
    if (!mine && !shared && option->count() > 0) {
      usage(fmt::format("{} is not an option of a team run (--roster)", name));
    }
  }
  std::vector<std::string> files = {*roster, *script};
  for (const auto& p : plans) {
    if (!std::filesystem::is_directory(p)) {
      files.push_back(p);
    }
  }
  command::require_readable_files(files);

  const bool json = run_->get_option("--json")->count() > 0;
  testing::TeamScriptOptions options;
  if (const CLI::Option* seed = run_->get_option("--seed"); seed->count() > 0) {
    options.seed = seed->as<std::uint64_t>();
  }
  options.trace = [json](const std::string& line) {
    std::fprintf(json ? stderr : stdout, "%s\n", line.c_str());
  };
  const std::vector<std::filesystem::path> plan_paths(plans.begin(), plans.end());
  const auto result = testing::run_team_script(*roster, plan_paths, *script, options);
  if (!result.errors.empty()) {
    for (const auto& e : result.errors) {
      std::fprintf(stderr, "%s\n", e.str().c_str());
    }
    std::fprintf(stderr, "rapteam run: %zu error%s; nothing ran\n", result.errors.size(),
                 result.errors.size() == 1 ? "" : "s");
    throw CLI::RuntimeError(command::kExitFailed);
  }
  if (json) {
    std::printf("%s\n", result.summary_json.c_str());
  } else {
    std::printf("%s", result.summary_text.c_str());
  }
  for (const auto& p : result.problems) {
    std::fprintf(stderr, "%s\n", p.c_str());
  }
  if (!result.problems.empty()) {
    throw CLI::RuntimeError(command::kExitFailed);
  }
  return true;
}

command::DocumentType team_script_document_type() {
  return {.root_element = std::string(testing::kTeamScriptRoot),
          .one = "team script",
          .many = "team scripts",
          .check = [](const std::vector<std::filesystem::path>& files,
                      std::vector<Diagnostic>& errors) {
            std::size_t good = 0;
            for (const auto& file : files) {
              auto found = testing::check_team_script(file);
              good += found.empty() ? 1 : 0;
              errors.insert(errors.end(), found.begin(), found.end());
            }
            return good;
          }};
}

CLI::App* add_team_run_command(CLI::App& app, const std::shared_ptr<TeamRunOptions>& team) {
  auto* cmd = app.add_subcommand(
      "run",
      "Run a team of your own (--roster, --plans, --script) on the simulated clock with "
      "scripted RAPs, and print a trace and a summary");
  team->add_to(*cmd);
  cmd->footer(
      "Exit status: 0 on success, 1 if a file has an error or a step could not be done, 2 for "
      "bad usage (an unknown option, a missing file).\nSee docs/testing-plans.md.");
  cmd->callback([team] {
    if (!team->run_if_asked()) {
      std::fprintf(stderr,
                   "rapteam run: this build runs a team of your own: --roster TEAM.xml --plans "
                   "FILE|DIR --script EVENTS.xml\n");
      throw CLI::RuntimeError(command::kExitUsage);
    }
  });
  return cmd;
}

}  // namespace rapteam::cli
