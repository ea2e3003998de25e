#include <filesystem>

#include <fmt/format.h>

#include <rapteam/core/sqlite.hpp>
#include <rapteam/journal/journal.hpp>

#include "event_codec.hpp"
#include "schema.hpp"

namespace rapteam::journal {

namespace {

// FNV-1a, 64 bits: stable across builds and platforms, unlike std::hash.
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(std::string_view s) {
    for (unsigned char c : s) {
      h = (h ^ c) * 1099511628211ull;
    }
    h = (h ^ 0xffu) * 1099511628211ull;  // a separator, so "ab","c" differs from "a","bc"
  }
};

}  // namespace

std::string team_fingerprint(const state::TeamContext& team) {
  Fnv f;
  for (const auto& t : team.roster().teams()) {
    f.add("team");
    f.add(t.name);
  }
  for (const auto& rap : team.roster().raps()) {
    f.add("rap");
    f.add(rap.id);
  }
  for (const auto& plan : team.plans().templates()) {
    f.add("plan");
    f.add(plan.name);
  }
  return fmt::format("{:016x}", f.h);
}

Identity identity_of(const RapId& proxy, const state::TeamContext& team) {
  std::string teams;
  for (const auto& t : team.roster().teams()) {
    teams += (teams.empty() ? "" : ", ") + t.name;
  }
  return Identity{proxy, team_fingerprint(team),
                  fmt::format("teams: {}; {} RAPs; {} plans", teams.empty() ? "-" : teams,
                              team.roster().raps().size(), team.plans().templates().size())};
}

struct SqliteJournal::Impl {
  Impl(std::string file, const Identity& identity, Options options)
      : db(checked_open(std::move(file))) {
    const int version = look_at(db);
    if (version > 0) {
      // Whose journal it is, before anything is written (a migration included).
      const std::string proxy = meta(db, "proxy");
      const std::string team = meta(db, "team");
      if (proxy != identity.proxy) {
        throw JournalError(fmt::format("{}: the journal of proxy '{}', not of '{}'", db.file(),
                                       proxy, identity.proxy));
      }
      if (team != identity.team) {
        throw JournalError(fmt::format(
            "{}: the journal of '{}' in another team ({}; this team is {}: {})", db.file(), proxy,
            meta(db, "team_description"), identity.team, identity.description));
      }
      migrate(db, version);
    }
    sqlite::open_schema(db, schema());
    db.exec(options.sync == Sync::Full ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL");
    if (version == 0) {
      sqlite::Transaction t(db);
      sqlite::Statement put(db, "INSERT INTO journal (key, value) VALUES (?1, ?2)");
      put.bind(1, "format").bind(2, kFormat).run();
      put.bind(1, "proxy").bind(2, identity.proxy).run();
      put.bind(1, "team").bind(2, identity.team).run();
      put.bind(1, "team_description").bind(2, identity.description).run();
      t.commit();
    }
    insert = std::make_unique<sqlite::Statement>(
        db, "INSERT INTO events (seq, at_us, kind, payload, outbox) VALUES (?1, ?2, ?3, ?4, ?5)");
    mark =
        std::make_unique<sqlite::Statement>(db, "UPDATE delivery SET sent_seq = ?1 WHERE id = 1");
    sqlite::Statement last(db, "SELECT COALESCE(MAX(seq), 0) FROM events");
    last.step();
    seq = static_cast<std::uint64_t>(last.column_int(0));
    last.reset();
  }

  // SQLite opens a directory or an unreadable path lazily; say so now, with the file's name.
  static std::string checked_open(std::string file) {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) {
      throw JournalError(fmt::format("{}: a directory, not a journal", file));
    }
    return file;
  }

  sqlite::Database db;
  std::unique_ptr<sqlite::Statement> insert;
  std::unique_ptr<sqlite::Statement> mark;
  std::uint64_t seq = 0;
};

SqliteJournal::SqliteJournal(std::string file, Identity identity, Options options) {
  try {
    impl_ = std::make_unique<Impl>(file, identity, options);
  } catch (const JournalError&) {
    throw;
  } catch (const StoreError& e) {
    throw JournalError(fmt::format("{}: cannot open the journal: {}", file, e.what()));
  }
}

SqliteJournal::~SqliteJournal() = default;

proxy::JournalContents SqliteJournal::load() {
  proxy::JournalContents out;
  const sqlite::Database& db = impl_->db;
  sqlite::Statement sent(db, "SELECT sent_seq FROM delivery WHERE id = 1");
  std::int64_t sent_seq = 0;
  if (sent.step()) {
    sent_seq = sent.column_int(0);
  }
  sent.reset();
  sqlite::Statement rows(db, "SELECT seq, at_us, kind, payload, outbox FROM events ORDER BY seq");
  sqlite::ResetOnExit reset(rows);
  std::int64_t last = 0;
  std::optional<std::string> last_outbox;
  while (rows.step()) {
    last = rows.column_int(0);
    try {
      out.events.push_back(
          decode_event(rows.column_text(2), rows.column_int(1), rows.column_text(3)));
    } catch (const std::exception& e) {
      throw JournalError(fmt::format("{}: input {}: {}", db.file(), last, e.what()));
    }
    last_outbox.reset();
    if (!rows.column_null(4)) {
      last_outbox = rows.column_text(4);
    }
  }
  if (last_outbox && last > sent_seq) {
    out.unsent = decode_messages(*last_outbox);
  }
  return out;
}

void SqliteJournal::commit(const proxy::Event& event, const std::vector<Message>& outbox) {
  Impl& impl = *impl_;
  const std::uint64_t seq = impl.seq + 1;
  // One statement in autocommit mode: one transaction, durable (as Options::sync says) when
  // run() returns.
  impl.insert->bind(1, seq)
      .bind(2, static_cast<std::int64_t>(event.at.time_since_epoch().count()))
      .bind(3, to_string(event.kind))
      .bind(4, encode_payload(event));
  if (!outbox.empty()) {
    impl.insert->bind(5, encode_messages(outbox));
  }
  impl.insert->run();
  impl.seq = seq;
}

void SqliteJournal::sent() {
  impl_->mark->bind(1, impl_->seq).run();
}

std::uint64_t SqliteJournal::events() const {
  return impl_->seq;
}

const std::string& SqliteJournal::file() const {
  return impl_->db.file();
}

}  // namespace rapteam::journal
