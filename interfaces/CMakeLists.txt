# The contracts other code implements: the RAP adapter interface and the transport interface
# (header-only; the wire format is interfaces/wire-format.md, its codec runtime/net/wire), and
# the C++ client of the RAP protocol, which `rapteam sim` uses as well as the examples.
add_library(rapteam_interfaces INTERFACE)
add_library(rapteam::interfaces ALIAS rapteam_interfaces)
target_include_directories(rapteam_interfaces INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(rapteam_interfaces PROPERTIES EXPORT_NAME interfaces)
rapteam_set_compile_options(rapteam_interfaces)
set_property(GLOBAL APPEND PROPERTY RAPTEAM_INSTALLED_TARGETS rapteam_interfaces)

# Here, not under examples/: rapteam itself links it (rapteam sim), also when examples are off.
add_subdirectory(clients/cpp)
