#include "worker_pool.hpp"

namespace rapteam::camera::detail {
namespace {

// How long a helper spins for the next round before it sleeps. Measured in loop turns, not time,
// so that no clock is read; a turn is tens of nanoseconds.
constexpr int kSpinTurns = 20000;

void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

}  // namespace

WorkerPool::WorkerPool(unsigned threads) {
  try {
    helpers_.reserve(threads > 0 ? threads - 1 : 0);
    for (unsigned i = 1; i < threads; ++i) {
      helpers_.emplace_back([this, i] { helper_loop(i); });
    }
  } catch (...) {
    // The destructor does not run for a constructor that throws: stop and join the helpers that
    // did start, or they would wait on wake_ for ever (and a joinable std::thread terminates).
    stop_helpers();
    throw;
  }
}

WorkerPool::~WorkerPool() {
  stop_helpers();
}

void WorkerPool::stop_helpers() {
  {
    std::lock_guard lock(mutex_);
    stopping_.store(true);
  }
  wake_.notify_all();
  for (std::thread& t : helpers_) {
    t.join();
  }
  helpers_.clear();
}

void WorkerPool::run_tasks() {
  while (true) {
    const std::size_t i = next_.fetch_add(1, std::memory_order_relaxed);
    if (i >= count_) {
      return;
    }
    try {
      (*task_)(i);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!failure_) {
        failure_ = std::current_exception();
      }
      next_.store(count_, std::memory_order_relaxed);  // hand out nothing more
    }
  }
}

void WorkerPool::helper_loop(std::size_t index) {
  std::uint64_t seen = 0;
  while (true) {
    int turns = 0;
    while (round_.load(std::memory_order_acquire) == seen && !stopping_.load()) {
      if (++turns < kSpinTurns) {
        relax();
        continue;
      }
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return round_.load() != seen || stopping_.load(); });
    }
    if (stopping_.load()) {
      return;
    }
    seen = round_.load(std::memory_order_acquire);
    if (pinned_) {
      try {
        (*task_)(index);
      } catch (...) {
        std::lock_guard lock(mutex_);
        if (!failure_) {
          failure_ = std::current_exception();
        }
      }
    } else {
      run_tasks();
    }
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      std::lock_guard lock(mutex_);  // pairs with the caller's wait below
      done_.notify_one();
    }
  }
}

void WorkerPool::parallel_for(std::size_t count, const std::function<void(std::size_t)>& fn) {
  if (count == 0) {
    return;
  }
  if (helpers_.empty() || count == 1) {
    for (std::size_t i = 0; i < count; ++i) {
      fn(i);
    }
    return;
  }
  run_round(fn, count, false);
}

void WorkerPool::run_on_all(const std::function<void(std::size_t)>& fn) {
  if (helpers_.empty()) {
    fn(0);
    return;
  }
  run_round(fn, helpers_.size() + 1, true);
}

void WorkerPool::run_round(const std::function<void(std::size_t)>& fn, std::size_t count,
                           bool pinned) {
  task_ = &fn;
  count_ = count;
  pinned_ = pinned;
  failure_ = nullptr;
  next_.store(pinned ? count : 0, std::memory_order_relaxed);
  pending_.store(static_cast<unsigned>(helpers_.size()), std::memory_order_relaxed);
  {
    // Publishing the round under the mutex means a helper about to sleep either sees the new
    // round in its wait predicate or is already waiting and gets the notification.
    std::lock_guard lock(mutex_);
    round_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  if (pinned) {
    try {
      fn(0);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!failure_) {
        failure_ = std::current_exception();
      }
    }
  } else {
    run_tasks();
  }
  int turns = 0;
  while (pending_.load(std::memory_order_acquire) != 0) {
    if (++turns < kSpinTurns) {
      relax();
      continue;
    }
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return pending_.load() == 0; });
  }
  task_ = nullptr;
  std::exception_ptr failure;
  {
    std::lock_guard lock(mutex_);
    failure = failure_;
  }
  if (failure) {
    std::rethrow_exception(failure);
  }
}

}  // namespace rapteam::camera::detail
