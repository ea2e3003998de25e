// Thin RAII over the sqlite3 C API, shared by every store: a connection, prepared statements made
// once and reset for every use, and a transaction guard. Every return code that can report a
// failure is checked; a failure throws rapteam::StoreError naming the database file, what was
// being done and SQLite's own message (never a bound value). The header does not include
// <sqlite3.h>: callers speak only this interface.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <rapteam/core/store_error.hpp>

struct sqlite3;
struct sqlite3_stmt;

namespace rapteam::sqlite {

/// Another connection holds a lock the statement needs, and waiting the busy timeout did not get
/// it (SQLITE_BUSY or SQLITE_LOCKED). A StoreError like any other; its own type so that a caller
/// may try again later (retry_while_busy).
class BusyError : public StoreError {
 public:
  using StoreError::StoreError;
};

enum class Access {
  ReadWrite,  ///< created if missing
  ReadOnly    ///< never created, never written, no journal or schema change
};

struct OpenOptions {
  Access access = Access::ReadWrite;
  /// How long a statement waits for another connection's lock, SQLite's busy handler backing off
  /// from 1 ms to 100 ms between tries; then it throws BusyError.
  std::chrono::milliseconds busy_timeout{5000};
};

/// One open connection. Neither copyable nor movable: statements and transactions refer to it.
class Database {
 public:
  /// Opens `file` (a path, or ":memory:"). Read-only: a missing file or a directory is a
  /// StoreError (nothing is created); a store in a folder this process may not write to (where
  /// SQLite cannot make its shared-memory file) is read as an immutable file when no other
  /// program has it open for writing (no -wal file beside it). Throws StoreError if it cannot.
  explicit Database(std::string file, OpenOptions options = {});
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Runs one or more statements that need no binding (schema, PRAGMA, BEGIN/COMMIT).
  void exec(std::string_view sql) const;
  /// The rowid of the last row inserted on this connection.
  [[nodiscard]] std::int64_t last_insert_rowid() const;
  /// Rows changed by the last INSERT, UPDATE or DELETE.
  [[nodiscard]] std::int64_t changes() const;
  /// The file this connection opened, as given.
  [[nodiscard]] const std::string& file() const { return file_; }

  /// Throws StoreError "<file>: <what>: <SQLite's message for this connection>".
  [[noreturn]] void fail(std::string_view what) const;

  [[nodiscard]] sqlite3* handle() const { return db_; }
  [[nodiscard]] bool read_only() const { return options_.access == Access::ReadOnly; }
  [[nodiscard]] const OpenOptions& options() const { return options_; }

 private:
  void open(const std::string& name, int flags);
  std::string file_;
  OpenOptions options_;
  sqlite3* db_ = nullptr;
};

/// A prepared statement of one database. Bindings are numbered from 1 (?1, ?2 ...), columns from
/// 0. reset() (or run(), or a ResetOnExit) makes it ready for the next use and clears every
/// binding to NULL. Must not outlive its Database.
class Statement {
 public:
  /// Prepares `sql` (one statement). Throws StoreError naming the file and the start of the SQL.
  Statement(const Database& db, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, double v);
  Statement& bind(int i, std::int64_t v);
  Statement& bind(int i, int v);
  /// Stored as a signed 64-bit integer (values above INT64_MAX wrap, as SQLite has no unsigned).
  Statement& bind(int i, std::uint64_t v);
  Statement& bind(int i, std::string_view v);
  Statement& bind(int i, const std::string& v) { return bind(i, std::string_view(v)); }
  Statement& bind(int i, const char* v) { return bind(i, std::string_view(v)); }
  /// NULL when empty.
  Statement& bind(int i, std::optional<double> v);
  Statement& bind_null(int i);

  /// Steps once: true while a row is available, false when done. Throws StoreError on a failure
  /// (the statement is then reset, its bindings kept).
  bool step();
  /// Steps to the end (a statement whose rows, if any, are not wanted), then resets it, also when
  /// a step throws.
  void run();
  /// Ready for the next use; every binding back to NULL.
  void reset();

  [[nodiscard]] double column_double(int i) const;
  [[nodiscard]] std::int64_t column_int(int i) const;
  [[nodiscard]] bool column_null(int i) const;
  [[nodiscard]] std::string column_text(int i) const;

 private:
  Statement& check(int rc, int i);
  const Database* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// Resets a statement when a read loop is left, normally or by an exception.
class ResetOnExit {
 public:
  explicit ResetOnExit(Statement& s) : s_(s) {}
  ~ResetOnExit() { s_.reset(); }
  ResetOnExit(const ResetOnExit&) = delete;
  ResetOnExit& operator=(const ResetOnExit&) = delete;

 private:
  Statement& s_;
};

/// BEGIN IMMEDIATE ... COMMIT; rolled back if the scope is left without commit() (normally or by
/// an exception). A failed ROLLBACK in the destructor cannot throw: SQLite then rolls the
/// transaction back when the connection closes.
class Transaction {
 public:
  explicit Transaction(const Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  /// Commits; throws StoreError if it cannot (the destructor then rolls back).
  void commit();

 private:
  const Database& db_;
  bool done_ = false;
};

/// A store's schema, as the code that owns it creates it.
struct Schema {
  std::string_view kind;  ///< "rapteam rescue store": what a foreign file is said not to be
  int version = 1;        ///< PRAGMA user_version of what `sql` creates
  std::string_view sql;   ///< every table and index of an empty file
};

/// Checks that an opened file is a store of `schema` (or empty), before anything is written, and
/// returns its version; 0 for an empty file, which a read-only connection leaves empty. A
/// read-write connection then creates the schema in one BEGIN IMMEDIATE transaction that reads
/// user_version and the tables again inside it (another process may have created it meanwhile:
/// that is then used, not refused), and switches the file to WAL. Throws StoreError for a file
/// with other tables and no version (another program's database) or a newer version.
int open_schema(const Database& db, const Schema& schema);

/// Sleeps (sqlite3_sleep): the one wait of the stores.
void sleep_for(std::chrono::milliseconds ms);

/// Calls `attempt` until it returns or throws anything but BusyError. After a BusyError it sleeps
/// (10 ms, doubling up to 1 s) and tries again, while the sleeps add up to less than `patience`;
/// then it throws the last BusyError. The wait is counted in sleeps, not read from a clock.
template <class F>
auto retry_while_busy(std::chrono::milliseconds patience, F&& attempt) -> decltype(attempt()) {
  std::chrono::milliseconds slept{0};
  std::chrono::milliseconds pause{10};
  for (;;) {
    try {
      return attempt();
    } catch (const BusyError&) {
      if (slept >= patience) {
        throw;
      }
    }
    const auto now = std::min(pause, patience - slept);
    sleep_for(now);
    slept += now;
    pause = std::min(pause * 2, std::chrono::milliseconds(1000));
  }
}

}  // namespace rapteam::sqlite
