#include <algorithm>
#include <filesystem>
#include <limits>
#include <system_error>

#include <fmt/format.h>
#include <sqlite3.h>

#include <rapteam/core/sqlite.hpp>

namespace rapteam::sqlite {

namespace {

// The start of a statement's text, on one line: enough to say which statement failed.
std::string excerpt(std::string_view sql) {
  constexpr std::size_t kLength = 60;
  std::string out(sql.substr(0, kLength));
  for (char& c : out) {
    if (c == '\n' || c == '\r' || c == '\t') {
      c = ' ';
    }
  }
  if (sql.size() > kLength) {
    out += "...";
  }
  return out;
}

// A lock held by another connection (the busy timeout passed) is a BusyError, which a caller may
// retry; everything else a plain StoreError.
[[noreturn]] void throw_for(sqlite3* db, std::string message) {
  const int code = db != nullptr ? (sqlite3_extended_errcode(db) & 0xff) : SQLITE_ERROR;
  if (code == SQLITE_BUSY || code == SQLITE_LOCKED) {
    throw BusyError(std::move(message));
  }
  throw StoreError(std::move(message));
}

// "file:" URI of a path, for opening it with URI parameters (immutable=1).
std::string file_uri(const std::string& path) {
  std::string out = "file:";
  for (const char c : std::filesystem::absolute(path).string()) {
    if (c == '?' || c == '#' || c == '%') {
      out += fmt::format("%{:02X}", static_cast<unsigned char>(c));
    } else {
      out += c;
    }
  }
  return out;
}

// Whether a read-only connection can read the file; false when SQLite cannot create the WAL's
// shared-memory file (a folder this process may not write to).
bool readable(sqlite3* db) {
  return sqlite3_exec(db, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) ==
         SQLITE_OK;
}

}  // namespace

Database::Database(std::string file, OpenOptions options)
    : file_(std::move(file)), options_(options) {
  if (!read_only()) {
    open(file_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    return;
  }
  // Reading never creates: a missing file is said to be missing, not made empty.
  std::error_code ec;
  const auto status = std::filesystem::status(file_, ec);
  if (!std::filesystem::exists(status)) {
    throw StoreError(fmt::format("cannot open {}: no such file", file_));
  }
  if (std::filesystem::is_directory(status)) {
    throw StoreError(fmt::format("cannot open {}: is a directory, not a store", file_));
  }
  open(file_, SQLITE_OPEN_READONLY);
  if (readable(db_)) {
    return;
  }
  // In a folder we may not write to, SQLite cannot make the -shm file a WAL store is read
  // through. With no -wal file nobody is writing it (a writer would need to create one there
  // too), so the file as it is on disk is the whole store: read it as immutable.
  if (!std::filesystem::exists(file_ + "-wal", ec)) {
    sqlite3_close_v2(db_);
    db_ = nullptr;
    open(file_uri(file_) + "?immutable=1", SQLITE_OPEN_READONLY | SQLITE_OPEN_URI);
  }
}

void Database::open(const std::string& name, int flags) {
  const int rc = sqlite3_open_v2(name.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw StoreError(fmt::format("cannot open {}: {}", file_, message));
  }
  const auto timeout = std::min<std::chrono::milliseconds::rep>(options_.busy_timeout.count(),
                                                                std::numeric_limits<int>::max());
  if (sqlite3_busy_timeout(db_, static_cast<int>(std::max<decltype(timeout)>(timeout, 0))) !=
      SQLITE_OK) {
    const std::string message = sqlite3_errmsg(db_);
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw StoreError(fmt::format("{}: cannot set the busy timeout: {}", file_, message));
  }
}

// close_v2: should a statement still be alive, the connection closes when it is finalized.
Database::~Database() {
  sqlite3_close_v2(db_);
}

void Database::exec(std::string_view sql) const {
  const std::string text(sql);
  char* error = nullptr;
  if (sqlite3_exec(db_, text.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error != nullptr ? error : sqlite3_errmsg(db_);
    sqlite3_free(error);
    throw_for(db_, fmt::format("{}: \"{}\" failed: {}", file_, excerpt(sql), message));
  }
}

std::int64_t Database::last_insert_rowid() const {
  return sqlite3_last_insert_rowid(db_);
}

std::int64_t Database::changes() const {
  return sqlite3_changes64(db_);
}

void Database::fail(std::string_view what) const {
  throw_for(db_, fmt::format("{}: {}: {}", file_, what, sqlite3_errmsg(db_)));
}

Statement::Statement(const Database& db, std::string_view sql) : db_(&db) {
  if (sqlite3_prepare_v3(db.handle(), sql.data(), static_cast<int>(sql.size()),
                         SQLITE_PREPARE_PERSISTENT, &stmt_, nullptr) != SQLITE_OK) {
    sqlite3_finalize(stmt_);
    stmt_ = nullptr;
    db.fail(fmt::format("cannot prepare \"{}\"", excerpt(sql)));
  }
  if (stmt_ == nullptr) {  // only a comment or white space
    throw StoreError(fmt::format("{}: \"{}\" is no statement", db.file(), excerpt(sql)));
  }
}

// Finalize's return code repeats the last step's failure, which step() has already reported.
Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

Statement& Statement::check(int rc, int i) {
  if (rc != SQLITE_OK) {
    // sqlite3_errstr: a misused statement (not reset) sets no message on the connection.
    throw StoreError(
        fmt::format("{}: cannot bind parameter {}: {}", db_->file(), i, sqlite3_errstr(rc)));
  }
  return *this;
}

Statement& Statement::bind(int i, double v) {
  return check(sqlite3_bind_double(stmt_, i, v), i);
}
Statement& Statement::bind(int i, std::int64_t v) {
  return check(sqlite3_bind_int64(stmt_, i, v), i);
}
Statement& Statement::bind(int i, int v) {
  return check(sqlite3_bind_int(stmt_, i, v), i);
}
Statement& Statement::bind(int i, std::uint64_t v) {
  return bind(i, static_cast<std::int64_t>(v));
}
Statement& Statement::bind(int i, std::string_view v) {
  return check(sqlite3_bind_text64(stmt_, i, v.data(), v.size(), SQLITE_TRANSIENT, SQLITE_UTF8), i);
}
Statement& Statement::bind(int i, std::optional<double> v) {
  return v ? bind(i, *v) : bind_null(i);
}
Statement& Statement::bind_null(int i) {
  return check(sqlite3_bind_null(stmt_, i), i);
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) {
    return true;
  }
  if (rc == SQLITE_DONE) {
    return false;
  }
  const std::string message = sqlite3_errmsg(db_->handle());
  const std::string what =
      fmt::format("{}: \"{}\" failed: {}", db_->file(), excerpt(sqlite3_sql(stmt_)), message);
  if ((rc & 0xff) == SQLITE_BUSY || (rc & 0xff) == SQLITE_LOCKED) {
    reset();
    throw BusyError(what);
  }
  reset();
  throw StoreError(what);
}

void Statement::run() {
  const ResetOnExit guard(*this);
  while (step()) {
  }
}

// Reset's return code repeats the last step's failure, which step() has already reported;
// clear_bindings always succeeds.
void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

double Statement::column_double(int i) const {
  return sqlite3_column_double(stmt_, i);
}
std::int64_t Statement::column_int(int i) const {
  return sqlite3_column_int64(stmt_, i);
}
bool Statement::column_null(int i) const {
  return sqlite3_column_type(stmt_, i) == SQLITE_NULL;
}
std::string Statement::column_text(int i) const {
  const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, i));
  return text != nullptr
             ? std::string(text, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, i)))
             : std::string();
}

Transaction::Transaction(const Database& db) : db_(db) {
  db_.exec("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (!done_) {
    // Cannot throw here; a failed ROLLBACK leaves SQLite to roll back when the connection closes.
    static_cast<void>(sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr));
  }
}

void Transaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

void sleep_for(std::chrono::milliseconds ms) {
  sqlite3_sleep(static_cast<int>(
      std::clamp<std::chrono::milliseconds::rep>(ms.count(), 0, std::numeric_limits<int>::max())));
}

namespace {

struct Found {
  int version = 0;
  std::int64_t tables = 0;
};

Found look(const Database& db) {
  Found f;
  {
    Statement v(db, "PRAGMA user_version");
    const ResetOnExit reset(v);
    f.version = v.step() ? static_cast<int>(v.column_int(0)) : 0;
  }
  Statement t(db, "SELECT count(*) FROM sqlite_master WHERE type='table'");
  const ResetOnExit reset(t);
  f.tables = t.step() ? t.column_int(0) : 0;
  return f;
}

// What the file is, said before anything is written to it.
void refuse_foreign(const Database& db, const Schema& schema, const Found& f) {
  if (f.version > schema.version) {
    throw StoreError(fmt::format("{} has schema version {}, newer than this rapteam's {}",
                                 db.file(), f.version, schema.version));
  }
  if (f.version == 0 && f.tables > 0) {
    throw StoreError(fmt::format("{} is not a {} (it has other tables)", db.file(), schema.kind));
  }
}

}  // namespace

int open_schema(const Database& db, const Schema& schema) {
  const auto patience = db.options().busy_timeout;
  // One read transaction: the version and the tables of the same moment (another process may
  // be creating the schema in between two reads).
  Found f = retry_while_busy(patience, [&] {
    db.exec("BEGIN");
    try {
      const Found now = look(db);
      db.exec("COMMIT");
      return now;
    } catch (...) {
      static_cast<void>(sqlite3_exec(db.handle(), "ROLLBACK", nullptr, nullptr, nullptr));
      throw;
    }
  });
  refuse_foreign(db, schema, f);
  if (db.read_only()) {
    return f.version;
  }
  if (f.version == 0) {
    // Another process may be creating the same new store: take the write lock first, then look
    // again, and create the schema only if it is still empty.
    retry_while_busy(patience, [&] {
      Transaction create(db);
      f = look(db);
      refuse_foreign(db, schema, f);
      if (f.version == 0) {
        db.exec(schema.sql);
        db.exec(fmt::format("PRAGMA user_version={}", schema.version));
        f.version = schema.version;
      }
      create.commit();
    });
  }
  retry_while_busy(patience, [&] { db.exec("PRAGMA journal_mode=WAL"); });
  return f.version;
}

}  // namespace rapteam::sqlite
