# examples/sharecam: one pan-tilt-zoom camera shared by simulated users, motion sensors and the
# team, with the bursty traffic of seed 002's field tests (docs/frame-selection.md, "sharecam").
# CTest runs it once as a smoke test.
add_executable(rapteam_example_sharecam sharecam.cpp)
target_link_libraries(rapteam_example_sharecam PRIVATE rapteam::camera_adapter rapteam::runtime)
target_compile_definitions(rapteam_example_sharecam PRIVATE SHARECAM_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
rapteam_set_compile_options(rapteam_example_sharecam)
if(RAPTEAM_BUILD_TESTS)
  add_test(NAME example.sharecam COMMAND rapteam_example_sharecam ${CMAKE_CURRENT_BINARY_DIR}/out 60)
  set_tests_properties(example.sharecam PROPERTIES
    PASS_REGULAR_EXPRESSION "sharecam: PASS" FAIL_REGULAR_EXPRESSION "sharecam: FAIL"
    TIMEOUT 120 LABELS example)
  # Its plans and roster agree (the camera adapters are registered in every build with camera).
  add_test(NAME shipped-files.example-sharecam
           COMMAND rapteam validate ${CMAKE_CURRENT_SOURCE_DIR}/sharecam.xml
                   ${CMAKE_CURRENT_SOURCE_DIR}/sharecam-roster.xml)
endif()
