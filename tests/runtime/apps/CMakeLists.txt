# The `rapteam` program as a user runs it: exit statuses, option ranges, and `rapteam run` with a
# team of one's own (examples/team-run).
rapteam_add_test(cli_tests
  SOURCES exit_status_test.cpp team_run_test.cpp scaled_executor_test.cpp loopback_ports_test.cpp
          ${PROJECT_SOURCE_DIR}/runtime/apps/scaled_executor.cpp
          ${PROJECT_SOURCE_DIR}/runtime/apps/loopback_ports.cpp
  LIBS rapteam::runtime nlohmann_json::nlohmann_json)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/runtime/apps)
target_compile_definitions(cli_tests PRIVATE RAPTEAM_CLI="$<TARGET_FILE:rapteam>"
                           RAPTEAM_WITH_RESCUE=$<BOOL:${RAPTEAM_WITH_RESCUE}>)
add_dependencies(cli_tests rapteam)

# `rapteam proxy` as child processes on loopback, every wait bounded, one test per transport
# (proxy_processes_test.py says which checks run for which; mqtt starts its own Mosquitto and is
# skipped, exit 77, where it is not installed). The scripts import child_processes.py from their
# folder; PYTHONDONTWRITEBYTECODE keeps its __pycache__ out of the source tree.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
foreach(transport IN ITEMS memory tcp mqtt)
  add_test(NAME proxy.processes.${transport}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/proxy_processes_test.py
                   $<TARGET_FILE:rapteam> ${transport})
  set_tests_properties(proxy.processes.${transport} PROPERTIES TIMEOUT 90 SKIP_RETURN_CODE 77
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  # The plan test's final state against the simulated run's, without and with 20 % of the frames
  # dropped and 10 % duplicated (--fault-*); across processes over tcp and mqtt.
  add_test(NAME proxy.final_state.${transport}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/proxy_processes_test.py
                   $<TARGET_FILE:rapteam> ${transport} final-state)
  set_tests_properties(proxy.final_state.${transport} PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endforeach()
# A malformed frame closes only its sender's connection (tcp) or is dropped (mqtt), across
# processes.
foreach(transport IN ITEMS tcp mqtt)
  add_test(NAME proxy.malformed.${transport}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/proxy_processes_test.py
                   $<TARGET_FILE:rapteam> ${transport} malformed)
  set_tests_properties(proxy.malformed.${transport} PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endforeach()

# `rapteam run --processes` of the default scenario, 20 steps, the simulator and every proxy in a
# process of its own, over tcp and mqtt: a stored run of 20 steps with sane figures; and SIGTERM
# stops every process of a run (run_processes_test.py).
if(RAPTEAM_WITH_RESCUE)
  foreach(transport IN ITEMS tcp mqtt)
    add_test(NAME rescue.processes.${transport}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run_processes_test.py
                     $<TARGET_FILE:rapteam> ${transport})
    set_tests_properties(rescue.processes.${transport} PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
  endforeach()
  add_test(NAME rescue.processes.sigterm_stops_every_process
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run_processes_test.py
                   $<TARGET_FILE:rapteam> tcp stop)
  set_tests_properties(rescue.processes.sigterm_stops_every_process PROPERTIES TIMEOUT 60)
endif()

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
  # 20 proxies in processes of their own, each on its journal, allocate 20 roles while one is
  # killed with SIGKILL 10 times and started again on its journal (proxy_kill_test.py).
  foreach(transport IN ITEMS tcp mqtt)
    add_test(NAME proxy.sigkill_x10.${transport}
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/proxy_kill_test.py
                     $<TARGET_FILE:rapteam> ${transport})
    set_tests_properties(proxy.sigkill_x10.${transport} PROPERTIES
      TIMEOUT 120 SKIP_RETURN_CODE 77 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()

# The default rescue run's message budget (issue 11): messages per allocated role.
rapteam_add_test(message_budget_tests
  SOURCES message_budget_test.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(message_budget_tests PRIVATE RAPTEAM_CLI="$<TARGET_FILE:rapteam>"
                           RAPTEAM_WITH_RESCUE=$<BOOL:${RAPTEAM_WITH_RESCUE}>)
add_dependencies(message_budget_tests rapteam)

# The RAP protocol (interfaces/rap-protocol.md): the Python client's own tests (a scripted server),
# and the client against `rapteam proxy` on loopback, one CTest per case (every wait bounded).
set(rap_client_dir ${PROJECT_SOURCE_DIR}/interfaces/clients/python)
add_test(NAME rap_client.python COMMAND Python3::Interpreter -m unittest tests.test_client
         WORKING_DIRECTORY ${rap_client_dir})
foreach(case IN ITEMS
        a_brigade_goes_through_offer_accept_progress_and_done
        a_rap_with_a_wrong_key_is_refused_and_logged_without_the_key
        a_second_connection_for_one_rap_is_refused_and_the_first_goes_on
        a_malformed_line_is_answered_by_a_disconnect_and_nothing_else
        a_mistake_that_is_json_is_an_error_reply_and_the_connection_stays
        a_rap_that_reconnects_within_the_grace_period_keeps_its_role
        a_rap_that_does_not_come_back_within_the_grace_period_is_replaced
        a_brigade_over_websocket_goes_through_offer_accept_progress_and_done)
  add_test(NAME rap_protocol.${case}
           COMMAND Python3::Interpreter -m unittest tests.test_proxy.AgainstAProxy.test_${case}
           WORKING_DIRECTORY ${rap_client_dir})
  set_tests_properties(rap_protocol.${case} PROPERTIES
    TIMEOUT 60 ENVIRONMENT "RAPTEAM_CLI=$<TARGET_FILE:rapteam>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
add_test(NAME rap_protocol.example_exchange
         COMMAND Python3::Interpreter -m unittest
                 tests.test_proxy.TheDocumentsExampleExchange.test_the_example_exchange_replays_verbatim
         WORKING_DIRECTORY ${rap_client_dir})
set_tests_properties(rap_protocol.example_exchange PROPERTIES
  TIMEOUT 60 ENVIRONMENT "RAPTEAM_CLI=$<TARGET_FILE:rapteam>;PYTHONDONTWRITEBYTECODE=1")
# The C++ client's example brigade against a proxy, to the end of its plan.
if(TARGET remote_rap_brigade)
  add_test(NAME rap_client.cpp_example
           COMMAND Python3::Interpreter -m unittest
                   tests.test_proxy.TheCppClientExample.test_the_cpp_brigade_fights_the_fire_to_the_end
           WORKING_DIRECTORY ${rap_client_dir})
  set_tests_properties(rap_client.cpp_example PROPERTIES TIMEOUT 60 ENVIRONMENT
    "RAPTEAM_CLI=$<TARGET_FILE:rapteam>;RAP_CPP_BRIGADE=$<TARGET_FILE:remote_rap_brigade>;PYTHONDONTWRITEBYTECODE=1")
endif()
set_tests_properties(rap_client.python PROPERTIES TIMEOUT 60
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
