# The harness layer (runtime/harness/): the declarative plan-test loader, checker and runner.
rapteam_add_test(harness_tests
  SOURCES
    plan_test_runner_test.cpp
    plan_test_checker_test.cpp
    plan_test_steps_test.cpp
    drain_test.cpp
  LIBS rapteam::harness)

# The plan-test loader's fuzz target; in ordinary builds CTest replays its corpus.
rapteam_add_fuzz_target(fuzz_plan_test_loader
  SOURCES fuzz_plan_test_loader.cpp
  LIBS rapteam::harness
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/plan-tests)

# The role-allocation workload of `rapteam bench allocate`: its memory bounds.
rapteam_add_test(allocation_workload_tests
  SOURCES allocation_memory_test.cpp
  LIBS rapteam::harness)
