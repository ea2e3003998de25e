# The harness layer (runtime/harness/): the declarative plan-test runner.
rapteam_add_test(harness_tests
  SOURCES plan_test_runner_test.cpp
  LIBS rapteam::harness)

# The role-allocation workload of `rapteam bench allocate`: its memory bounds.
rapteam_add_test(allocation_workload_tests
  SOURCES allocation_memory_test.cpp
  LIBS rapteam::harness)
