// The search threads of a FrameSelector: bounded in number, and a pool that cannot start them all
// fails cleanly instead of hanging (issue 10, item 2).
#include <csignal>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <rapteam/camera/frame_selection.hpp>

namespace {

using rapteam::camera::FrameSelector;
using rapteam::camera::kMaxSearchThreads;
using rapteam::camera::SearchOptions;

TEST(SearchThreads, MoreThanTheCapIsAnInputErrorBeforeAnyThreadStarts) {
  SearchOptions options;
  options.threads = kMaxSearchThreads + 1;
  EXPECT_THROW(FrameSelector{options}, rapteam::InputError);
  options.threads = kMaxSearchThreads;
  EXPECT_NO_THROW(FrameSelector{options});
}

// Virtual memory in use by this process, in bytes (the first field of /proc/self/statm).
[[maybe_unused]] long long virtual_size() {  // unused where the test skips (sanitizers)
  std::ifstream statm("/proc/self/statm");
  long long pages = 0;
  statm >> pages;
  return pages * sysconf(_SC_PAGESIZE);
}

TEST(SearchThreads, APoolThatCannotStartEveryThreadThrowsAndJoinsTheStartedOnes) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "the sanitizers' shadow memory does not fit under an address-space limit";
#else
  // In a child: an address-space limit a little above what the process uses leaves room for a few
  // thread stacks (8 MB each) but not for 64, so the pool's constructor fails part-way. Before
  // the fix the started helpers were left waiting and the child terminated or hung.
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    alarm(30);  // a hang ends the child with SIGALRM, which the parent reports
    const auto limit = static_cast<rlim_t>(virtual_size() + (48LL << 20));
    const rlimit as{limit, limit};
    if (setrlimit(RLIMIT_AS, &as) != 0) {
      _exit(3);
    }
    SearchOptions options;
    options.threads = 64;
    try {
      FrameSelector selector(options);
      _exit(4);  // every thread started: the limit did not bite
    } catch (const std::system_error&) {
      _exit(0);
    } catch (const std::bad_alloc&) {
      _exit(0);
    }
    _exit(5);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child was killed by signal "
                                 << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0);
#endif
}

}  // namespace
