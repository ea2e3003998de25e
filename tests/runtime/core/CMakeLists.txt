# The core layer (runtime/core/): the helpers every component shares.
rapteam_add_test(core_tests
  SOURCES xml_escape_test.cpp did_you_mean_test.cpp sort_diagnostics_test.cpp lifetime_test.cpp
          secret_file_test.cpp
  LIBS rapteam::core)

# The stores' SQLite wrapper (runtime/core/sqlite/), built with any component that keeps a store.
if(RAPTEAM_WITH_SQLITE)
  rapteam_add_test(core_sqlite_tests SOURCES sqlite_test.cpp LIBS rapteam::core_sqlite)
endif()

# The checked JSON reader (runtime/core/json/).
rapteam_add_test(core_json_tests SOURCES json_test.cpp LIBS rapteam::core_json)
