# The `rapteam` program as a user runs it: exit statuses, option ranges, and `rapteam run` with a
# team of one's own (examples/team-run).
rapteam_add_test(cli_tests
  SOURCES exit_status_test.cpp team_run_test.cpp
  LIBS rapteam::runtime nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE RAPTEAM_CLI="$<TARGET_FILE:rapteam>"
                           RAPTEAM_WITH_RESCUE=$<BOOL:${RAPTEAM_WITH_RESCUE}>)
add_dependencies(cli_tests rapteam)

# `rapteam proxy` as child processes on loopback, every wait bounded (proxy_processes_test.py
# says which checks run for which transport).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME proxy.processes
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/proxy_processes_test.py
                 $<TARGET_FILE:rapteam>)
set_tests_properties(proxy.processes PROPERTIES TIMEOUT 180)
