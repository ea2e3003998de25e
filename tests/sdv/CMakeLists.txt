# tests/sdv: spatial dynamic voting (adapters/sdv). Answers are derived by hand or computed
# independently in the tests (closed-form normal integrals, brute-force integration, sorting).
rapteam_add_test(rapteam_sdv_tests
  SOURCES
    ensemble_test.cpp
    threshold_test.cpp
    labelling_test.cpp
    consensus_test.cpp
    leadership_test.cpp
    voting_session_test.cpp
    store_test.cpp
    json_format_test.cpp
    svg_test.cpp
    crowd_abandon_test.cpp
    golden_analysis_test.cpp
    request_bounds_test.cpp
  LIBS rapteam::sdv SQLite::SQLite3)

rapteam_add_test(rapteam_sdv_command_tests
  SOURCES sdv_command_test.cpp
  LIBS rapteam_sdv_cli rapteam::sdv)

# The JSON input parser, fuzzed; its corpus replays under CTest in every build.
rapteam_add_fuzz_target(rapteam_sdv_request_fuzz
  SOURCES fuzz_analysis_request.cpp
  LIBS rapteam::sdv
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# The crowd RAP adapter (rapteam::sdv_adapter): call by call against a recording context, in a team
# of proxies on the simulated clock, its roster parameters, decisions and simulated voters.
rapteam_add_test(rapteam_sdv_adapter_tests
  SOURCES
    decision_test.cpp
    crowd_rap_test.cpp
    crowd_rap_team_test.cpp
    roster_options_test.cpp
    simulated_crowd_test.cpp
  LIBS rapteam::sdv_adapter rapteam::testing)
