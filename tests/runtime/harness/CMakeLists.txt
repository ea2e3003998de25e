# The harness layer (runtime/harness/): the declarative plan-test runner.
rapteam_add_test(harness_tests
  SOURCES plan_test_runner_test.cpp
  LIBS rapteam::harness)
