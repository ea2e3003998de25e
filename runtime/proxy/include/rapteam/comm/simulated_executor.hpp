// A discrete-event executor with a simulated clock: time moves only when the test or scenario
// says so, and tasks due at the same time run in the order they were scheduled. Every proxy of a
// simulation shares one, so a run is a deterministic function of its inputs and seed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <unordered_set>
#include <vector>

#include <rapteam/interfaces/executor.hpp>

namespace rapteam::comm {

class SimulatedExecutor final : public Executor {
 public:
  explicit SimulatedExecutor(TimePoint start = TimePoint{}) : now_(start) {}

  TimePoint now() const override { return now_; }
  TimerId schedule_at(TimePoint at, Task task) override;
  bool cancel(TimerId id) override;

  /// Runs every task due at or before `until`, in (time, scheduling order); the clock then reads
  /// `until`. Returns the number of tasks run.
  std::size_t run_until(TimePoint until);
  /// The same, but stops after `limit` tasks (the clock then reads the last task's time): for a
  /// caller that must not hang on tasks that keep scheduling more at the same time.
  std::size_t run_until(TimePoint until, std::size_t limit);
  std::size_t run_for(Duration duration) { return run_until(now_ + duration); }

  /// Runs tasks until none is left or `limit` have run (the clock advances to each task's time).
  /// Returns the number run; a caller that hits `limit` has a run that does not settle.
  std::size_t run_until_idle(std::size_t limit = std::numeric_limits<std::size_t>::max());

  /// Whether no task is waiting.
  bool idle() const { return pending_.empty(); }
  /// When the next task is due, if any.
  std::optional<TimePoint> next_due();
  /// Tasks run since construction.
  std::uint64_t tasks_run() const { return tasks_run_; }

 private:
  struct Entry {
    TimePoint at;
    TimerId id;  // also the scheduling order
    Task task;
  };
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const {
      return a.at != b.at ? a.at > b.at : a.id > b.id;
    }
  };

  bool run_one();
  void drop_cancelled();

  TimePoint now_;
  TimerId next_id_ = 1;
  std::uint64_t tasks_run_ = 0;
  std::vector<Entry> queue_;             // a heap ordered by Later
  std::unordered_set<TimerId> pending_;  // scheduled, not yet run, not cancelled
};

}  // namespace rapteam::comm
