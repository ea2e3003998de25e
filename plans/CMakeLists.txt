# The XML schemas (installed for editors and for adapter authors) and the shipped team plans.
install(DIRECTORY schema/ DESTINATION ${RAPTEAM_SCHEMA_INSTALL_DIR} FILES_MATCHING PATTERN "*.xsd")

# The declarative plan tests of plans/rescue/tests/, each file a CTest test run by `rapteam test`.
if(RAPTEAM_BUILD_TESTS)
  file(GLOB plan_test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rescue/tests/*.tests.xml)
  foreach(file IN LISTS plan_test_files)
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME plan-tests.${name} COMMAND rapteam test ${file})
  endforeach()
endif()

# The shipped files agree with each other (issue 9, item 19): each roster/plan set the project
# ships is validated together, as a user would (`rapteam validate`; exit status 0 or the test
# fails with every FILE:LINE:COL error in its output).
if(RAPTEAM_BUILD_TESTS)
  set(rescue ${CMAKE_CURRENT_SOURCE_DIR}/rescue)
  # The test teams of the declarative plan tests: each plan-test file with the roster and plans it
  # names, and each test roster with its plans.
  add_test(NAME shipped-files.plan-tests
           COMMAND rapteam validate ${plan_test_files} ${rescue}/tests/team.xml
                   ${rescue}/tests/plans.xml)
  add_test(NAME shipped-files.plan-tests-with-people
           COMMAND rapteam validate ${rescue}/tests/team-with-people.xml
                   ${rescue}/tests/people-plans.xml)
  if(RAPTEAM_WITH_RESCUE)
    # The rescue team: every plan of plans/rescue/ against its roster (whose RAPs use the rescue,
    # sdv and camera adapters), and the scenario files.
    file(GLOB rescue_files CONFIGURE_DEPENDS ${rescue}/*.xml ${rescue}/scenarios/*.xml)
    add_test(NAME shipped-files.rescue COMMAND rapteam validate ${rescue_files})
  endif()
endif()
