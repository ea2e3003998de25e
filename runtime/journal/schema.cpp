#include "schema.hpp"

#include <fmt/format.h>

#include <rapteam/journal/journal.hpp>

namespace rapteam::journal {

namespace {

// Version 3. `events` holds every input in the order handled; `outbox` the messages it sent (null
// when none); `delivery` how far the messages are known to have reached the transport; `links`
// and `outgoing` the reliable transport's delivery state per peer (net::DeliveryStore): the next
// number out, the last acknowledged, the messages not acknowledged, the peer's run delivered from
// and the next number expected of it.
constexpr const char* kSql = R"(
CREATE TABLE journal (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE events (
  seq INTEGER PRIMARY KEY,
  at_us INTEGER NOT NULL,
  kind TEXT NOT NULL,
  payload TEXT NOT NULL,
  outbox TEXT
);
CREATE TABLE delivery (id INTEGER PRIMARY KEY CHECK (id = 1), sent_seq INTEGER NOT NULL);
INSERT INTO delivery (id, sent_seq) VALUES (1, 0);
CREATE TABLE links (
  peer TEXT PRIMARY KEY,
  next_seq INTEGER NOT NULL DEFAULT 1,
  acked INTEGER NOT NULL DEFAULT 0,
  incarnation INTEGER NOT NULL DEFAULT 0,
  expected INTEGER NOT NULL DEFAULT 1
);
CREATE TABLE outgoing (
  peer TEXT NOT NULL,
  seq INTEGER NOT NULL,
  message TEXT NOT NULL,
  PRIMARY KEY (peer, seq)
) WITHOUT ROWID;
)";

// Each step takes a journal from version i + 1 to i + 2. Version 1 journaled the inputs alone: a
// proxy that stopped between a commit and its sends could not send them again.
constexpr const char* kMigrations[] = {
    R"(
ALTER TABLE events ADD COLUMN outbox TEXT;
CREATE TABLE delivery (id INTEGER PRIMARY KEY CHECK (id = 1), sent_seq INTEGER NOT NULL);
INSERT INTO delivery (id, sent_seq) SELECT 1, COALESCE(MAX(seq), 0) FROM events;
)",
    // Version 2 kept no transport state: a journal of it starts with none (its process ran as
    // another incarnation, which its peers take for a restart).
    R"(
CREATE TABLE links (
  peer TEXT PRIMARY KEY,
  next_seq INTEGER NOT NULL DEFAULT 1,
  acked INTEGER NOT NULL DEFAULT 0,
  incarnation INTEGER NOT NULL DEFAULT 0,
  expected INTEGER NOT NULL DEFAULT 1
);
CREATE TABLE outgoing (
  peer TEXT NOT NULL,
  seq INTEGER NOT NULL,
  message TEXT NOT NULL,
  PRIMARY KEY (peer, seq)
) WITHOUT ROWID;
)",
};
static_assert(std::size(kMigrations) == kSchemaVersion - 1, "one migration per version step");

}  // namespace

const sqlite::Schema& schema() {
  static const sqlite::Schema s{kFormat, kSchemaVersion, kSql};
  return s;
}

int look_at(const sqlite::Database& db) {
  int version = 0;
  std::int64_t tables = 0;
  bool has_journal = false;
  try {
    sqlite::Statement v(db, "PRAGMA user_version");
    if (v.step()) {
      version = static_cast<int>(v.column_int(0));
    }
    v.reset();
    sqlite::Statement t(db, "SELECT name FROM sqlite_schema WHERE type = 'table'");
    while (t.step()) {
      ++tables;
      has_journal = has_journal || t.column_text(0) == "journal";
    }
  } catch (const StoreError& e) {
    // "file is not a database" and the like: a corrupt or foreign file.
    throw JournalError(fmt::format("{}: not a usable journal: {}", db.file(), e.what()));
  }
  if (version == 0 && tables == 0) {
    return 0;
  }
  if (!has_journal || meta(db, "format") != kFormat) {
    throw JournalError(
        fmt::format("{}: not a rapteam proxy journal (another program's database)", db.file()));
  }
  if (version > kSchemaVersion) {
    throw JournalError(fmt::format(
        "{}: journal schema version {} is newer than this rapteam's {}; use a newer rapteam",
        db.file(), version, kSchemaVersion));
  }
  if (version < 1) {
    throw JournalError(fmt::format("{}: a journal without a schema version", db.file()));
  }
  return version;
}

void migrate(const sqlite::Database& db, int version) {
  if (version >= kSchemaVersion) {
    return;
  }
  sqlite::Transaction t(db);
  for (int v = version; v < kSchemaVersion; ++v) {
    db.exec(kMigrations[v - 1]);
  }
  db.exec(fmt::format("PRAGMA user_version={}", kSchemaVersion));
  t.commit();
}

std::string meta(const sqlite::Database& db, const std::string& key) {
  sqlite::Statement s(db, "SELECT value FROM journal WHERE key = ?1");
  s.bind(1, key);
  std::string out;
  if (s.step()) {
    out = s.column_text(0);
  }
  s.reset();
  return out;
}

}  // namespace rapteam::journal
