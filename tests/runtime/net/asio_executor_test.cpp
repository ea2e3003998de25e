// The real-time executor keeps the Executor contract. These tests run a real io_context, but
// assert order and cancellation only, never how long anything took.
#include <chrono>
#include <functional>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>
#include <gtest/gtest.h>

#include <rapteam/net/asio_executor.hpp>

namespace rapteam::net {
namespace {

using std::chrono::milliseconds;

TEST(AsioExecutor, RunsTasksInTimeOrderNotSchedulingOrder) {
  boost::asio::io_context io;
  AsioExecutor executor(io);
  std::vector<int> order;
  executor.schedule_after(milliseconds(30), [&] { order.push_back(3); });
  executor.schedule_after(milliseconds(10), [&] { order.push_back(1); });
  executor.schedule_after(milliseconds(20), [&] { order.push_back(2); });
  io.run_for(std::chrono::seconds(5));
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(executor.pending(), 0u);
}

TEST(AsioExecutor, TasksDueAtTheSameTimeRunInTheOrderTheyWereScheduled) {
  boost::asio::io_context io;
  AsioExecutor executor(io);
  std::vector<int> order;
  const TimePoint at = executor.now() + milliseconds(5);
  for (int i = 0; i < 5; ++i)
    executor.schedule_at(at, [&, i] { order.push_back(i); });
  executor.post([&] { order.push_back(-1); });  // due now: before the later ones
  io.run_for(std::chrono::seconds(5));
  EXPECT_EQ(order, (std::vector<int>{-1, 0, 1, 2, 3, 4}));
}

TEST(AsioExecutor, ALongCascadeOfDueTasksLetsTheIoContextHandleIoInBetween) {
  // Before: one pass ran every due task, and every task those scheduled for now, before the
  // io_context could read a socket: a hundred proxies' cascade kept acknowledgements unread until
  // retransmission timers fired. Still in order, each task once.
  boost::asio::io_context io;
  AsioExecutor executor(io);
  std::vector<int> order;
  int io_ran_after = -1;
  std::function<void(int)> chain = [&](int i) {
    order.push_back(i);
    if (i == 0)  // I/O that completes while the cascade runs (here: a handler the io_context has)
      boost::asio::post(io, [&] { io_ran_after = static_cast<int>(order.size()); });
    if (i < 999)
      executor.post([&chain, i] { chain(i + 1); });
  };
  executor.post([&] { chain(0); });
  io.run_for(std::chrono::seconds(5));
  ASSERT_EQ(order.size(), 1000u);
  for (int i = 0; i < 1000; ++i)
    ASSERT_EQ(order[static_cast<std::size_t>(i)], i);
  EXPECT_GT(io_ran_after, 0);
  EXPECT_LT(io_ran_after, 1000);
}

// rapteam proxy --epoch: the clock starts at the time since the team's epoch, and tasks are due
// on that clock (one due before the start runs at once).
TEST(AsioExecutor, ItsClockStartsWhereItIsToldAndTasksAreDueOnThatClock) {
  boost::asio::io_context io;
  const TimePoint start{std::chrono::hours(24 * 365 * 20)};
  AsioExecutor executor(io, start.time_since_epoch());
  EXPECT_GE(executor.now(), start);
  std::vector<int> order;
  TimePoint ran_at{};
  executor.schedule_at(start + milliseconds(10), [&] {
    order.push_back(2);
    ran_at = executor.now();
  });
  executor.schedule_at(TimePoint{}, [&] { order.push_back(1); });
  io.run_for(std::chrono::seconds(5));
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
  EXPECT_GE(ran_at, start + milliseconds(10));
}

TEST(AsioExecutor, ACancelledTaskNeverRunsAndCancellingTwiceSaysSo) {
  boost::asio::io_context io;
  AsioExecutor executor(io);
  bool ran = false;
  int others = 0;
  const auto id = executor.schedule_after(milliseconds(5), [&] { ran = true; });
  executor.schedule_after(milliseconds(10), [&] { ++others; });
  EXPECT_TRUE(executor.cancel(id));
  EXPECT_FALSE(executor.cancel(id));
  io.run_for(std::chrono::seconds(5));
  EXPECT_FALSE(ran);
  EXPECT_EQ(others, 1);
}

TEST(AsioExecutor, ATaskMayScheduleAndCancelOthers) {
  boost::asio::io_context io;
  AsioExecutor executor(io);
  std::vector<int> order;
  Executor::TimerId later = 0;
  executor.post([&] {
    order.push_back(1);
    executor.post([&] { order.push_back(2); });
    executor.cancel(later);
  });
  later = executor.schedule_after(milliseconds(20), [&] { order.push_back(99); });
  io.run_for(std::chrono::seconds(5));
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
  EXPECT_FALSE(executor.cancel(later));
}

TEST(AsioExecutor, TheClockStartsAtZeroAndNeverGoesBack) {
  boost::asio::io_context io;
  AsioExecutor executor(io);
  const TimePoint first = executor.now();
  EXPECT_GE(first.time_since_epoch().count(), 0);
  EXPECT_LT(first, TimePoint{std::chrono::seconds(5)});
  TimePoint seen{};
  executor.schedule_after(milliseconds(2), [&] { seen = executor.now(); });
  io.run_for(std::chrono::seconds(5));
  EXPECT_GE(seen, first + milliseconds(2));
}

}  // namespace
}  // namespace rapteam::net
