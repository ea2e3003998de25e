# Examples, numbered in the order a newcomer should read them. Each is one file with a comment at
# the top saying what it teaches.
add_executable(01_fight_fire 01_fight_fire.cpp)
target_link_libraries(01_fight_fire PRIVATE rapteam::runtime)
target_compile_definitions(01_fight_fire PRIVATE RAPTEAM_PLANS_DIR="${PROJECT_SOURCE_DIR}/plans/rescue")
rapteam_set_compile_options(01_fight_fire)
if(RAPTEAM_BUILD_TESTS)
  add_test(NAME example.01_fight_fire COMMAND 01_fight_fire)
  set_tests_properties(example.01_fight_fire PROPERTIES
    PASS_REGULAR_EXPRESSION "every plan ended: yes" TIMEOUT 60)
endif()
if(RAPTEAM_WITH_SDV)
  add_subdirectory(tele-actor)
endif()
if(RAPTEAM_WITH_CAMERA)
  add_subdirectory(sharecam)
endif()
