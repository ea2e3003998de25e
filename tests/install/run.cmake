# Installs the build tree into a fresh prefix, then configures, builds and runs the consumer
# project against it, as an adapter author would. Run by CTest (tests/install/CMakeLists.txt).
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE result OUTPUT_QUIET)
if(result)
  message(FATAL_ERROR "cmake --install failed: ${result}")
endif()
# The proxy's insides are not public API: the Semantics and ProxyState headers stay internal.
foreach(internal semantics.hpp proxy_state.hpp)
  if(EXISTS "${WORK_DIR}/prefix/include/rapteam/semantics/${internal}")
    message(FATAL_ERROR "the internal header rapteam/semantics/${internal} was installed")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${CONSUMER_DIR}" -B "${WORK_DIR}/build" -G Ninja
                        "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" -DCMAKE_BUILD_TYPE=Release
                        "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
                RESULT_VARIABLE result)
if(result)
  message(FATAL_ERROR "configuring the consumer against the installed rapteam failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" RESULT_VARIABLE result)
if(result)
  message(FATAL_ERROR "building the consumer failed")
endif()
# PROGRAMS: what the consumer project built and must run successfully (default: consumer).
if(NOT PROGRAMS)
  set(PROGRAMS consumer)
endif()
string(REPLACE "," ";" PROGRAMS "${PROGRAMS}")
foreach(program IN LISTS PROGRAMS)
  execute_process(COMMAND "${WORK_DIR}/build/${program}" RESULT_VARIABLE result)
  if(result)
    message(FATAL_ERROR "${program} ran but failed: ${result}")
  endif()
endforeach()
# Every installed header directory comes with its library: the rescue team's headers (installed
# with rescue_sim's, which share include/) need rapteam::rescue_team, which the consumer project
# (tests/install/consumer, the default PROGRAMS) links.
if(PROGRAMS STREQUAL "consumer" AND EXISTS "${WORK_DIR}/prefix/include/rapteam/rescue_team")
  if(NOT EXISTS "${WORK_DIR}/build/rescue_consumer")
    message(FATAL_ERROR "rapteam/rescue_team headers are installed, but the package gives no "
                        "rapteam::rescue_team to build against them")
  endif()
  execute_process(COMMAND "${WORK_DIR}/build/rescue_consumer" RESULT_VARIABLE result)
  if(result)
    message(FATAL_ERROR "the rescue consumer ran but failed: ${result}")
  endif()
endif()
