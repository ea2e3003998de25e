// `rapteam proxy --journal FILE [--journal-sync normal|full]` (docs/journal.md): the options and
// opening the journal, kept out of proxy_command.cpp. Without SQLite in the build the options are
// not added and no journal is opened.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include <rapteam/net/delivery_store.hpp>
#include <rapteam/proxy/event_journal.hpp>
#include <rapteam/state/team_context.hpp>

namespace rapteam::cli {

struct ProxyJournalOptions {
  std::string file;  ///< empty: no journal
  std::string sync = "normal";
};

/// Adds --journal and --journal-sync to `cmd`.
void add_proxy_journal_options(CLI::App& cmd, ProxyJournalOptions& options);

/// An open journal: the proxy's inputs, and (the same object) its transport's delivery state.
struct ProxyJournal {
  std::unique_ptr<proxy::EventJournal> events;  ///< null without --journal
  net::DeliveryStore* delivery = nullptr;       ///< for ReliableTransport::keep_delivery_state
  /// The incarnation the proxy's transport ran as before: the process runs as it again, so that
  /// its teammates' transports go on with its numbering (docs/journal.md).
  std::optional<std::uint64_t> incarnation;
};

/// The journal of `proxy` in `team`, empty without --journal. An unusable journal is printed
/// ("rapteam proxy: error: FILE: ...") and thrown as CLI::RuntimeError(kExitFailed).
ProxyJournal open_proxy_journal(const ProxyJournalOptions& options, const RapId& proxy,
                                const state::TeamContext& team);

}  // namespace rapteam::cli
