// `rapteam validate FILE...`: checks team plans, rosters, plan tests and scenarios (any mix, in
// any order) the way the runtime will load them, prints every mistake as FILE:LINE:COL: error:
// MESSAGE on stderr, and exits non-zero if there is any. Each file's kind comes from its root
// element; all plan files form one library (so duplicates and sub-plans are checked across files),
// and plans are checked against every roster given with them.
//
// A new kind of document is one check function and one row in kChecks; a component adds its own
// kinds (the rescue component's scenarios) as command::DocumentType.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include <rapteam/testing/plan_test_runner.hpp>
#include <rapteam/top/loader.hpp>
#include <rapteam/xml/parser.hpp>

#include "commands.hpp"

namespace rapteam::cli {

namespace {

namespace fs = std::filesystem;
using rapteam::Diagnostic;
using top::DocumentKind;

/// What the checks of one run share: the errors, what loaded, and a summary line per kind.
struct Session {
  std::vector<Diagnostic> errors;
  std::vector<Diagnostic> warnings;  // printed, but the files are valid
  std::vector<std::string> summary;
  std::optional<top::PlanLibrary> plans;
  std::vector<std::pair<fs::path, top::Roster>> rosters;
  std::vector<command::DocumentType>
      component_types;  // the kinds the components of this build load
  std::shared_ptr<const proxy::AdapterRegistry> adapters;  // what the components register

  void add(std::vector<Diagnostic> more) {
    errors.insert(errors.end(), std::make_move_iterator(more.begin()),
                  std::make_move_iterator(more.end()));
  }
};

std::string count(std::size_t n, std::string_view one, std::string_view many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

void check_plans(const std::vector<fs::path>& files, Session& session) {
  auto loaded = top::load_plans(files);
  if (!loaded.ok()) {
    session.add(std::move(loaded.errors));
    return;
  }
  session.summary.push_back(fmt::format("{} ({})", count(files.size(), "plan file", "plan files"),
                                        count(loaded.value->templates().size(), "plan", "plans")));
  session.plans = std::move(*loaded.value);
}

void check_rosters(const std::vector<fs::path>& files, Session& session) {
  std::size_t teams = 0;
  std::size_t raps = 0;
  for (const auto& file : files) {
    auto loaded = top::load_roster(file);
    if (!loaded.ok()) {
      session.add(std::move(loaded.errors));
      continue;
    }
    // Adapter names and parameters against the manifests of this build's adapters.
    if (session.adapters) {
      session.add(session.adapters->check(*loaded.value));
    }
    teams += loaded.value->teams().size();
    raps += loaded.value->raps().size();
    session.rosters.emplace_back(file, std::move(*loaded.value));
  }
  if (!session.rosters.empty()) {
    session.summary.push_back(
        fmt::format("{} ({}, {})", count(session.rosters.size(), "roster", "rosters"),
                    count(teams, "team", "teams"), count(raps, "RAP", "RAPs")));
  }
}

// Plan-test files: the file itself, and the roster and plans it names, checked together.
void check_plan_tests(const std::vector<fs::path>& files, Session& session) {
  std::size_t tests = 0;
  std::size_t good = 0;
  for (const auto& file : files) {
    auto check = testing::check_plan_test_file(file);
    if (!check.errors.empty()) {
      session.add(std::move(check.errors));
      continue;
    }
    tests += check.tests;
    ++good;
  }
  if (good > 0) {
    session.summary.push_back(fmt::format("{} ({})",
                                          count(good, "plan test file", "plan test files"),
                                          count(tests, "test", "tests")));
  }
}

// Documents of a kind a component loads (the rescue component's scenarios): each goes to the
// component whose root element it has; the rest are unknown.
void check_unknown(const std::vector<fs::path>& files, Session& session);

void check_others(const std::vector<fs::path>& files, Session& session) {
  // Each file's root is read once (it may mean parsing up to the end of a long start tag).
  std::map<std::string, std::vector<fs::path>, std::less<>> by_root;
  std::vector<fs::path> unknown;
  for (const auto& file : files) {
    const auto root = xml::peek_root_element(file);
    const bool owned =
        root && std::any_of(session.component_types.begin(), session.component_types.end(),
                            [&](const auto& t) { return t.root_element == root->name; });
    if (owned) {
      by_root[root->name].push_back(file);
    } else {
      unknown.push_back(file);
    }
  }
  for (const auto& type : session.component_types) {
    const auto mine = by_root.find(type.root_element);
    if (mine == by_root.end()) {
      continue;
    }
    if (const std::size_t good = type.check(mine->second, session.errors); good > 0) {
      session.summary.push_back(count(good, type.one, type.many));
    }
  }
  if (!unknown.empty()) {
    check_unknown(unknown, session);
  }
}

// Not a document we know: say why (it is not XML, or its root is something else).
void check_unknown(const std::vector<fs::path>& files, Session& session) {
  for (const auto& file : files) {
    auto parsed = xml::parse_file(file);
    if (!parsed.ok()) {
      session.add(std::move(parsed.errors));
      continue;
    }
    const xml::Element& root = parsed.value->root;
    std::vector<std::string> known = {"TeamPlanTemplate", "TeamPlans", "Roster", "PlanTests"};
    std::vector<std::string> listed = {"TeamPlanTemplate", "TeamPlans (plans)", "Roster",
                                       "PlanTests"};
    for (const auto& type : session.component_types) {
      known.push_back(type.root_element);
      listed.push_back(type.root_element);
    }
    const std::string last = listed.back();
    listed.pop_back();
    const auto best = rapteam::did_you_mean(root.name, known);
    session.errors.push_back(
        {root.where, fmt::format("unknown document: root element <{}> is none of {} or {}{}",
                                 root.name, fmt::join(listed, ", "), last,
                                 best ? fmt::format("; did you mean <{}>?", *best) : "")});
  }
}

struct KindCheck {
  DocumentKind kind;
  void (*check)(const std::vector<fs::path>&, Session&);
};

// In the order they run: rosters may be checked against the plans loaded before them.
const KindCheck kChecks[] = {
    {DocumentKind::Plans, check_plans},          {DocumentKind::Roster, check_rosters},
    {DocumentKind::PlanTests, check_plan_tests}, {DocumentKind::Other, check_others},
    {DocumentKind::Unknown, check_unknown},
};

// A plan set and each roster it will run with.
void check_together(Session& session) {
  if (!session.plans || session.rosters.empty()) {
    return;
  }
  for (const auto& [file, roster] : session.rosters) {
    auto errors = top::check_plans_against_roster(*session.plans, roster);
    if (session.rosters.size() > 1) {
      for (auto& e : errors) {
        e.message += fmt::format(" (with roster {})", file.string());
      }
    }
    session.add(std::move(errors));
    auto warnings = top::check_capabilities_used(*session.plans, roster);
    session.warnings.insert(session.warnings.end(), warnings.begin(), warnings.end());
  }
  session.summary.push_back("checked together");
}

void run_validate(const std::vector<std::string>& names,
                  const std::vector<command::DocumentType>& more,
                  const std::shared_ptr<const proxy::AdapterRegistry>& adapters) {
  std::map<DocumentKind, std::vector<fs::path>> by_kind;
  for (const auto& name : names) {
    by_kind[top::sniff_document_kind(name)].push_back(name);
  }
  Session session;
  session.component_types = more;
  session.adapters = adapters;
  for (const auto& [kind, check] : kChecks) {
    if (auto it = by_kind.find(kind); it != by_kind.end()) {
      check(it->second, session);
    }
  }
  check_together(session);
  // Errors and warnings together, in the order the files were named.
  std::vector<Diagnostic> printed = session.errors;
  printed.insert(printed.end(), session.warnings.begin(), session.warnings.end());
  sort_diagnostics(printed, names);
  for (const auto& d : printed) {
    std::fprintf(stderr, "%s\n", d.str().c_str());
  }
  if (!session.errors.empty()) {
    std::fprintf(stderr, "rapteam validate: %s\n",
                 count(session.errors.size(), "error", "errors").c_str());
    // Every file is checked and every mistake reported; a file named here that is not there
    // makes it bad usage rather than a failed check.
    const bool missing = std::any_of(names.begin(), names.end(), [](const std::string& name) {
      std::error_code ec;
      return !fs::exists(name, ec) || fs::is_directory(name, ec);
    });
    throw CLI::RuntimeError(missing ? command::kExitUsage : command::kExitFailed);
  }
  std::printf("ok: %s\n", fmt::format("{}", fmt::join(session.summary, ", ")).c_str());
}

// ", scenarios" (or " and scenarios (<Scenario>)"): the kinds this build's components add.
std::string component_kinds(const std::vector<command::DocumentType>& types, std::string_view last,
                            bool with_root = false) {
  std::string text;
  for (std::size_t i = 0; i < types.size(); ++i) {
    text += i + 1 == types.size() ? std::string(last) : std::string(", ");
    text += types[i].many;
    if (with_root) {
      text += fmt::format(" (<{}>)", types[i].root_element);
    }
  }
  return text;
}

}  // namespace

void add_validate_command(CLI::App& app, std::vector<command::DocumentType> more,
                          std::shared_ptr<const proxy::AdapterRegistry> adapters) {
  auto* cmd = app.add_subcommand(
      "validate",
      fmt::format("Check team plans, rosters, plan tests{}: every mistake is printed as "
                  "FILE:LINE:COL: error: MESSAGE",
                  component_kinds(more, " and ")));
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("files", *files,
                  fmt::format("Plan files (<TeamPlanTemplate>, <TeamPlans>), rosters (<Roster>), "
                              "plan tests (<PlanTests>){}, in any order; plans are checked "
                              "against each roster given",
                              component_kinds(more, " and ", true)))
      ->required();
  cmd->footer(
      "Exit status: 0 if every file is valid (warnings do not count), 1 if any error was found, "
      "2 for bad usage (an unknown option, no file, a file that does not exist).\n"
      "A roster's adapter names and parameters are checked against the adapters this build "
      "registers (rapteam adapters lists them).\n"
      "All plan files are loaded as one library; each is rejected whole if it has an error.");
  cmd->callback([files, more = std::move(more), adapters = std::move(adapters)] {
    run_validate(*files, more, adapters);
  });
}

}  // namespace rapteam::cli
