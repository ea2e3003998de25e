#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/core/sqlite.hpp>

namespace rapteam::sqlite {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

// A database file of its own for each test, removed afterwards (with its WAL files).
class Sqlite : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (std::string("rapteam-sqlite-") + info->name() + ".db");
    Remove();
  }
  void TearDown() override { Remove(); }
  void Remove() {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
      std::filesystem::remove(path_.string() + suffix);
    }
  }
  [[nodiscard]] std::string file() const { return path_.string(); }

  static std::int64_t Count(const Database& db) {
    Statement count(db, "SELECT count(*) FROM t");
    const ResetOnExit reset(count);
    return count.step() ? count.column_int(0) : -1;
  }

  std::filesystem::path path_;
};

TEST_F(Sqlite, AFileThatCannotBeOpenedIsAStoreErrorNamingIt) {
  const std::string missing = (path_.parent_path() / "rapteam-no-such-dir" / "x.db").string();
  try {
    Database db(missing);
    FAIL() << "opened a file in a missing folder";
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("cannot open"), HasSubstr(missing)));
  }
}

TEST_F(Sqlite, AStatementThatFailsToPrepareNamesTheFile) {
  const Database db(file());
  try {
    Statement s(db, "SELECT x FROM no_such_table");
    FAIL() << "prepared a statement on a missing table";
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(),
                AllOf(HasSubstr(file()), HasSubstr("cannot prepare"), HasSubstr("no_such_table")));
  }
}

TEST_F(Sqlite, AFailingExecNamesTheFileAndTheStatement) {
  const Database db(file());
  try {
    db.exec("CREATE TABLE t (");
    FAIL() << "ran a broken statement";
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(file()), HasSubstr("CREATE TABLE t ("),
                                HasSubstr("incomplete input")));
  }
}

TEST_F(Sqlite, ABindOutOfRangeIsAStoreErrorNamingTheFile) {
  const Database db(file());
  db.exec("CREATE TABLE t (a INTEGER)");
  Statement insert(db, "INSERT INTO t (a) VALUES (?1)");
  try {
    insert.bind(2, std::int64_t{7});
    FAIL() << "bound a parameter the statement does not have";
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(),
                AllOf(HasSubstr(file()), HasSubstr("bind parameter 2"), HasSubstr("out of range")));
  }
  EXPECT_THROW(insert.bind(0, 1.5), StoreError);
  EXPECT_THROW(insert.bind_null(3), StoreError);
  EXPECT_THROW(insert.bind(5, std::string_view("text")), StoreError);
}

TEST_F(Sqlite, AFailedStepNamesTheFileButNotTheValuesAndLeavesTheStatementReusable) {
  const Database db(file());
  db.exec("CREATE TABLE t (a TEXT PRIMARY KEY)");
  Statement insert(db, "INSERT INTO t (a) VALUES (?1)");
  insert.bind(1, "a-secret-value").run();
  try {
    insert.bind(1, "a-secret-value").run();
    FAIL() << "inserted a duplicate key";
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(file()), HasSubstr("UNIQUE constraint failed"),
                                Not(HasSubstr("a-secret-value"))));
  }
  insert.bind(1, "another").run();  // reset after the failure: binds and runs again
  EXPECT_EQ(Count(db), 2);
}

TEST_F(Sqlite, ResetClearsEveryBindingToNull) {
  const Database db(file());
  db.exec("CREATE TABLE t (a REAL, b TEXT)");
  Statement insert(db, "INSERT INTO t (a, b) VALUES (?1, ?2)");
  insert.bind(1, 2.5).bind(2, "x").run();
  insert.bind(1, std::optional<double>()).run();  // ?2 left unbound: NULL, not "x"
  Statement select(db, "SELECT a, b FROM t ORDER BY rowid");
  const ResetOnExit reset(select);
  ASSERT_TRUE(select.step());
  EXPECT_DOUBLE_EQ(select.column_double(0), 2.5);
  EXPECT_EQ(select.column_text(1), "x");
  ASSERT_TRUE(select.step());
  EXPECT_TRUE(select.column_null(0));
  EXPECT_TRUE(select.column_null(1));
  EXPECT_EQ(select.column_text(1), "");
  EXPECT_FALSE(select.step());
}

TEST_F(Sqlite, ACommittedTransactionKeepsItsRows) {
  {
    const Database db(file());
    db.exec("CREATE TABLE t (a INTEGER)");
    Statement insert(db, "INSERT INTO t (a) VALUES (?1)");
    Transaction tx(db);
    insert.bind(1, 1).run();
    insert.bind(1, std::uint64_t{2}).run();
    tx.commit();
    EXPECT_EQ(db.last_insert_rowid(), 2);
    EXPECT_EQ(db.changes(), 1);
  }
  const Database again(file());
  EXPECT_EQ(Count(again), 2);
}

TEST_F(Sqlite, ATransactionNotCommittedIsRolledBack) {
  const Database db(file());
  db.exec("CREATE TABLE t (a INTEGER)");
  Statement insert(db, "INSERT INTO t (a) VALUES (?1)");
  {
    const Transaction tx(db);
    insert.bind(1, 1).run();
  }
  EXPECT_EQ(Count(db), 0);
  try {
    Transaction tx(db);
    insert.bind(1, 2).run();
    throw std::runtime_error("left by an exception");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(Count(db), 0);
  // And the connection takes a new transaction afterwards.
  Transaction tx(db);
  insert.bind(1, 3).run();
  tx.commit();
  EXPECT_EQ(Count(db), 1);
}

TEST_F(Sqlite, ACommitThatFailsIsAStoreErrorNamingTheFile) {
  const Database db(file());
  db.exec("PRAGMA foreign_keys = ON");
  db.exec("CREATE TABLE p (id INTEGER PRIMARY KEY)");
  db.exec("CREATE TABLE c (p INTEGER REFERENCES p(id) DEFERRABLE INITIALLY DEFERRED)");
  Transaction tx(db);
  db.exec("INSERT INTO c (p) VALUES (42)");
  try {
    tx.commit();
    FAIL() << "committed a dangling reference";
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(file()), HasSubstr("COMMIT")));
  }
}

}  // namespace
}  // namespace rapteam::sqlite
