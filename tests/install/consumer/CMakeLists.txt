# An adapter author's own project: it finds the installed rapteam and links rapteam::runtime.
cmake_minimum_required(VERSION 3.25)
project(rapteam_consumer LANGUAGES CXX)
find_package(rapteam 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE rapteam::runtime)
target_compile_definitions(consumer PRIVATE SCHEMA_DIR="${RAPTEAM_SCHEMA_DIR}")
# A package built with the rescue component also gives rapteam::rescue_team (whose headers it
# installs) and the scenario schema.
if(RAPTEAM_WITH_RESCUE)
  add_executable(rescue_consumer rescue_consumer.cpp)
  target_link_libraries(rescue_consumer PRIVATE rapteam::rescue_team)
  target_compile_definitions(rescue_consumer PRIVATE SCHEMA_DIR="${RAPTEAM_SCHEMA_DIR}")
endif()
