# rapteam::testing: the GoogleTest fixture for plan authors (rapteam/testing.hpp).
add_library(rapteam_testing INTERFACE)
add_library(rapteam::testing ALIAS rapteam_testing)
target_include_directories(rapteam_testing INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rapteam_testing INTERFACE rapteam::harness)
set_target_properties(rapteam_testing PROPERTIES EXPORT_NAME testing)
set_property(GLOBAL APPEND PROPERTY RAPTEAM_INSTALLED_TARGETS rapteam_testing)
