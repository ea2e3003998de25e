# The proxy's journal (issue 14): its SQLite file, refusals, inspect and check, and crash recovery
# on the simulated clock.
if(TARGET rapteam::journal)
  rapteam_add_test(journal_tests
    SOURCES crash_team.cpp delivery_test.cpp journal_test.cpp recovery_test.cpp
    LIBS rapteam::journal rapteam::testing rapteam::core_sqlite)
endif()
