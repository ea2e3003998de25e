# The runtime, one CMake target per layer (docs/architecture.md, "Layers"). Each layer links only
# the layers below it, and each has its own include/ folder, so a header of a higher layer cannot
# even be found from a lower one; the CTest check `layers.includes` enforces the same rule over
# every source of the project.
#
#   core -> xml -> top -> semantics -> proxy -> net -> journal, harness -> command
#
# rapteam::runtime is what a deployment links: core to proxy, without the test harness.
add_subdirectory(core)
add_subdirectory(xml)
add_subdirectory(top)
add_subdirectory(semantics)
add_subdirectory(proxy)
add_subdirectory(net)
# The proxy's journal keeps a SQLite file: built where the SQLite wrapper is (RAPTEAM_WITH_SQLITE).
if(RAPTEAM_WITH_SQLITE)
  add_subdirectory(journal)
endif()
add_subdirectory(web)

add_library(rapteam_runtime INTERFACE)
add_library(rapteam::runtime ALIAS rapteam_runtime)
target_link_libraries(rapteam_runtime INTERFACE rapteam::proxy)
set_target_properties(rapteam_runtime PROPERTIES EXPORT_NAME runtime)
set_property(GLOBAL APPEND PROPERTY RAPTEAM_INSTALLED_TARGETS rapteam_runtime)

add_subdirectory(harness)
add_subdirectory(testing)
add_subdirectory(command)
