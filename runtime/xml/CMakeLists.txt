# Layer xml: parsing with Xerces-C, schema validation, FILE:LINE:COL diagnostics.
rapteam_add_library(rapteam_xml ALIAS rapteam::xml INSTALL SOURCES
  xerces_platform.cpp
  text_cursor.cpp
  text_checks.cpp
  schema.cpp
  tree_builder.cpp
  explain.cpp
  parser.cpp
  document.cpp
  attributes.cpp)
target_link_libraries(rapteam_xml PUBLIC rapteam::core PRIVATE XercesC::XercesC fmt::fmt)
