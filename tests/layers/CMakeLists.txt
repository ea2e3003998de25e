# The layers of docs/architecture.md, checked over every source: a file includes only headers of
# its own layer and of the layers below it (scripts/check-layers.py holds the table).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME layers.includes
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-layers.py
                 --root ${PROJECT_SOURCE_DIR})
# The check itself can fail: on a tree with wrong includes it names each one.
add_test(NAME layers.catches_a_wrong_include
         COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check-layers.py
                 --root ${CMAKE_CURRENT_SOURCE_DIR}/wrong_include)
set_tests_properties(layers.catches_a_wrong_include PROPERTIES
  PASS_REGULAR_EXPRESSION
  "runtime/xml/parser.cpp:3: layer 'xml' includes rapteam/proxy/proxy.hpp of layer 'proxy'.*adapters/sdv/src/ensemble.cpp:3: layer 'sdv' includes ../../../runtime/xml/parser.cpp of layer 'xml'.*adapters/sdv/src/ensemble.cpp:4: layer 'sdv' includes rapteam/top/loader.hpp of layer 'top'")
