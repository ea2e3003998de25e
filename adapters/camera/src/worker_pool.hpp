// A small fork-join pool: parallel_for(count, fn) runs fn(0) .. fn(count - 1) on the calling
// thread and the pool's helper threads, and returns when all are done. Owned by whoever searches;
// nothing is shared between pools.
//
// A search calls parallel_for a few times per zoom layer, tens of microseconds apart, so waking a
// sleeping thread each time (tens of microseconds on a virtual machine) would cost more than the
// work. Helpers therefore spin briefly on an atomic round counter before they sleep.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rapteam::camera::detail {

class WorkerPool {
 public:
  /// `threads` counts the caller: 1 means no helper threads. Throws std::system_error (or
  /// std::bad_alloc) when a helper cannot be started, after joining those that were.
  explicit WorkerPool(unsigned threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  unsigned threads() const { return static_cast<unsigned>(helpers_.size()) + 1; }

  /// Runs fn(i) for every i in [0, count), spread over the threads (dynamic: each takes the next
  /// index when it is free). The first exception thrown by any fn is rethrown here.
  void parallel_for(std::size_t count, const std::function<void(std::size_t)>& fn);
  /// Runs fn(0) .. fn(threads() - 1) at the same time, each on its own thread (fn(0) on the
  /// caller), so that they may wait for one another. The first exception is rethrown here; a fn
  /// that others wait for must make sure they stop waiting if it throws.
  void run_on_all(const std::function<void(std::size_t)>& fn);

 private:
  void helper_loop(std::size_t index);
  void stop_helpers();
  void run_tasks();
  void run_round(const std::function<void(std::size_t)>& fn, std::size_t count, bool pinned);

  std::vector<std::thread> helpers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::atomic<std::uint64_t> round_{0};
  std::atomic<bool> stopping_{false};
  std::atomic<unsigned> pending_{0};  // helpers that have not finished the current round
  std::atomic<std::size_t> next_{0};
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t count_ = 0;
  bool pinned_ = false;         // run_on_all: helper k runs index k + 1 only
  std::exception_ptr failure_;  // under mutex_
};

}  // namespace rapteam::camera::detail
