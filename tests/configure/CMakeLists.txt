# The build's options: the project configures with the examples, tests and benchmarks all off
# (as the tsan preset turns examples off). Until 2026-12-18 it did not: the RAP protocol's C++
# client, which rapteam itself links, was defined only under examples/. Configuring only.
add_test(NAME configure.without_examples_tests_or_benchmarks
         COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR}
                 -B ${CMAKE_CURRENT_BINARY_DIR}/without-examples -G ${CMAKE_GENERATOR}
                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DRAPTEAM_BUILD_EXAMPLES=OFF -DRAPTEAM_BUILD_TESTS=OFF
                 -DRAPTEAM_BUILD_BENCHMARKS=OFF)
set_tests_properties(configure.without_examples_tests_or_benchmarks PROPERTIES TIMEOUT 300)
