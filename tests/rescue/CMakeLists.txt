# Tests of rapteam::rescue_sim, the simulated city: one program, one file per behaviour.
rapteam_add_test(rapteam_rescue_sim_tests
  SOURCES
    road_graph_test.cpp
    scenario_test.cpp
    city_test.cpp
    fire_model_test.cpp
    water_test.cpp
    movement_test.cpp
    rescue_test.cpp
    breakdown_test.cpp
    observation_test.cpp
    score_test.cpp
    determinism_test.cpp
    svg_test.cpp
  LIBS rapteam::rescue_sim XercesC::XercesC)

# Tests of rapteam::rescue_team, the team of proxies on the simulated city: scenario files, the
# capability model, the fire chief, scenario runs and the store.
rapteam_add_test(rapteam_rescue_team_tests
  SOURCES
    scenario_file_test.cpp
    capability_model_test.cpp
    team_scenario_test.cpp
    brigade_water_test.cpp
    city_camera_test.cpp
    chief_test.cpp
    run_store_test.cpp
    run_record_test.cpp
    experiment_svg_test.cpp
    run_store_faults_test.cpp
    team_roster_test.cpp
    seed_experiment_test.cpp
  LIBS rapteam::rescue_team rapteam::core_sqlite Threads::Threads)

# The rescue commands as a user runs them: the built binary and what it prints.
rapteam_add_test(rescue_command_tests SOURCES rescue_command_test.cpp)
target_compile_definitions(rescue_command_tests PRIVATE RAPTEAM_CLI="$<TARGET_FILE:rapteam>")
add_dependencies(rescue_command_tests rapteam)

# The scenario loader's fuzz target; in ordinary builds CTest replays its corpus.
rapteam_add_fuzz_target(fuzz_scenario_loader
  SOURCES fuzz_scenario_loader.cpp
  LIBS rapteam::rescue_team
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/scenario)

# The scenario loader's numbers: lines of (attribute, value) written into a well-formed scenario.
rapteam_add_fuzz_target(fuzz_scenario_numbers
  SOURCES fuzz_scenario_numbers.cpp
  LIBS rapteam::rescue_team
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/scenario-numbers)

# `rapteam run` as a user runs it, with its store held by another program.
rapteam_add_test(rapteam_run_command_tests
  SOURCES run_command_store_test.cpp
  LIBS rapteam::rescue_team rapteam::core_sqlite)
target_compile_definitions(rapteam_run_command_tests PRIVATE RAPTEAM_CLI="$<TARGET_FILE:rapteam>")
add_dependencies(rapteam_run_command_tests rapteam)
