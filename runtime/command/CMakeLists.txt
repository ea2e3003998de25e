# rapteam::command: what a component's subcommands of `rapteam` may use (CLI11, the exit-status
# convention, the document types `rapteam validate` delegates). It sits above the harness so that
# adapters' command libraries depend on it, and never on the program in runtime/apps/.
add_library(rapteam_command INTERFACE)
add_library(rapteam::command ALIAS rapteam_command)
target_include_directories(rapteam_command INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rapteam_command INTERFACE rapteam::core CLI11::CLI11)
