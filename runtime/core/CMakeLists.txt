# Layer core: the vocabulary every other layer speaks. The interfaces (messages, transport,
# executor, RAP adapter, log sink), located diagnostics and results, and the helpers that would
# otherwise be written again in each component.
rapteam_add_library(rapteam_core ALIAS rapteam::core INSTALL SOURCES
  source_location.cpp
  diagnostic.cpp
  parameters.cpp
  did_you_mean.cpp
  input_file.cpp
  process_heap.cpp
  secret_compare.cpp
  secret_file.cpp
  xml_escape.cpp)
target_link_libraries(rapteam_core PUBLIC rapteam::interfaces PRIVATE fmt::fmt)

# rapteam::core_sqlite: the stores' SQLite wrapper, only where a component keeps a store.
if(RAPTEAM_WITH_SQLITE)
  add_subdirectory(sqlite)
endif()

# rapteam::core_json: the checked JSON reader of the components that take JSON input.
add_subdirectory(json)
