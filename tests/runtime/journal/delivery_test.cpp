// The reliable transport's delivery state kept in the proxy's journal (docs/journal.md, "The
// transport's delivery state"): two processes, "a" and "b", each a ReliableTransport over one
// MemoryLink on the simulated clock, journaled in SQLite; a process "crashes" by being destroyed
// without a word (no Bye) and starts again on its journal as the same incarnation. Deterministic:
// the link loses frames only where a test silences it, time is the simulated executor's.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/core/sqlite.hpp>
#include <rapteam/journal/journal.hpp>
#include <rapteam/net/memory_link.hpp>
#include <rapteam/net/reliable_transport.hpp>

namespace rapteam::journal {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

class NullLog final : public LogSink {
 public:
  void write(LogLevel, std::string_view, std::string_view) override {}
};

Message progress(const RapId& from, const RapId& to, int n) {
  return Message{from, to, msg::RoleProgress{"P", "r", from, static_cast<double>(n), false}};
}
int number(const Message& m) {
  const auto* p = std::get_if<msg::RoleProgress>(&m.body);
  return p != nullptr ? static_cast<int>(p->progress) : -1;
}

// One process: its journal, its transport, and what its "proxy" applied. Applying a message is
// committing it as an input, as Proxy::run does, so that the journal holds what was applied.
struct Process {
  Process(comm::SimulatedExecutor& executor, net::Link& link, LogSink& log, const RapId& proxy_id,
          std::string file, std::uint64_t incarnation)
      : id(proxy_id),
        journal(
            std::make_unique<SqliteJournal>(std::move(file), Identity{proxy_id, "team", "test"})) {
    net::ReliableParams params;
    params.incarnation = journal->incarnation().value_or(incarnation);
    params.detect_failures = false;  // no heartbeats: the tests decide what is lost
    transport = std::make_unique<net::ReliableTransport>(executor, link, log, params);
    transport->keep_delivery_state(id, *journal);
    transport->attach(id, [this](Message m) {
      proxy::Event e;
      e.kind = proxy::Event::Kind::Message;
      e.message = m;
      journal->commit(e, {});
      applied.push_back(number(m));
      if (on_apply) {
        on_apply();
      }
    });
  }
  // The crash: the transport and the journal go without a Bye (ReliableTransport's destructor
  // closes the link and says nothing).
  ~Process() { transport.reset(); }

  RapId id;
  std::unique_ptr<SqliteJournal> journal;
  std::unique_ptr<net::ReliableTransport> transport;
  std::vector<int> applied;
  std::function<void()> on_apply;
};

std::uint64_t inputs_in(const std::string& file) {
  sqlite::Database db(file, sqlite::OpenOptions{sqlite::Access::ReadOnly});
  sqlite::Statement s(db, "SELECT COUNT(*) FROM events WHERE kind = 'message'");
  s.step();
  const auto n = static_cast<std::uint64_t>(s.column_int(0));
  s.reset();
  return n;
}

class Delivery : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("rapteam-delivery-" +
           std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  void TearDown() override {
    a.reset();
    b.reset();
    std::filesystem::remove_all(dir);
  }
  std::unique_ptr<Process> start(const RapId& id, std::uint64_t incarnation) {
    return std::make_unique<Process>(executor, link, log, id, (dir / (id + ".journal")).string(),
                                     incarnation);
  }

  std::filesystem::path dir;
  comm::SimulatedExecutor executor;
  NullLog log;
  net::MemoryLink link{executor, log, milliseconds(1)};
  std::unique_ptr<Process> a, b;
};

TEST_F(Delivery, AMessageIsInTheSendersJournalBeforeItsFrameLeaves) {
  a = start("a", 10);
  b = start("b", 20);
  a->transport->send(progress("a", "b", 1));
  EXPECT_EQ(link.frames_sent(), 1u) << "only the Hello left at once; the data frame is held";
  executor.run_for(milliseconds(500));
  EXPECT_EQ(b->applied, std::vector<int>{1});
  // Acknowledged, and forgotten by the sender's journal at its next write.
  a->transport->send(progress("a", "b", 2));
  executor.run_for(milliseconds(500));
  sqlite::Database db((dir / "a.journal").string(), sqlite::OpenOptions{sqlite::Access::ReadOnly});
  sqlite::Statement rows(db, "SELECT seq FROM outgoing WHERE peer = 'b' ORDER BY seq");
  std::vector<std::int64_t> seqs;
  while (rows.step()) {
    seqs.push_back(rows.column_int(0));
  }
  rows.reset();
  EXPECT_EQ(seqs, std::vector<std::int64_t>{2}) << "1 was acknowledged before 2 was written";
  const Summary summary = inspect((dir / "a.journal").string());
  ASSERT_EQ(summary.links.size(), 1u);
  EXPECT_EQ(summary.links[0].peer, "b");
  EXPECT_EQ(summary.links[0].next_seq, 3u);
  EXPECT_EQ(summary.incarnation, 10u);
  EXPECT_TRUE(check((dir / "a.journal").string()).empty());
  EXPECT_TRUE(check((dir / "b.journal").string()).empty());
}

TEST_F(Delivery, AMessageUnacknowledgedAtTheCrashIsSentAgainAfterTheRestartAndAppliedOnce) {
  a = start("a", 10);
  b = start("b", 20);
  a->transport->send(progress("a", "b", 1));
  executor.run_for(milliseconds(500));
  ASSERT_EQ(b->applied, std::vector<int>{1});
  // b applies 2 but its acknowledgement is lost; 3 is lost on the way; then a dies.
  b->on_apply = [&] { link.set_silent("b", true); };
  a->transport->send(progress("a", "b", 2));
  executor.run_for(milliseconds(100));
  ASSERT_EQ(b->applied, (std::vector<int>{1, 2}));
  a->transport->send(progress("a", "b", 3));
  executor.run_for(milliseconds(100));
  ASSERT_EQ(a->transport->awaiting_acknowledgement(), 2u) << "2 and 3";
  a.reset();  // SIGKILL
  link.set_silent("b", false);
  b->on_apply = nullptr;
  a = start("a", 11);  // a new run of the process would pick 11; the journal's 10 is used
  EXPECT_EQ(a->transport->params().incarnation, 10u);
  executor.run_for(seconds(2));
  EXPECT_EQ(b->applied, (std::vector<int>{1, 2, 3}))
      << "2 and 3, unacknowledged at the crash, were sent again under the same numbers: b took 2 "
         "for a duplicate and applied 3";
  EXPECT_EQ(a->transport->awaiting_acknowledgement(), 0u);
  // The numbering goes on after the restart.
  a->transport->send(progress("a", "b", 4));
  executor.run_for(milliseconds(500));
  EXPECT_EQ(b->applied, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_TRUE(check((dir / "a.journal").string()).empty());
}

TEST_F(Delivery, AMessageAppliedAndJournaledButNotAcknowledgedIsNotAppliedTwiceWhenSentAgain) {
  a = start("a", 10);
  b = start("b", 20);
  a->transport->send(progress("a", "b", 1));
  executor.run_for(milliseconds(500));
  // b applies 2 (its journal commits it) and dies before its acknowledgement leaves.
  b->on_apply = [&] { link.set_silent("b", true); };
  a->transport->send(progress("a", "b", 2));
  executor.run_for(milliseconds(100));
  ASSERT_EQ(b->applied, (std::vector<int>{1, 2}));
  ASSERT_EQ(a->transport->awaiting_acknowledgement(), 1u) << "2 is not acknowledged";
  b.reset();  // SIGKILL
  link.set_silent("b", false);
  b = start("b", 21);
  executor.run_for(seconds(3));  // a sends 2 again after its back-off
  EXPECT_TRUE(b->applied.empty()) << "the restarted b took 2 for the duplicate it is";
  EXPECT_EQ(inputs_in((dir / "b.journal").string()), 2u) << "1 and 2, each once";
  EXPECT_EQ(a->transport->awaiting_acknowledgement(), 0u) << "b acknowledged the duplicate";
  a->transport->send(progress("a", "b", 3));
  executor.run_for(milliseconds(500));
  EXPECT_EQ(b->applied, std::vector<int>{3});
  EXPECT_EQ(inputs_in((dir / "b.journal").string()), 3u);
  EXPECT_TRUE(check((dir / "b.journal").string()).empty());
}

TEST_F(Delivery, APeerTheProxyBelievedFailedIsReportedBackWhenHeardAfterTheRestart) {
  a = start("a", 10);
  b = start("b", 20);
  proxy::Event failed;
  failed.kind = proxy::Event::Kind::PeerFailed;
  failed.peer = "a";
  b->journal->commit(failed, {});  // b's proxy took a for failed, then b died
  b.reset();
  b = start("b", 21);
  std::vector<std::pair<RapId, PeerStatus>> seen;
  b->transport->on_peer_status(
      "b", [&](const RapId& peer, PeerStatus status) { seen.emplace_back(peer, status); });
  a->transport->send(progress("a", "b", 1));
  executor.run_for(milliseconds(500));
  EXPECT_EQ(seen, (std::vector<std::pair<RapId, PeerStatus>>{{"a", PeerStatus::Back}}))
      << "the new transport knew that its proxy believed a failed";
  EXPECT_EQ(b->applied, std::vector<int>{1});
}

TEST_F(Delivery, AJournalOfAnotherIncarnationKeepsWhatWasDeliveredAndDropsItsNumbering) {
  a = start("a", 10);
  b = start("b", 20);
  link.set_silent("b", true);
  a->transport->send(progress("a", "b", 1));
  executor.run_for(milliseconds(50));
  a.reset();
  {
    SqliteJournal j((dir / "a.journal").string(), Identity{"a", "team", "test"});
    const net::DeliveryState state = j.open(99);
    ASSERT_EQ(state.links.size(), 1u);
    EXPECT_EQ(state.links[0].next_seq, 1u);
    EXPECT_TRUE(state.links[0].unacked.empty()) << "run 10's numbers mean nothing to run 99";
    EXPECT_EQ(j.incarnation(), 99u);
  }
}

}  // namespace
}  // namespace rapteam::journal
