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

}  // namespace

Database::Database(std::string file) : file_(std::move(file)) {
  const int rc =
      sqlite3_open_v2(file_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw StoreError(fmt::format("cannot open {}: {}", file_, message));
  }
  if (sqlite3_busy_timeout(db_, 5000) != SQLITE_OK) {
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
    throw StoreError(fmt::format("{}: \"{}\" failed: {}", file_, excerpt(sql), message));
  }
}

std::int64_t Database::last_insert_rowid() const {
  return sqlite3_last_insert_rowid(db_);
}

std::int64_t Database::changes() const {
  return sqlite3_changes64(db_);
}

void Database::fail(std::string_view what) const {
  throw StoreError(fmt::format("{}: {}: {}", file_, what, sqlite3_errmsg(db_)));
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
  reset();
  throw StoreError(
      fmt::format("{}: \"{}\" failed: {}", db_->file(), excerpt(sqlite3_sql(stmt_)), message));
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

}  // namespace rapteam::sqlite
