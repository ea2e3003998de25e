cmake_minimum_required(VERSION 3.25)
project(rapteam VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "A C++20 runtime for teams of robots, agents and people")

# Build options share one prefix. Nothing here hard-codes a build type or a standard flag: the
# standard is a compile feature of each target, the build type comes from the presets.
option(RAPTEAM_BUILD_TESTS "Build the test suite" ON)
option(RAPTEAM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RAPTEAM_BUILD_EXAMPLES "Build the examples" ON)
option(RAPTEAM_WARNINGS_AS_ERRORS "Turn warnings in our code into errors" OFF)
option(RAPTEAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RAPTEAM_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
# The optional components. Each finds its own dependencies; with all three off the runtime, the
# harness and the `rapteam validate`, `test` and `bench` commands still build, test and install.
option(RAPTEAM_WITH_SDV "Build spatial dynamic voting (adapters/sdv)" ON)
option(RAPTEAM_WITH_CAMERA "Build camera frame selection (adapters/camera)" ON)
option(RAPTEAM_WITH_RESCUE "Build the disaster-rescue domain (adapters/rescue; needs SDV and CAMERA)"
       ON)
if(RAPTEAM_WITH_RESCUE AND NOT (RAPTEAM_WITH_SDV AND RAPTEAM_WITH_CAMERA))
  message(FATAL_ERROR "RAPTEAM_WITH_RESCUE composes the sdv and camera components: turn on "
                      "RAPTEAM_WITH_SDV and RAPTEAM_WITH_CAMERA, or turn RAPTEAM_WITH_RESCUE off")
endif()
# The SQLite wrapper of the core layer (rapteam::core_sqlite) is built for the components that keep
# a store, and only then is SQLite needed.
if(RAPTEAM_WITH_SDV OR RAPTEAM_WITH_CAMERA OR RAPTEAM_WITH_RESCUE)
  set(RAPTEAM_WITH_SQLITE ON)
else()
  set(RAPTEAM_WITH_SQLITE OFF)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(RapteamTargets)
include(EmbedWebAssets)

# What the runtime itself needs; each component finds the rest (adapters/*/CMakeLists.txt).
find_package(XercesC 3.2 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)

# CTest must be on before any folder adds a test (plans/ adds the declarative plan tests).
if(RAPTEAM_BUILD_TESTS)
  enable_testing()
endif()

# Where the installed schemas live.
set(RAPTEAM_SCHEMA_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/rapteam/schema")

add_subdirectory(interfaces)
add_subdirectory(runtime)
add_subdirectory(plans)
add_subdirectory(adapters)
# The command-line tool gathers the commands of every component, so it comes after them.
add_subdirectory(runtime/apps)

if(RAPTEAM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(RAPTEAM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(RAPTEAM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

include(RapteamInstall)
