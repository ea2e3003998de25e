rapteam_add_test(top_tests
  SOURCES
    roster_model_test.cpp
    plan_loader_test.cpp
    plan_errors_test.cpp
    plan_malformed_test.cpp
    roster_loader_test.cpp
    roster_check_test.cpp
    document_kind_test.cpp
  LIBS rapteam::runtime)

# `rapteam validate` as a user runs it: the built binary, its exit codes and its output.
rapteam_add_test(validate_command_tests
  SOURCES validate_command_test.cpp
  LIBS rapteam::runtime)
target_compile_definitions(validate_command_tests PRIVATE RAPTEAM_CLI="$<TARGET_FILE:rapteam>"
                           RAPTEAM_WITH_RESCUE=$<BOOL:${RAPTEAM_WITH_RESCUE}>)
add_dependencies(validate_command_tests rapteam)
if(RAPTEAM_WITH_SDV AND RAPTEAM_WITH_CAMERA)
  # Rosters naming sdv.crowd and camera.director, checked against those components' manifests.
  target_compile_definitions(validate_command_tests PRIVATE RAPTEAM_TEST_COMPONENT_ADAPTERS=1)
endif()

# Fuzz targets for the two loaders; in ordinary builds CTest replays their corpora.
rapteam_add_fuzz_target(fuzz_plan_loader
  SOURCES fuzz_plan_loader.cpp
  LIBS rapteam::runtime
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/plans)
rapteam_add_fuzz_target(fuzz_roster_loader
  SOURCES fuzz_roster_loader.cpp
  LIBS rapteam::runtime
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/roster)
