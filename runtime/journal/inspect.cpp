// `rapteam journal inspect` and `check`: reading a journal without writing it.
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <rapteam/core/sqlite.hpp>
#include <rapteam/journal/journal.hpp>

#include "event_codec.hpp"
#include "schema.hpp"

namespace rapteam::journal {

namespace {

std::unique_ptr<sqlite::Database> open_read_only(const std::string& file) {
  try {
    return std::make_unique<sqlite::Database>(file, sqlite::OpenOptions{sqlite::Access::ReadOnly});
  } catch (const StoreError& e) {
    throw JournalError(fmt::format("{}: cannot open the journal: {}", file, e.what()));
  }
}

std::int64_t sent_seq(const sqlite::Database& db, int version) {
  if (version < 2) {
    return 0;  // version 1 kept no delivery mark
  }
  sqlite::Statement s(db, "SELECT sent_seq FROM delivery WHERE id = 1");
  std::int64_t out = 0;
  if (s.step()) {
    out = s.column_int(0);
  }
  s.reset();
  return out;
}

// The transport's delivery state: per peer, the unacknowledged messages numbered acked + 1 ..
// next_seq - 1 at most, without a gap and ending at next_seq - 1; each decodes to one message.
void check_delivery(const sqlite::Database& db, std::vector<std::string>& problems) {
  try {
    std::map<std::string, std::pair<std::int64_t, std::int64_t>> links;  // next_seq, acked
    sqlite::Statement l(db, "SELECT peer, next_seq, acked FROM links");
    while (l.step()) {
      links[l.column_text(0)] = {l.column_int(1), l.column_int(2)};
    }
    l.reset();
    std::map<std::string, std::vector<std::int64_t>> seqs;
    sqlite::Statement o(db, "SELECT peer, seq, message FROM outgoing ORDER BY peer, seq");
    while (o.step()) {
      const std::string peer = o.column_text(0);
      seqs[peer].push_back(o.column_int(1));
      try {
        if (decode_messages(o.column_text(2)).size() != 1) {
          problems.push_back(
              fmt::format("outgoing {} to {}: not one message", o.column_int(1), peer));
        }
      } catch (const std::exception& e) {
        problems.push_back(fmt::format("outgoing {} to {}: {}", o.column_int(1), peer, e.what()));
      }
    }
    o.reset();
    for (const auto& [peer, s] : seqs) {
      auto it = links.find(peer);
      if (it == links.end()) {
        problems.push_back(fmt::format("outgoing messages to {}, which has no link", peer));
        continue;
      }
      const auto [next, acked] = it->second;
      const bool contiguous = s.back() - s.front() + 1 == static_cast<std::int64_t>(s.size());
      if (!contiguous || s.back() != next - 1 || s.front() <= acked) {
        problems.push_back(fmt::format(
            "the unacknowledged messages to {} ({} .. {}, {} of them) are not the numbers "
            "after {} (acknowledged) up to {} without a gap",
            peer, s.front(), s.back(), s.size(), acked, next - 1));
      }
    }
  } catch (const StoreError& e) {
    problems.push_back(fmt::format("reading the delivery state: {}", e.what()));
  }
}

}  // namespace

Summary inspect(const std::string& file) {
  auto db = open_read_only(file);
  Summary out;
  out.schema_version = look_at(*db);
  if (out.schema_version == 0) {
    throw JournalError(fmt::format("{}: an empty file, not a journal", file));
  }
  out.identity = Identity{meta(*db, "proxy"), meta(*db, "team"), meta(*db, "team_description")};
  try {
    std::map<std::string, std::uint64_t> kinds;
    sqlite::Statement rows(*db,
                           "SELECT kind, COUNT(*), MIN(at_us), MAX(at_us) FROM events "
                           "GROUP BY kind ORDER BY kind");
    while (rows.step()) {
      const auto n = static_cast<std::uint64_t>(rows.column_int(1));
      out.by_kind.emplace_back(rows.column_text(0), n);
      out.events += n;
      const std::int64_t first = rows.column_int(2);
      const std::int64_t last = rows.column_int(3);
      out.first_at_us = out.first_at_us ? std::min(*out.first_at_us, first) : first;
      out.last_at_us = out.last_at_us ? std::max(*out.last_at_us, last) : last;
    }
    rows.reset();
    const std::int64_t sent = sent_seq(*db, out.schema_version);
    out.sent_through = static_cast<std::uint64_t>(sent);
    if (out.schema_version >= 2) {
      sqlite::Statement last(*db,
                             "SELECT seq, outbox IS NOT NULL FROM events "
                             "ORDER BY seq DESC LIMIT 1");
      if (last.step()) {
        out.last_unsent = last.column_int(1) != 0 && last.column_int(0) > sent;
      }
      last.reset();
    }
    if (out.schema_version >= 3) {
      if (const std::string inc = meta(*db, "incarnation"); !inc.empty()) {
        out.incarnation = std::stoull(inc);
      }
      sqlite::Statement links(*db,
                              "SELECT peer, next_seq, acked, incarnation, expected, "
                              "(SELECT COUNT(*) FROM outgoing o WHERE o.peer = l.peer) "
                              "FROM links l ORDER BY peer");
      while (links.step()) {
        out.links.push_back(Summary::Link{links.column_text(0),
                                          static_cast<std::uint64_t>(links.column_int(1)),
                                          static_cast<std::uint64_t>(links.column_int(2)),
                                          static_cast<std::uint64_t>(links.column_int(5)),
                                          static_cast<std::uint64_t>(links.column_int(3)),
                                          static_cast<std::uint64_t>(links.column_int(4))});
      }
      links.reset();
    }
  } catch (const JournalError&) {
    throw;
  } catch (const StoreError& e) {
    throw JournalError(fmt::format("{}: not a usable journal: {}", file, e.what()));
  }
  return out;
}

std::vector<std::string> check(const std::string& file) {
  auto db = open_read_only(file);
  std::vector<std::string> problems;
  int version = 0;
  try {
    sqlite::Statement integrity(*db, "PRAGMA integrity_check");
    while (integrity.step()) {
      const std::string line = integrity.column_text(0);
      if (line != "ok") {
        problems.push_back("integrity_check: " + line);
      }
    }
    integrity.reset();
  } catch (const StoreError& e) {
    throw JournalError(fmt::format("{}: not a usable journal: {}", file, e.what()));
  }
  version = look_at(*db);
  if (version == 0) {
    throw JournalError(fmt::format("{}: an empty file, not a journal", file));
  }
  for (const char* key : {"proxy", "team"}) {
    if (meta(*db, key).empty()) {
      problems.push_back(fmt::format("the journal names no {}", key));
    }
  }
  try {
    sqlite::Statement rows(*db, version >= 2
                                    ? "SELECT seq, at_us, kind, payload, outbox FROM events "
                                      "ORDER BY seq"
                                    : "SELECT seq, at_us, kind, payload, NULL FROM events "
                                      "ORDER BY seq");
    std::int64_t expected = 1;
    std::int64_t last_at = std::numeric_limits<std::int64_t>::min();
    while (rows.step()) {
      const std::int64_t seq = rows.column_int(0);
      const std::int64_t at = rows.column_int(1);
      if (seq != expected) {
        problems.push_back(
            fmt::format("input {} follows input {}: inputs are numbered without "
                        "gaps",
                        seq, expected - 1));
      }
      expected = seq + 1;
      if (at < last_at) {
        problems.push_back(
            fmt::format("input {} at {} us is earlier than the input before it "
                        "({} us)",
                        seq, at, last_at));
      }
      last_at = at;
      try {
        static_cast<void>(decode_event(rows.column_text(2), at, rows.column_text(3)));
        if (!rows.column_null(4)) {
          static_cast<void>(decode_messages(rows.column_text(4)));
        }
      } catch (const std::exception& e) {
        problems.push_back(fmt::format("input {}: {}", seq, e.what()));
      }
    }
    rows.reset();
    const std::int64_t sent = sent_seq(*db, version);
    if (sent < 0 || sent > expected - 1) {
      problems.push_back(
          fmt::format("the sent mark ({}) is past the last input ({})", sent, expected - 1));
    }
  } catch (const StoreError& e) {
    problems.push_back(fmt::format("reading the inputs: {}", e.what()));
  }
  if (version >= 3) {
    check_delivery(*db, problems);
  }
  return problems;
}

}  // namespace rapteam::journal
