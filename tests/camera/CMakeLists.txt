# Tests of rapteam::camera and `rapteam frame`.
rapteam_add_test(camera_tests
  SOURCES
    geometry_test.cpp
    lattice_test.cpp
    layer_satisfaction_test.cpp
    frame_selection_test.cpp
    soundness_test.cpp
    frame_json_test.cpp
    workload_test.cpp
    frame_store_test.cpp
    svg_test.cpp
    golden_frame_test.cpp
    search_threads_test.cpp
    search_bounds_test.cpp
  LIBS rapteam::camera nlohmann_json::nlohmann_json SQLite::SQLite3)

rapteam_add_test(camera_cli_tests
  SOURCES frame_command_test.cpp
  LIBS rapteam_camera_cli nlohmann_json::nlohmann_json)

rapteam_add_fuzz_target(fuzz_frame_json
  SOURCES fuzz_frame_json.cpp
  LIBS rapteam::camera
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/frame_json)

# The camera director and camera RAP adapters (rapteam::camera_adapter): call by call against a
# recording context, from roster entries, with a store, and in a team.
rapteam_add_test(camera_adapter_tests
  SOURCES
    director_test.cpp
    director_roster_test.cpp
    director_team_test.cpp
  LIBS rapteam::camera_adapter rapteam::testing)
