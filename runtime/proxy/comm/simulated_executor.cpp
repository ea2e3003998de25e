#include <algorithm>
#include <utility>

#include <rapteam/comm/simulated_executor.hpp>

namespace rapteam::comm {

Executor::TimerId SimulatedExecutor::schedule_at(TimePoint at, Task task) {
  const TimerId id = next_id_++;
  // A task due in the past runs now: the clock never goes backwards.
  queue_.push_back(Entry{at < now_ ? now_ : at, id, std::move(task)});
  std::push_heap(queue_.begin(), queue_.end(), Later{});
  pending_.insert(id);
  return id;
}

bool SimulatedExecutor::cancel(TimerId id) {
  return pending_.erase(id) > 0;
}

void SimulatedExecutor::drop_cancelled() {
  while (!queue_.empty() && !pending_.contains(queue_.front().id)) {
    std::pop_heap(queue_.begin(), queue_.end(), Later{});
    queue_.pop_back();
  }
}

std::optional<TimePoint> SimulatedExecutor::next_due() {
  drop_cancelled();
  if (queue_.empty()) {
    return std::nullopt;
  }
  return queue_.front().at;
}

bool SimulatedExecutor::run_one() {
  drop_cancelled();
  if (queue_.empty()) {
    return false;
  }
  std::pop_heap(queue_.begin(), queue_.end(), Later{});
  Entry entry = std::move(queue_.back());
  queue_.pop_back();
  pending_.erase(entry.id);
  now_ = entry.at;
  ++tasks_run_;
  entry.task();
  return true;
}

std::size_t SimulatedExecutor::run_until(TimePoint until) {
  std::size_t ran = 0;
  for (auto due = next_due(); due && *due <= until; due = next_due()) {
    run_one();
    ++ran;
  }
  if (now_ < until) {
    now_ = until;
  }
  return ran;
}

std::size_t SimulatedExecutor::run_until(TimePoint until, std::size_t limit) {
  std::size_t ran = 0;
  for (auto due = next_due(); ran < limit && due && *due <= until; due = next_due()) {
    run_one();
    ++ran;
  }
  if (ran < limit && now_ < until) {
    now_ = until;
  }
  return ran;
}

std::size_t SimulatedExecutor::run_until_idle(std::size_t limit) {
  std::size_t ran = 0;
  while (ran < limit && run_one()) {
    ++ran;
  }
  return ran;
}

}  // namespace rapteam::comm
