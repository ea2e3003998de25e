// A team on the simulated clock whose proxies journal to SQLite files and can be "crashed" at a
// chosen input, before or after its journal commit, then restarted from the journal: the
// deterministic crash-recovery tests' harness (docs/journal.md, "Testing recovery").
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include <rapteam/journal/journal.hpp>
#include <rapteam/testing/team_harness.hpp>

namespace rapteam::proxy {
/// GoogleTest prints a kind of input by its name.
inline void PrintTo(Event::Kind kind, std::ostream* out) {
  *out << to_string(kind);
}
}  // namespace rapteam::proxy

namespace rapteam::testing {

enum class CrashPoint { BeforeCommit, AfterCommit };
inline void PrintTo(CrashPoint point, std::ostream* out) {
  *out << (point == CrashPoint::BeforeCommit ? "before its commit" : "after its commit");
}

/// Thrown by a CrashingJournal where the proxy dies; the test catches it, as the process's death.
struct SimulatedCrash {
  RapId proxy;
  proxy::Event event;
  CrashPoint point;
};

/// Where to crash: the `commit`-th input (1-based, counted over every run of the proxy) of
/// `proxy`. Fires once. Also records every commit of the team, (proxy, kind) in order.
struct CrashPlan {
  std::optional<RapId> proxy;
  std::uint64_t commit = 0;
  CrashPoint point = CrashPoint::BeforeCommit;
  bool fired = false;
  std::map<RapId, std::uint64_t> commits;
  std::vector<std::pair<RapId, proxy::Event::Kind>> log;
};

/// The SQLite journal, and a crash where the plan says.
class CrashingJournal final : public proxy::EventJournal {
 public:
  CrashingJournal(std::unique_ptr<journal::SqliteJournal> inner, RapId id,
                  std::shared_ptr<CrashPlan> plan)
      : inner_(std::move(inner)), id_(std::move(id)), plan_(std::move(plan)) {}
  proxy::JournalContents load() override { return inner_->load(); }
  void commit(const proxy::Event& event, const std::vector<Message>& outbox) override {
    const std::uint64_t n = plan_->commits[id_] + 1;
    const bool here = !plan_->fired && plan_->proxy == id_ && plan_->commit == n;
    if (here && plan_->point == CrashPoint::BeforeCommit) {
      plan_->fired = true;
      throw SimulatedCrash{id_, event, CrashPoint::BeforeCommit};
    }
    inner_->commit(event, outbox);
    plan_->commits[id_] = n;
    plan_->log.emplace_back(id_, event.kind);
    if (here) {
      plan_->fired = true;
      throw SimulatedCrash{id_, event, CrashPoint::AfterCommit};
    }
  }
  void sent() override { inner_->sent(); }

 private:
  std::unique_ptr<journal::SqliteJournal> inner_;
  RapId id_;
  std::shared_ptr<CrashPlan> plan_;
};

/// A fresh folder for a test's journals, removed at the end.
class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// What the team holds at the end, compared between a run with a crash and one without.
struct TeamOutcome {
  std::map<RapId, std::set<RoleRef>> roles_held;    ///< by proxy
  std::map<RapId, std::vector<std::string>> plans;  ///< by proxy: "id status roles..."
  std::uint64_t roles_accepted = 0;                 ///< summed counters: effects applied
  std::uint64_t plans_instantiated = 0;
  friend bool operator==(const TeamOutcome&, const TeamOutcome&) = default;
};
TeamOutcome outcome_of(TeamHarness& team);
std::string describe(const TeamOutcome& outcome);

/// Runs the executor until `until`, crashing and restarting proxies as the plan says.
void run_until(TeamHarness& team, TimePoint until);
/// Runs until idle, the same way.
void settle(TeamHarness& team);
/// What the world does about an input a proxy died before committing: the transport's sender
/// retransmits an unacknowledged message, the RAP or the tester repeats an unacknowledged call; a
/// timer fires again from the recovered state and an answer is asked for again (retell_rap), so
/// those are not repeated.
void redeliver(TeamHarness& team, const SimulatedCrash& crash);

}  // namespace rapteam::testing
