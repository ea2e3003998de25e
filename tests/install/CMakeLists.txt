# cmake --install, then an outside project that does find_package(rapteam) and links
# rapteam::runtime. Sanitizer builds pass their flags on, so the consumer links the same runtime.
set(consumer_flags "")
if(RAPTEAM_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install.find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DCXX_FLAGS=${consumer_flags}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
set_tests_properties(install.find_package PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

# The worked example of docs/writing-an-adapter.md (examples/adapter), an adapter author's whole
# project: built against the installed package, its in-process run and its GoogleTest test run.
add_test(NAME install.adapter_example
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/adapter-example
                 -DCONSUMER_DIR=${PROJECT_SOURCE_DIR}/examples/adapter
                 -DCXX_FLAGS=${consumer_flags}
                 -DPROGRAMS=run_team,warehouse_robot_test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run.cmake)
set_tests_properties(install.adapter_example PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
