#include <filesystem>

#include <fmt/format.h>

#include <rapteam/core/sqlite.hpp>
#include <rapteam/journal/journal.hpp>

#include "delivery_tables.hpp"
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
    delivery = std::make_unique<DeliveryTables>(db);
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
  std::unique_ptr<DeliveryTables> delivery;
  std::uint64_t seq = 0;
  bool acting = false;  // between the commit of an input that sends and its sent mark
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
    impl_->acting = true;  // the proxy sends them again on start, then marks them sent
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
  if (impl.delivery->has_incoming()) {
    // The message this input is, taken as delivered in the same transaction: after a crash it is
    // either both applied and a duplicate when it comes again, or neither.
    sqlite::Transaction t(impl.db);
    impl.insert->run();
    impl.delivery->write_incoming();
    t.commit();
  } else {
    impl.insert->run();
  }
  impl.seq = seq;
  impl.acting = !outbox.empty();
}

void SqliteJournal::sent() {
  Impl& impl = *impl_;
  if (impl.delivery->has_outgoing()) {
    // The messages numbered by the transport and the mark in one transaction: after a crash
    // either the transport sends them again, or the proxy does (JournalContents::unsent).
    sqlite::Transaction t(impl.db);
    impl.delivery->write_outgoing();
    impl.mark->bind(1, impl.seq).run();
    t.commit();
  } else {
    impl.mark->bind(1, impl.seq).run();
  }
  impl.acting = false;
}

net::DeliveryState SqliteJournal::open(std::uint64_t incarnation) {
  return impl_->delivery->open(incarnation);
}

void SqliteJournal::sending(const RapId& peer, std::uint64_t seq, const Message& message) {
  impl_->delivery->sending(peer, seq, message);
}

void SqliteJournal::delivering(const RapId& peer, std::uint64_t incarnation, std::uint64_t seq) {
  impl_->delivery->delivering(peer, incarnation, seq);
}

void SqliteJournal::acknowledged(const RapId& peer, std::uint64_t seq) {
  impl_->delivery->acknowledged(peer, seq);
}

void SqliteJournal::flush() {
  Impl& impl = *impl_;
  DeliveryTables& d = *impl.delivery;
  // While an input acts, the messages it sends wait for its sent mark (above); only a delivery
  // the proxy did not commit as an input (it was stopped) is written here.
  const bool outgoing = d.has_outgoing() && !impl.acting;
  if (!d.has_incoming() && !outgoing) {
    return;
  }
  sqlite::Transaction t(impl.db);
  d.write_incoming();
  if (outgoing) {
    d.write_outgoing();
  }
  t.commit();
}

std::optional<std::uint64_t> SqliteJournal::incarnation() const {
  return impl_->delivery->incarnation();
}

std::uint64_t SqliteJournal::events() const {
  return impl_->seq;
}

const std::string& SqliteJournal::file() const {
  return impl_->db.file();
}

}  // namespace rapteam::journal
