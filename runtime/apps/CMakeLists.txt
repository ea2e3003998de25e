# The `rapteam` program: the composition root. It gathers the runtime's own commands (validate,
# test, bench) and those of every component this build has; no library depends on this folder.
add_executable(rapteam
  main.cpp
  exit_status.cpp
  run_team_command.cpp
  validate_command.cpp
  adapters_command.cpp
  test_command.cpp
  bench_command.cpp
  network_allocation.cpp
  proxy_command.cpp
  proxy_journal.cpp
  proxy_network.cpp
  proxy_team_view.cpp
  keys_command.cpp
  scaled_executor.cpp)
target_link_libraries(rapteam PRIVATE rapteam::command rapteam::harness rapteam::net
                                      rapteam::net_tcp rapteam::net_mqtt rapteam::net_remote
                                      rapteam::net_mqtt_testing rapteam::web fmt::fmt
                                      nlohmann_json::nlohmann_json)
target_compile_definitions(rapteam PRIVATE RAPTEAM_VERSION="${PROJECT_VERSION}")
# The proxy's journal (rapteam journal, rapteam proxy --journal) where SQLite is built.
if(TARGET rapteam::journal)
  target_sources(rapteam PRIVATE journal_command.cpp)
  target_link_libraries(rapteam PRIVATE rapteam::journal)
  target_compile_definitions(rapteam PRIVATE RAPTEAM_WITH_JOURNAL=1)
endif()
foreach(component IN ITEMS sdv camera rescue)
  string(TOUPPER ${component} upper)
  if(RAPTEAM_WITH_${upper})
    target_link_libraries(rapteam PRIVATE rapteam_${component}_cli)
    # The component's adapters, registered by main.cpp (rescue_team for rescue).
    if(component STREQUAL "rescue")
      # and the team as many processes: `rapteam sim`, `rapteam run --processes`.
      target_sources(rapteam PRIVATE sim_command.cpp run_processes.cpp loopback_ports.cpp)
      target_link_libraries(rapteam PRIVATE rapteam_rescue_team rapteam_rescue_remote)
    else()
      target_link_libraries(rapteam PRIVATE rapteam_${component}_adapter)
    endif()
    target_compile_definitions(rapteam PRIVATE RAPTEAM_WITH_${upper}=1)
    if(component STREQUAL "sdv")
      target_sources(rapteam PRIVATE proxy_crowd_page.cpp)  # rapteam proxy --crowd-web-port
    endif()
  endif()
endforeach()
rapteam_set_compile_options(rapteam)
install(TARGETS rapteam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
