// A proxy's journal in SQLite (issue 14; docs/journal.md): every input the proxy handled, in
// order, each committed in one transaction with the messages it sends before the proxy acts on
// it, so that a proxy killed at any moment and started again on the same file comes back in the
// state it had, acts on nothing twice and loses nothing it acknowledged. One file per proxy, WAL,
// prepared statements, a versioned schema with migrations. A file that is not a usable journal of
// this proxy of this team (corrupt, a newer schema, another program's database, another team's or
// another proxy's journal) is refused with a JournalError naming the file, and never written.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rapteam/core/store_error.hpp>
#include <rapteam/net/delivery_store.hpp>
#include <rapteam/proxy/event_journal.hpp>
#include <rapteam/state/team_context.hpp>

namespace rapteam::journal {

/// The schema this build writes (PRAGMA user_version); older journals are migrated on open.
inline constexpr int kSchemaVersion = 3;

/// A journal that cannot be used: "FILE: why". A StoreError, so stores' callers catch both alike.
class JournalError : public StoreError {
 public:
  using StoreError::StoreError;
};

/// What a journal belongs to, checked on every open.
struct Identity {
  RapId proxy;       ///< the proxy it records
  std::string team;  ///< team_fingerprint() of the team it ran in
  /// A person's description of the team ("teams: Fire; 12 RAPs; 3 plans"), for inspect.
  std::string description;
};

/// A fingerprint of a team: its roster (teams, RAP ids and their teams) and its plans' names. A
/// journal written in one team is refused by a proxy of another: its inputs name other plans.
std::string team_fingerprint(const state::TeamContext& team);
/// The identity of `proxy` in `team`.
Identity identity_of(const RapId& proxy, const state::TeamContext& team);

/// SQLite's PRAGMA synchronous for the journal (docs/journal.md, "Durability"). Normal survives
/// the process being killed at any instant (the kill -9 the issue is about) but may lose the last
/// commits on a power failure; Full also survives a power failure, at an fsync per commit.
enum class Sync { Normal, Full };

struct Options {
  Sync sync = Sync::Normal;
};

/// One proxy's journal, open for writing. Not copyable; one per proxy, used on its executor.
/// It is also where the proxy's ReliableTransport keeps its delivery state
/// (ReliableTransport::keep_delivery_state): a message delivered is recorded in the transaction of
/// the input it makes, and the messages an input sends, numbered, in the transaction of its sent
/// mark, before any of them is transmitted.
class SqliteJournal final : public proxy::EventJournal, public net::DeliveryStore {
 public:
  /// Opens `file` (created when missing) for `identity`. Throws JournalError, before writing
  /// anything, for a file that is not a usable journal of `identity`.
  SqliteJournal(std::string file, Identity identity, Options options = {});
  ~SqliteJournal() override;
  SqliteJournal(const SqliteJournal&) = delete;
  SqliteJournal& operator=(const SqliteJournal&) = delete;

  proxy::JournalContents load() override;
  void commit(const proxy::Event& event, const std::vector<Message>& outbox) override;
  void sent() override;

  net::DeliveryState open(std::uint64_t incarnation) override;
  void sending(const RapId& peer, std::uint64_t seq, const Message& message) override;
  void delivering(const RapId& peer, std::uint64_t incarnation, std::uint64_t seq) override;
  void acknowledged(const RapId& peer, std::uint64_t seq) override;
  void flush() override;

  /// The incarnation its transport last ran as (none before the first open()): a process started
  /// again on the journal runs as it, so that its peers' numbering goes on (docs/journal.md).
  std::optional<std::uint64_t> incarnation() const;

  /// Inputs committed so far.
  std::uint64_t events() const;
  const std::string& file() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What `rapteam journal inspect` prints: the identity, the schema version, the inputs by kind,
/// the time span, the outbox state.
struct Summary {
  int schema_version = 0;
  Identity identity;
  std::uint64_t events = 0;
  std::vector<std::pair<std::string, std::uint64_t>> by_kind;  ///< kind name, count; by name
  std::optional<std::int64_t> first_at_us, last_at_us;
  std::uint64_t sent_through = 0;  ///< inputs whose messages were handed to the transport
  bool last_unsent = false;        ///< the last input's messages may not have been sent
  /// The transport's delivery state per peer (schema 3).
  struct Link {
    RapId peer;
    std::uint64_t next_seq = 1, acked = 0, unacked = 0;  ///< out
    std::uint64_t incarnation = 0, expected = 1;         ///< in
  };
  std::optional<std::uint64_t> incarnation;
  std::vector<Link> links;
};

/// Reads a journal without writing it (read-only). Throws JournalError for an unusable file.
Summary inspect(const std::string& file);

/// `rapteam journal check`: SQLite's integrity check and the journal's own invariants (inputs
/// numbered 1, 2, ... without gaps; times that never go back; every input decodes; the sent mark
/// within the inputs). Each problem as one line; empty when the journal is sound. Throws
/// JournalError when the file is not a journal at all.
std::vector<std::string> check(const std::string& file);

}  // namespace rapteam::journal
