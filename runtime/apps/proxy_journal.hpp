// `rapteam proxy --journal FILE [--journal-sync normal|full]` (docs/journal.md): the options and
// opening the journal, kept out of proxy_command.cpp. Without SQLite in the build the options are
// not added and no journal is opened.
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include <rapteam/proxy/event_journal.hpp>
#include <rapteam/state/team_context.hpp>

namespace rapteam::cli {

struct ProxyJournalOptions {
  std::string file;  ///< empty: no journal
  std::string sync = "normal";
};

/// Adds --journal and --journal-sync to `cmd`.
void add_proxy_journal_options(CLI::App& cmd, ProxyJournalOptions& options);

/// The journal of `proxy` in `team`, or null without --journal. An unusable journal is printed
/// ("rapteam proxy: error: FILE: ...") and thrown as CLI::RuntimeError(kExitFailed).
std::unique_ptr<proxy::EventJournal> open_proxy_journal(const ProxyJournalOptions& options,
                                                        const RapId& proxy,
                                                        const state::TeamContext& team);

}  // namespace rapteam::cli
