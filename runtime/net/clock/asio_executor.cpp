#include <boost/system/error_code.hpp>

#include <rapteam/net/asio_executor.hpp>

namespace rapteam::net {

AsioExecutor::AsioExecutor(boost::asio::io_context& io, Duration start)
    : io_(io), timer_(io), epoch_(std::chrono::steady_clock::now() - start) {}

TimePoint AsioExecutor::now() const {
  return TimePoint{std::chrono::duration_cast<Duration>(std::chrono::steady_clock::now() - epoch_)};
}

Executor::TimerId AsioExecutor::schedule_at(TimePoint at, Task task) {
  const TimerId id = next_id_++;
  tasks_.emplace(Key{at, id}, std::move(task));
  when_.emplace(id, at);
  if (at < armed_for_)
    arm();
  return id;
}

bool AsioExecutor::cancel(TimerId id) {
  const auto it = when_.find(id);
  if (it == when_.end())
    return false;
  tasks_.erase(Key{it->second, id});
  when_.erase(it);
  return true;  // the timer may still fire for it; run_due then finds nothing due and re-arms
}

void AsioExecutor::arm() {
  if (tasks_.empty()) {
    armed_for_ = TimePoint::max();
    timer_.cancel();
    return;
  }
  armed_for_ = tasks_.begin()->first.first;
  timer_.expires_at(epoch_ + armed_for_.time_since_epoch());
  // Setting the expiry cancels a wait already pending; its handler sees operation_aborted.
  timer_.async_wait([this](const boost::system::error_code& error) {
    if (error != boost::asio::error::operation_aborted)
      run_due();
  });
}

void AsioExecutor::run_due() {
  armed_for_ = TimePoint::max();
  // Run what is due now, one at a time, in (time, id) order. A pass runs at most kTasksPerPass:
  // the rest (and what they schedule for now) runs in the next, after the io_context has handled
  // the I/O that came meanwhile, so that a long cascade of due tasks does not keep every socket
  // unread (and every acknowledgement waiting, until retransmission timers fire).
  constexpr int kTasksPerPass = 64;
  int ran = 0;
  while (!tasks_.empty() && ran++ < kTasksPerPass) {
    const auto first = tasks_.begin();
    if (first->first.first > now())
      break;
    Task task = std::move(first->second);
    when_.erase(first->first.second);
    tasks_.erase(first);
    task();
  }
  arm();
}

}  // namespace rapteam::net
