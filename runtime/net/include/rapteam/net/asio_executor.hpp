// The real-time Executor: tasks run on a Boost.Asio io_context at wall-clock times, keeping the
// Executor contract of the simulated one (one task at a time, in time order; tasks due at the
// same time in the order they were scheduled; a task not yet run can be cancelled). The same
// proxy code therefore runs on the simulated clock in tests and on this clock in deployments.
// Due tasks run in passes of at most 64, with the io_context's other handlers (sockets) in
// between, so that a long cascade of tasks due now does not starve the network.
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <utility>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include <rapteam/interfaces/executor.hpp>

namespace rapteam::net {

class AsioExecutor final : public Executor {
 public:
  /// Runs its tasks on `io` (which the caller runs, on one thread). now() reads `start` at
  /// construction and then follows std::chrono::steady_clock. `start` 0 counts time from the
  /// construction; a process that shares an epoch with its teammates passes the time since that
  /// epoch by the system clock (rapteam proxy --epoch), read once, so that a system clock set
  /// later (NTP stepping it) never makes now() jump.
  explicit AsioExecutor(boost::asio::io_context& io, Duration start = Duration::zero());
  AsioExecutor(const AsioExecutor&) = delete;
  AsioExecutor& operator=(const AsioExecutor&) = delete;

  TimePoint now() const override;
  /// Must be called on the io_context's thread (a task, a handler, or before io.run()). From
  /// another thread, hand the work over with boost::asio::post(io, ...) first.
  TimerId schedule_at(TimePoint at, Task task) override;
  bool cancel(TimerId id) override;

  boost::asio::io_context& io() { return io_; }
  /// Tasks waiting.
  std::size_t pending() const { return tasks_.size(); }

 private:
  using Key = std::pair<TimePoint, TimerId>;  // time, then scheduling order

  void arm();
  void run_due();

  boost::asio::io_context& io_;
  boost::asio::steady_timer timer_;
  std::chrono::steady_clock::time_point epoch_;  // the steady clock's time when now() read 0
  std::map<Key, Task> tasks_;
  std::map<TimerId, TimePoint> when_;  // for cancel
  TimerId next_id_ = 1;
  TimePoint armed_for_ = TimePoint::max();
};

}  // namespace rapteam::net
