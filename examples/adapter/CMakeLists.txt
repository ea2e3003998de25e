# An adapter author's own project (docs/writing-an-adapter.md): built against the installed
# rapteam package, never against its source tree.
#
#   cmake -S examples/adapter -B build/adapter -DCMAKE_PREFIX_PATH=<rapteam install prefix>
#   cmake --build build/adapter && build/adapter/run_team && build/adapter/warehouse_robot_test
cmake_minimum_required(VERSION 3.25)
project(warehouse_adapter LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rapteam 0.1 REQUIRED)

# The adapter: a library of its own, so that the program and the test use the same code.
add_library(warehouse_robot STATIC warehouse_robot.cpp)
target_link_libraries(warehouse_robot PUBLIC rapteam::runtime)

# Running the team in-process.
add_executable(run_team run_team.cpp)
target_link_libraries(run_team PRIVATE warehouse_robot)
target_compile_definitions(run_team PRIVATE EXAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# Testing it with the C++ fixture (rapteam::testing needs GoogleTest).
find_package(GTest REQUIRED)
add_executable(warehouse_robot_test warehouse_robot_test.cpp)
target_link_libraries(warehouse_robot_test PRIVATE warehouse_robot rapteam::testing GTest::gtest_main)
