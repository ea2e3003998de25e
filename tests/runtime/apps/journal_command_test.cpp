// `rapteam journal inspect|check FILE` and `rapteam proxy --journal FILE` as a user runs them
// (docs/journal.md): what they print, their exit statuses, and that an unusable journal is
// refused and left as it was.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/core/sqlite.hpp>
#include <rapteam/journal/journal.hpp>

#include "cli.hpp"

namespace rapteam::cli_test {
namespace {

using ::testing::HasSubstr;

/// A journal of `proxy` with two inputs, one of them a timer.
std::string make_journal(const std::string& name, const std::string& proxy = "picker-1") {
  const std::string path = temp_file(name, "");
  std::remove(path.c_str());
  journal::SqliteJournal j(path, journal::Identity{proxy, "0123456789abcdef", "teams: Warehouse"});
  proxy::Event e;
  e.kind = proxy::Event::Kind::Injected;
  e.at = TimePoint(std::chrono::seconds(1));
  e.belief = Belief("Order", "o1").set("order", "o1");
  j.commit(e, {});
  e.kind = proxy::Event::Kind::Timer;
  e.at = TimePoint(std::chrono::seconds(2));
  e.timer = 1;
  j.commit(e, {});
  return path;
}

TEST(JournalCommand, InspectPrintsWhoseJournalItIsAndWhatItHolds) {
  const std::string file = make_journal("inspect.journal");
  const Result r = run_cli("journal inspect '" + file + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("the journal of proxy 'picker-1' (schema version 3)"));
  EXPECT_THAT(r.out, HasSubstr("inputs: 2, from 1.000000 s to 2.000000 s"));
  EXPECT_THAT(r.out, HasSubstr("injected"));
  const Result json = run_cli("journal inspect --json '" + file + "'");
  EXPECT_EQ(json.status, 0) << json.err;
  EXPECT_THAT(json.out, HasSubstr(R"("proxy":"picker-1")"));
  EXPECT_THAT(json.out, HasSubstr(R"("inputs":2)"));
}

TEST(JournalCommand, CheckSaysOkForASoundJournal) {
  const Result r = run_cli("journal check '" + make_journal("sound.journal") + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(": ok"));
}

TEST(JournalCommand, CheckNamesEveryBrokenInvariantAndExitsOne) {
  const std::string file = make_journal("broken.journal");
  {
    sqlite::Database db(file);
    db.exec("UPDATE events SET seq = 5 WHERE seq = 2; UPDATE events SET at_us = 0 WHERE seq = 5");
  }
  const Result r = run_cli("journal check '" + file + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr(file + ": error: input 5 follows input 1"));
  EXPECT_THAT(r.err, HasSubstr("input 5 at 0 us is earlier than the input before it"));
  EXPECT_THAT(r.err, HasSubstr("2 problems"));
}

TEST(JournalCommand, ACorruptFileIsRefusedWithExitOneAndLeftAsItWas) {
  const std::string text = "not a journal at all\n";
  const std::string file = temp_file("corrupt.journal", text);
  for (const char* sub : {"inspect", "check"}) {
    const Result r = run_cli(std::string("journal ") + sub + " '" + file + "'");
    EXPECT_EQ(r.status, 1) << sub;
    EXPECT_THAT(r.err, HasSubstr("not a usable journal")) << sub;
  }
  EXPECT_EQ(slurp(file), text);
}

TEST(JournalCommand, AMissingFileIsBadUsage) {
  const Result r = run_cli("journal check /no/such/journal");
  EXPECT_EQ(r.status, 2);
}

const std::string kTeam = std::string(RAPTEAM_SOURCE_DIR) + "/examples/team-run/";

TEST(ProxyJournal, OneJournalForTwoProxiesIsBadUsage) {
  const Result r = run_cli("proxy --roster '" + kTeam + "roster.xml' --plans '" + kTeam +
                           "plans' --proxy picker-1 --proxy picker-2 --journal x.journal");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("give exactly one --proxy with it"));
}

TEST(ProxyJournal, AnotherProxysJournalIsRefusedNothingRunsAndTheFileIsKept) {
  const std::string file = make_journal("other-proxy.journal", "picker-2");
  const std::string before = slurp(file);
  const Result r = run_cli("proxy --roster '" + kTeam + "roster.xml' --plans '" + kTeam +
                           "plans' --proxy picker-1 --journal '" + file + "' --duration 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("the journal of proxy 'picker-2', not of 'picker-1'"));
  EXPECT_EQ(slurp(file), before);
}

TEST(ProxyJournal, AnotherTeamsJournalIsRefused) {
  const std::string file = make_journal("other-team.journal", "picker-1");
  const Result r = run_cli("proxy --roster '" + kTeam + "roster.xml' --plans '" + kTeam +
                           "plans' --proxy picker-1 --journal '" + file + "' --duration 1");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("in another team"));
}

TEST(ProxyJournal, AProxyStartedAgainOnItsJournalReplaysItAndGoesOn) {
  const std::string file = temp_file("restart.journal", "");
  std::remove(file.c_str());
  const std::string run = "proxy --roster '" + kTeam + "roster.xml' --plans '" + kTeam +
                          "plans' --proxy packer --journal '" + file + "' --duration 0.2";
  const Result first = run_cli(run);
  ASSERT_EQ(first.status, 0) << first.err;
  const auto after_first = journal::inspect(file).events;
  const Result second = run_cli(run);
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_GT(after_first, 0u) << "the clean shutdown (a leave) is an input too";
  EXPECT_GT(journal::inspect(file).events, after_first);
  EXPECT_TRUE(journal::check(file).empty());
}

}  // namespace
}  // namespace rapteam::cli_test
