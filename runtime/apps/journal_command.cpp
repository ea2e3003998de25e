// `rapteam journal inspect FILE [--json]` and `rapteam journal check FILE`: what a proxy's journal
// holds, and whether it is sound (docs/journal.md). Both read the file without writing it.
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/journal/journal.hpp>

#include "commands.hpp"

namespace rapteam::cli {

namespace {

struct JournalOptions {
  std::string file;
  bool json = false;
};

[[noreturn]] void refuse(const char* what, const journal::JournalError& e) {
  std::fprintf(stderr, "rapteam journal %s: error: %s\n", what, e.what());
  throw CLI::RuntimeError(command::kExitFailed);
}

void run_inspect(const JournalOptions& o) {
  command::require_readable_files({o.file});
  journal::Summary s;
  try {
    s = journal::inspect(o.file);
  } catch (const journal::JournalError& e) {
    refuse("inspect", e);
  }
  if (o.json) {
    nlohmann::json kinds = nlohmann::json::object();
    for (const auto& [kind, n] : s.by_kind) {
      kinds[kind] = n;
    }
    nlohmann::json j = {{"file", o.file},
                        {"schema_version", s.schema_version},
                        {"proxy", s.identity.proxy},
                        {"team", s.identity.team},
                        {"team_description", s.identity.description},
                        {"inputs", s.events},
                        {"by_kind", kinds},
                        {"sent_through", s.sent_through},
                        {"last_unsent", s.last_unsent}};
    nlohmann::json links = nlohmann::json::array();
    for (const auto& l : s.links) {
      links.push_back({{"peer", l.peer},
                       {"next_seq", l.next_seq},
                       {"acked", l.acked},
                       {"unacked", l.unacked},
                       {"peer_incarnation", l.incarnation},
                       {"expected", l.expected}});
    }
    j["links"] = links;
    if (s.incarnation) {
      j["incarnation"] = *s.incarnation;
    }
    if (s.first_at_us) {
      j["first_at_s"] = static_cast<double>(*s.first_at_us) / 1e6;
      j["last_at_s"] = static_cast<double>(*s.last_at_us) / 1e6;
    }
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  std::printf("%s: the journal of proxy '%s' (schema version %d)\n", o.file.c_str(),
              s.identity.proxy.c_str(), s.schema_version);
  std::printf("team: %s (%s)\n", s.identity.team.c_str(), s.identity.description.c_str());
  std::printf("inputs: %llu", static_cast<unsigned long long>(s.events));
  if (s.first_at_us) {
    std::printf(", from %.6f s to %.6f s", static_cast<double>(*s.first_at_us) / 1e6,
                static_cast<double>(*s.last_at_us) / 1e6);
  }
  std::printf("\n");
  for (const auto& [kind, n] : s.by_kind) {
    std::printf("  %-12s %llu\n", kind.c_str(), static_cast<unsigned long long>(n));
  }
  std::printf("messages handed to the transport through input %llu%s\n",
              static_cast<unsigned long long>(s.sent_through),
              s.last_unsent ? "; the last input's messages are sent again on restart" : "");
  if (s.incarnation) {
    std::printf("transport: incarnation %llu\n", static_cast<unsigned long long>(*s.incarnation));
  }
  for (const auto& l : s.links) {
    std::printf(
        "  link %s: out next %llu, acknowledged through %llu, %llu unacknowledged; in "
        "from run %llu, next expected %llu\n",
        l.peer.c_str(), static_cast<unsigned long long>(l.next_seq),
        static_cast<unsigned long long>(l.acked), static_cast<unsigned long long>(l.unacked),
        static_cast<unsigned long long>(l.incarnation),
        static_cast<unsigned long long>(l.expected));
  }
}

void run_check(const JournalOptions& o) {
  command::require_readable_files({o.file});
  std::vector<std::string> problems;
  try {
    problems = journal::check(o.file);
  } catch (const journal::JournalError& e) {
    refuse("check", e);
  }
  for (const auto& p : problems) {
    std::fprintf(stderr, "%s: error: %s\n", o.file.c_str(), p.c_str());
  }
  if (!problems.empty()) {
    std::fprintf(stderr, "rapteam journal check: %zu problem%s\n", problems.size(),
                 problems.size() == 1 ? "" : "s");
    throw CLI::RuntimeError(command::kExitFailed);
  }
  std::printf("%s: ok (integrity check and the journal's invariants)\n", o.file.c_str());
}

}  // namespace

void add_journal_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("journal", "Inspect or check a proxy's journal (SQLite)");
  cmd->require_subcommand(1);
  auto inspect_options = std::make_shared<JournalOptions>();
  auto* inspect = cmd->add_subcommand("inspect", "Print whose journal FILE is and what it holds");
  inspect->add_option("FILE", inspect_options->file, "the journal")->required();
  inspect->add_flag("--json", inspect_options->json, "one JSON object instead of text");
  inspect->callback([inspect_options] { run_inspect(*inspect_options); });
  auto check_options = std::make_shared<JournalOptions>();
  auto* check = cmd->add_subcommand(
      "check", "Run SQLite's integrity check and the journal's own invariants on FILE");
  check->add_option("FILE", check_options->file, "the journal")->required();
  check->callback([check_options] { run_check(*check_options); });
}

}  // namespace rapteam::cli
