// The journal's file (issue 14, docs/journal.md): every kind of input round-trips; a file that is
// not a usable journal of this proxy of this team is refused with a message that says why and is
// left byte for byte as it was; an older schema is migrated; inspect and check read without
// writing.
#include <fstream>
#include <iterator>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/core/sqlite.hpp>

#include "crash_team.hpp"

namespace rapteam::journal {
namespace {

using proxy::Event;
using Kind = proxy::Event::Kind;
using ::testing::HasSubstr;

const Identity kMe{"brigade-1", "team-a", "teams: A; 2 RAPs; 1 plans"};

std::string bytes_of(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Message pass_message() {
  msg::AllocationPass pass;
  pass.plan.id = "Fight Fire[location=b3]";
  pass.plan.template_name = "Fight Fire";
  pass.plan.binding = {Field{"location", std::string("b3")}};
  pass.plan.members = {"brigade-1", "brigade-2"};
  pass.label = "Primary";
  pass.asked = {"brigade-2"};
  return Message{"brigade-2", "brigade-1", pass};
}

std::vector<Event> one_of_each() {
  std::vector<Event> out;
  for (int k = 0; k <= static_cast<int>(Kind::Timer); ++k) {
    Event e;
    e.kind = static_cast<Kind>(k);
    e.at = TimePoint(std::chrono::microseconds(1000 * (k + 1)));
    switch (e.kind) {
      case Kind::Message:
        e.message = pass_message();
        break;
      case Kind::Observation:
      case Kind::Injected:
        e.belief = Belief("Fire", "b3")
                       .set("location", "b3")
                       .set("floor", 2)
                       .set("heat", 2.0)
                       .set("extinguished", false);
        e.origin = e.kind == Kind::Injected ? state::Origin::Peer : state::Origin::Rap;
        break;
      case Kind::Answer:
        e.offer = 7;
        e.accept = true;
        break;
      case Kind::State:
        e.fields = {Field{"water", 0.5}, Field{"x", std::int64_t{3}}};
        break;
      case Kind::Decide:
        e.text = "Search[building=b7]";
        e.end = Termination::Irrelevant;
        break;
      case Kind::Timer:
        e.timer = 12;
        break;
      case Kind::PeerFailed:
      case Kind::PeerBack:
        e.peer = "brigade-2";
        break;
      case Kind::Assign:
        e.role = RoleRef{"Fight Fire[location=b3]", "Primary"};
        e.peer = "brigade-2";
        break;
      default:
        e.role = RoleRef{"Fight Fire[location=b3]", "Primary"};
        e.text = "why";
        e.value = e.kind == Kind::Progress || e.kind == Kind::Capability ? 0.25 : 0.0;
        if (e.kind != Kind::GiveUp && e.kind != Kind::RapFailed && e.kind != Kind::Leave &&
            e.kind != Kind::Capability) {
          e.text.clear();
        }
        if (e.kind == Kind::Capability || e.kind == Kind::RapFailed || e.kind == Kind::Leave) {
          e.role = {};
        }
        break;
    }
    out.push_back(e);
  }
  return out;
}

TEST(Journal, EveryKindOfInputReadsBackAsItWasCommitted) {
  testing::TempDir dir("roundtrip");
  const auto events = one_of_each();
  {
    SqliteJournal j(dir.file("j"), kMe);
    for (const Event& e : events) {
      j.commit(e, {});
    }
  }
  SqliteJournal j(dir.file("j"), kMe);
  EXPECT_EQ(j.events(), events.size());
  const auto contents = j.load();
  ASSERT_EQ(contents.events.size(), events.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(contents.events[i], events[i]) << to_string(events[i].kind);
  }
  EXPECT_TRUE(contents.unsent.empty());
}

TEST(Journal, TheLastInputsMessagesAreSentAgainOnlyWhenNotMarkedSent) {
  testing::TempDir dir("unsent");
  const Event e = one_of_each().front();
  {
    SqliteJournal j(dir.file("j"), kMe);
    j.commit(e, {pass_message()});
    j.sent();
    j.commit(e, {pass_message(), pass_message()});
    // The proxy dies before it hands these two to the transport.
  }
  SqliteJournal j(dir.file("j"), kMe);
  auto contents = j.load();
  ASSERT_EQ(contents.unsent.size(), 2u);
  EXPECT_EQ(contents.unsent[0], pass_message());
  j.sent();
  EXPECT_TRUE(j.load().unsent.empty());
}

TEST(Journal, AnotherProxysJournalIsRefusedAndLeftAsItWas) {
  testing::TempDir dir("other-proxy");
  { SqliteJournal(dir.file("j"), kMe).commit(one_of_each().front(), {}); }
  const std::string before = bytes_of(dir.file("j"));
  Identity other = kMe;
  other.proxy = "brigade-2";
  try {
    SqliteJournal j(dir.file("j"), other);
    FAIL() << "opened another proxy's journal";
  } catch (const JournalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the journal of proxy 'brigade-1', not of 'brigade-2'"));
    EXPECT_THAT(e.what(), HasSubstr(dir.file("j")));
  }
  EXPECT_EQ(bytes_of(dir.file("j")), before);
}

TEST(Journal, AnotherTeamsJournalIsRefused) {
  testing::TempDir dir("other-team");
  { SqliteJournal j(dir.file("j"), kMe); }
  Identity other = kMe;
  other.team = "team-b";
  EXPECT_THAT([&] { SqliteJournal j(dir.file("j"), other); },
              ::testing::ThrowsMessage<JournalError>(HasSubstr("in another team")));
}

TEST(Journal, ANewerSchemaIsRefusedAndLeftAsItWas) {
  testing::TempDir dir("newer");
  { SqliteJournal j(dir.file("j"), kMe); }
  {
    sqlite::Database db(dir.file("j"));
    db.exec("PRAGMA user_version=99");
  }
  const std::string before = bytes_of(dir.file("j"));
  EXPECT_THAT([&] { SqliteJournal j(dir.file("j"), kMe); },
              ::testing::ThrowsMessage<JournalError>(
                  HasSubstr("journal schema version 99 is newer than this rapteam's 3")));
  EXPECT_EQ(bytes_of(dir.file("j")), before);
}

TEST(Journal, ACorruptFileIsRefusedAndNotOverwritten) {
  testing::TempDir dir("corrupt");
  {
    std::ofstream out(dir.file("j"), std::ios::binary);
    out << "this is not an SQLite file, but somebody's notes that must not be lost\n";
  }
  const std::string before = bytes_of(dir.file("j"));
  EXPECT_THAT([&] { SqliteJournal j(dir.file("j"), kMe); },
              ::testing::ThrowsMessage<JournalError>(HasSubstr("not a usable journal")));
  EXPECT_EQ(bytes_of(dir.file("j")), before);
  EXPECT_THROW(static_cast<void>(inspect(dir.file("j"))), JournalError);
  EXPECT_THROW(static_cast<void>(check(dir.file("j"))), JournalError);
}

TEST(Journal, AnotherProgramsDatabaseIsRefused) {
  testing::TempDir dir("foreign");
  {
    sqlite::Database db(dir.file("j"));
    db.exec("CREATE TABLE runs (id INTEGER); PRAGMA user_version=1");
  }
  EXPECT_THAT([&] { SqliteJournal j(dir.file("j"), kMe); },
              ::testing::ThrowsMessage<JournalError>(HasSubstr("not a rapteam proxy journal")));
}

TEST(Journal, AVersionOneJournalIsMigratedAndKeepsItsInputs) {
  testing::TempDir dir("v1");
  const Event e = one_of_each().back();
  {
    sqlite::Database db(dir.file("j"));
    db.exec(R"(
CREATE TABLE journal (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE events (seq INTEGER PRIMARY KEY, at_us INTEGER NOT NULL, kind TEXT NOT NULL,
                     payload TEXT NOT NULL);
INSERT INTO journal VALUES ('format', 'rapteam proxy journal'), ('proxy', 'brigade-1'),
                           ('team', 'team-a'), ('team_description', 'A');
INSERT INTO events VALUES (1, 17000, 'timer', '{"timer":12}');
PRAGMA user_version=1;)");
  }
  EXPECT_EQ(inspect(dir.file("j")).schema_version, 1);
  SqliteJournal j(dir.file("j"), kMe);
  const auto contents = j.load();
  ASSERT_EQ(contents.events.size(), 1u);
  EXPECT_EQ(contents.events[0], e);
  EXPECT_EQ(inspect(dir.file("j")).schema_version, kSchemaVersion);
  EXPECT_TRUE(check(dir.file("j")).empty());
}

TEST(Journal, InspectSaysWhoseJournalItIsAndWhatItHolds) {
  testing::TempDir dir("inspect");
  {
    SqliteJournal j(dir.file("j"), kMe);
    for (const Event& e : one_of_each()) {
      j.commit(e, {});
    }
    j.commit(one_of_each().front(), {pass_message()});
  }
  const Summary s = inspect(dir.file("j"));
  EXPECT_EQ(s.identity.proxy, "brigade-1");
  EXPECT_EQ(s.identity.team, "team-a");
  EXPECT_EQ(s.events, one_of_each().size() + 1);
  EXPECT_TRUE(s.last_unsent);
  EXPECT_EQ(s.first_at_us, 1000);
  const auto message = std::find_if(s.by_kind.begin(), s.by_kind.end(),
                                    [](const auto& k) { return k.first == "message"; });
  ASSERT_NE(message, s.by_kind.end());
  EXPECT_EQ(message->second, 2u);
}

TEST(Journal, CheckPassesASoundJournalAndNamesEveryBrokenInvariant) {
  testing::TempDir dir("check");
  {
    SqliteJournal j(dir.file("j"), kMe);
    for (const Event& e : one_of_each()) {
      j.commit(e, {});
    }
  }
  EXPECT_TRUE(check(dir.file("j")).empty());
  {
    sqlite::Database db(dir.file("j"));
    db.exec(
        "DELETE FROM events WHERE seq = 3; UPDATE events SET at_us = 1 WHERE seq = 5;"
        "UPDATE events SET payload = '{\"timer\": \"x\"}' WHERE kind = 'timer';"
        "UPDATE delivery SET sent_seq = 1000");
  }
  const auto problems = check(dir.file("j"));
  EXPECT_THAT(problems, ::testing::Contains(HasSubstr("input 4 follows input 2")));
  EXPECT_THAT(problems, ::testing::Contains(HasSubstr("input 5 at 1 us is earlier")));
  EXPECT_THAT(problems, ::testing::Contains(HasSubstr("'timer' input that does not decode")));
  EXPECT_THAT(problems, ::testing::Contains(HasSubstr("the sent mark (1000) is past")));
}

TEST(Journal, TheFingerprintTellsTeamsApart) {
  auto roster_a = std::make_shared<top::Roster>(std::vector<top::TeamSpec>{},
                                                std::vector<top::RapSpec>{top::RapSpec{.id = "a"}});
  auto roster_b = std::make_shared<top::Roster>(std::vector<top::TeamSpec>{},
                                                std::vector<top::RapSpec>{top::RapSpec{.id = "b"}});
  auto plans = std::make_shared<top::PlanLibrary>(std::vector<top::PlanTemplate>{});
  const state::TeamContext a(plans, roster_a);
  const state::TeamContext b(plans, roster_b);
  EXPECT_NE(team_fingerprint(a), team_fingerprint(b));
  EXPECT_EQ(team_fingerprint(a), team_fingerprint(state::TeamContext(plans, roster_a)));
}

}  // namespace
}  // namespace rapteam::journal
