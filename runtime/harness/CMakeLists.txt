# Layer harness: scripted RAPs, the team harness with queries by name, the declarative plan-test
# runner and the allocation workload. For tests and tools, never for deployments: rapteam::runtime
# does not contain it. `rapteam test` runs declarative plan tests on it.
rapteam_add_library(rapteam_harness ALIAS rapteam::harness INSTALL SOURCES
  scripted_rap.cpp
  team_harness.cpp
  allocation_workload.cpp
  plan_test_model.cpp
  plan_test_loader.cpp
  plan_test_checker.cpp
  plan_test_runner.cpp
  team_script.cpp)
target_link_libraries(rapteam_harness PUBLIC rapteam::runtime
                                      PRIVATE fmt::fmt nlohmann_json::nlohmann_json)

rapteam_embed_text(rapteam_harness FILE ${PROJECT_SOURCE_DIR}/plans/schema/plan-tests.xsd
                   FUNCTION plan_tests_xsd NAMESPACE rapteam::testing::embedded)
rapteam_embed_text(rapteam_harness FILE ${PROJECT_SOURCE_DIR}/plans/schema/team-script.xsd
                   FUNCTION team_script_xsd NAMESPACE rapteam::testing::embedded)
