# Helpers that every rapteam target uses, so that warnings, sanitizers and the language standard
# are set in one place.

# rapteam_set_compile_options(<target>): warnings for our own code, C++20, optional sanitizers.
function(rapteam_set_compile_options target)
  get_target_property(kind ${target} TYPE)
  if(kind STREQUAL "INTERFACE_LIBRARY")
    target_compile_features(${target} INTERFACE cxx_std_20)
    return()
  endif()
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual
                                           # Designated initializers leave members to their
                                           # defaults on purpose; GCC 12 would warn.
                                           -Wno-missing-field-initializers)
  if(RAPTEAM_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(RAPTEAM_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(RAPTEAM_SANITIZE_THREAD)
    # GCC 12 warns (-Wtsan), at every instantiation, that ThreadSanitizer does not model
    # std::atomic_thread_fence, which Boost.Asio's handler blocks use. The warning is about the
    # tool and Asio's headers, never our code (which has no fences), and would fail a -Werror
    # build; TSan still sees the mutexes and atomics Asio's queues synchronise with.
    target_compile_options(${target} PRIVATE -fsanitize=thread -Wno-tsan)
    target_link_options(${target} PRIVATE -fsanitize=thread)
  endif()
endfunction()

# rapteam_add_library(<name> ALIAS <alias> [INSTALL] SOURCES ... ): a static library with its
# public headers under include/ next to its CMakeLists.txt. INSTALL puts it, and its headers, in
# the installed CMake package.
function(rapteam_add_library name)
  cmake_parse_arguments(ARG "INSTALL" "ALIAS" "SOURCES" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  add_library(${ARG_ALIAS} ALIAS ${name})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  string(REGEX REPLACE "^rapteam::" "" export_name "${ARG_ALIAS}")
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name})
  rapteam_set_compile_options(${name})
  if(ARG_INSTALL)
    set_property(GLOBAL APPEND PROPERTY RAPTEAM_INSTALLED_TARGETS ${name})
  endif()
endfunction()

# rapteam_add_test(<name> SOURCES ... LIBS ...): a GoogleTest program whose tests CTest discovers.
function(rapteam_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  rapteam_set_compile_options(${name})
  # Tests find the repository's plans and fixtures through this definition, not the environment.
  target_compile_definitions(${name} PRIVATE RAPTEAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# rapteam_add_benchmark(<name> SOURCES ... LIBS ...): a Google Benchmark program.
function(rapteam_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
  rapteam_set_compile_options(${name})
endfunction()

option(RAPTEAM_FUZZ "Link fuzz targets against libFuzzer (clang only)" OFF)

# rapteam_add_fuzz_target(<name> SOURCES ... LIBS ... CORPUS <dir>): a parser fuzz target. The
# sources define LLVMFuzzerTestOneInput. In an ordinary build it is linked with a replay main and
# CTest runs it over the corpus directory (a regression test of every input ever found); with
# RAPTEAM_FUZZ=ON and clang it is a libFuzzer binary.
function(rapteam_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "CORPUS" "SOURCES;LIBS" ${ARGN})
  if(RAPTEAM_FUZZ)
    add_executable(${name} ${ARG_SOURCES})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/fuzz/replay_main.cpp)
    add_test(NAME ${name}.corpus COMMAND ${name} ${ARG_CORPUS})
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  rapteam_set_compile_options(${name})
  # Every fuzz target is listed for `make fuzz` (scripts/run-fuzz.sh): one file per target with
  # its binary and its corpus, and one target, rapteam_fuzz_targets, that builds them all.
  file(GENERATE OUTPUT "${CMAKE_BINARY_DIR}/fuzz-targets/${name}.txt"
       CONTENT "$<TARGET_FILE:${name}>\n${ARG_CORPUS}\n")
  if(NOT TARGET rapteam_fuzz_targets)
    add_custom_target(rapteam_fuzz_targets)
  endif()
  add_dependencies(rapteam_fuzz_targets ${name})
endfunction()

# rapteam_embed_text(<target> FILE <file> FUNCTION <name> NAMESPACE <ns>): compiles the bytes of
# <file> into <target> as `std::string_view <ns>::<name>()`, regenerated whenever the file changes.
# This is how schemas and plans ship inside libraries: nothing is looked up on disk at run time.
set(RAPTEAM_EMBED_SCRIPT "${CMAKE_CURRENT_LIST_DIR}/embed_text.cmake" CACHE INTERNAL "")
function(rapteam_embed_text target)
  cmake_parse_arguments(ARG "" "FILE;FUNCTION;NAMESPACE" "" ${ARGN})
  get_filename_component(input "${ARG_FILE}" ABSOLUTE)
  set(output "${CMAKE_CURRENT_BINARY_DIR}/embedded/${ARG_FUNCTION}.cpp")
  add_custom_command(
    OUTPUT "${output}"
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DFUNCTION=${ARG_FUNCTION}
            -DNAMESPACE=${ARG_NAMESPACE} -P "${RAPTEAM_EMBED_SCRIPT}"
    DEPENDS "${input}" "${RAPTEAM_EMBED_SCRIPT}"
    COMMENT "Embedding ${ARG_FILE}"
    VERBATIM)
  # The target may live in another directory, where this custom command's rule is not visible:
  # a custom target here runs it, and the library waits for that.
  add_custom_target(${target}_embed_${ARG_FUNCTION} DEPENDS "${output}")
  add_dependencies(${target} ${target}_embed_${ARG_FUNCTION})
  target_sources(${target} PRIVATE "${output}")
endfunction()

# rapteam_add_component_subdirectories(): adds the folders sdv/, camera/ and rescue/ of the current
# directory for each component this build has (RAPTEAM_WITH_SDV, _CAMERA, _RESCUE), in that order:
# the same choice for adapters/, tests/ and bench/.
function(rapteam_add_component_subdirectories)
  foreach(component IN ITEMS sdv camera rescue)
    string(TOUPPER ${component} upper)
    if(RAPTEAM_WITH_${upper})
      add_subdirectory(${component})
    endif()
  endforeach()
endfunction()
