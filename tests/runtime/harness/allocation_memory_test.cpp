// `rapteam bench allocate`'s bounds (issue 10, item 8): the largest workload its ranges allow
// fits the stated memory budget, and the estimate behind that covers a measured run.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <rapteam/testing/allocation_workload.hpp>

namespace {

using namespace rapteam::testing;

TEST(AllocationWorkloadMemory, TheLargestAllowedWorkloadIsEstimatedWithinTheBudget) {
  // Before: --proxies 10000000 --roles 100000000 were in range and needed hundreds of GB.
  AllocationWorkload largest;
  largest.proxies = kMaxWorkloadProxies;
  largest.roles = kMaxWorkloadRoles;
  largest.observer = true;
  EXPECT_LE(estimated_peak_bytes(largest), kMaxWorkloadBytes);
}

TEST(AllocationWorkloadMemory, TheEstimateCoversTheMeasuredPeakOfARun) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP()
      << "a sanitizer's shadow memory is not the program's: the estimate is for release builds";
#endif
  // Measured in a child, in the heavier shape (every role travels from the observer).
  AllocationWorkload w;
  w.proxies = 4000;
  w.roles = 8000;
  w.capacity = 4;
  w.observer = true;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const AllocationResult result = run_allocation_workload(w);
    _exit(result.allocated == w.roles ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  const auto peak = static_cast<std::size_t>(usage.ru_maxrss) * 1024;
  EXPECT_LE(peak, estimated_peak_bytes(w)) << "peak " << (peak >> 20) << " MiB";
}

}  // namespace
