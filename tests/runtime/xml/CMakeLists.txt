# The XML helper (runtime/xml/): parsing, positions, schema explanations, typed attributes.
rapteam_add_test(xml_tests
  SOURCES parser_test.cpp schema_errors_test.cpp attributes_test.cpp encoding_errors_test.cpp
  LIBS rapteam::runtime Threads::Threads)
