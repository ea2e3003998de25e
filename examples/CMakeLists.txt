# Examples, numbered in the order a newcomer should read them. Each is one file with a comment at
# the top saying what it teaches.
add_executable(01_fight_fire 01_fight_fire.cpp)
target_link_libraries(01_fight_fire PRIVATE rapteam::runtime)
target_compile_definitions(01_fight_fire PRIVATE RAPTEAM_PLANS_DIR="${PROJECT_SOURCE_DIR}/plans/rescue"
  RAPTEAM_EXAMPLE_ROSTER="${CMAKE_CURRENT_SOURCE_DIR}/01_fight_fire_roster.xml")
rapteam_set_compile_options(01_fight_fire)
if(RAPTEAM_BUILD_TESTS)
  add_test(NAME example.01_fight_fire COMMAND 01_fight_fire)
  set_tests_properties(example.01_fight_fire PROPERTIES
    PASS_REGULAR_EXPRESSION "every plan ended: yes" TIMEOUT 60)
  if(RAPTEAM_WITH_RESCUE)
    # Its plan and roster agree (the roster names the rescue adapters, registered with rescue).
    add_test(NAME shipped-files.example-01_fight_fire
             COMMAND rapteam validate ${PROJECT_SOURCE_DIR}/plans/rescue/fight-fire.xml
                     ${CMAKE_CURRENT_SOURCE_DIR}/01_fight_fire_roster.xml)
  endif()
endif()
add_subdirectory(remote-rap)
if(RAPTEAM_WITH_SDV)
  add_subdirectory(tele-actor)
endif()
if(RAPTEAM_WITH_CAMERA)
  add_subdirectory(sharecam)
endif()
