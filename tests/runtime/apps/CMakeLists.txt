# The `rapteam` program as a user runs it: exit statuses, option ranges, and `rapteam run` with a
# team of one's own (examples/team-run).
rapteam_add_test(cli_tests
  SOURCES exit_status_test.cpp team_run_test.cpp
  LIBS rapteam::runtime nlohmann_json::nlohmann_json)
target_compile_definitions(cli_tests PRIVATE RAPTEAM_CLI="$<TARGET_FILE:rapteam>"
                           RAPTEAM_WITH_RESCUE=$<BOOL:${RAPTEAM_WITH_RESCUE}>)
add_dependencies(cli_tests rapteam)

# `rapteam proxy` as child processes on loopback, every wait bounded, one test per transport
# (proxy_processes_test.py says which checks run for which; mqtt starts its own Mosquitto and is
# skipped, exit 77, where it is not installed).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
foreach(transport IN ITEMS memory tcp mqtt)
  add_test(NAME proxy.processes.${transport}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/proxy_processes_test.py
                   $<TARGET_FILE:rapteam> ${transport})
  set_tests_properties(proxy.processes.${transport} PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77)
  # The plan test's final state against the simulated run's, without and with 20 % of the frames
  # dropped and 10 % duplicated (--fault-*); across processes over tcp and mqtt.
  add_test(NAME proxy.final_state.${transport}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/proxy_processes_test.py
                   $<TARGET_FILE:rapteam> ${transport} final-state)
  set_tests_properties(proxy.final_state.${transport} PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
endforeach()
# A malformed frame closes only its sender's connection (tcp) or is dropped (mqtt), across
# processes.
foreach(transport IN ITEMS tcp mqtt)
  add_test(NAME proxy.malformed.${transport}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/proxy_processes_test.py
                   $<TARGET_FILE:rapteam> ${transport} malformed)
  set_tests_properties(proxy.malformed.${transport} PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
endforeach()

# `rapteam bench allocate --transport memory,tcp,mqtt` with a small team: every transport's run
# allocates everything and reports its figures (bench_allocate_test.py).
add_test(NAME bench.allocate.transports
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/bench_allocate_test.py
                 $<TARGET_FILE:rapteam>)
set_tests_properties(bench.allocate.transports PROPERTIES TIMEOUT 90)

# `rapteam journal` and `rapteam proxy --journal` (docs/journal.md).
if(TARGET rapteam::journal)
  rapteam_add_test(journal_cli_tests SOURCES journal_command_test.cpp
    LIBS rapteam::journal rapteam::core_sqlite)
  target_compile_definitions(journal_cli_tests PRIVATE RAPTEAM_CLI="$<TARGET_FILE:rapteam>")
  add_dependencies(journal_cli_tests rapteam)
endif()

# The default rescue run's message budget (issue 11): messages per allocated role.
rapteam_add_test(message_budget_tests
  SOURCES message_budget_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(message_budget_tests PRIVATE RAPTEAM_CLI="$<TARGET_FILE:rapteam>"
                           RAPTEAM_WITH_RESCUE=$<BOOL:${RAPTEAM_WITH_RESCUE}>)
add_dependencies(message_budget_tests rapteam)
