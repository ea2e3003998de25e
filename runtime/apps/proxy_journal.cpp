#include "proxy_journal.hpp"

#include <cstdio>

#include <rapteam/command/command.hpp>

#if RAPTEAM_WITH_JOURNAL
#include <rapteam/journal/journal.hpp>
#endif

namespace rapteam::cli {

void add_proxy_journal_options(CLI::App& cmd, ProxyJournalOptions& options) {
#if RAPTEAM_WITH_JOURNAL
  cmd.add_option("--journal", options.file,
                 "FILE: the proxy's journal (SQLite); recovers from it when it holds inputs, "
                 "journals every input (needs exactly one --proxy; docs/journal.md)");
  cmd.add_option("--journal-sync", options.sync,
                 "normal: survives the process being killed; full: also a power failure, an "
                 "fsync per input")
      ->check(CLI::IsMember({"normal", "full"}))
      ->capture_default_str();
#else
  (void)cmd;
  (void)options;
#endif
}

ProxyJournal open_proxy_journal(const ProxyJournalOptions& options, const RapId& proxy,
                                const state::TeamContext& team) {
  if (options.file.empty()) {
    return {};
  }
#if RAPTEAM_WITH_JOURNAL
  try {
    auto j = std::make_unique<journal::SqliteJournal>(
        options.file, journal::identity_of(proxy, team),
        journal::Options{options.sync == "full" ? journal::Sync::Full : journal::Sync::Normal});
    ProxyJournal out;
    out.delivery = j.get();
    out.incarnation = j->incarnation();
    out.events = std::move(j);
    return out;
  } catch (const journal::JournalError& e) {
    std::fprintf(stderr, "rapteam proxy: error: %s\n", e.what());
    throw CLI::RuntimeError(command::kExitFailed);
  }
#else
  (void)proxy;
  (void)team;
  return {};
#endif
}

}  // namespace rapteam::cli
