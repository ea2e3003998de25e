# Layer proxy: the Proxy that wires the Semantics to its seams (transport, executor, RAP adapter,
# log sink), the transports and executors (comm/), and a whole simulated team.
rapteam_add_library(rapteam_proxy ALIAS rapteam::proxy INSTALL SOURCES
  comm/simulated_executor.cpp
  comm/in_process_transport.cpp
  event_kind.cpp
  proxy.cpp
  simulated_team.cpp
  adapter_registry.cpp)
target_link_libraries(rapteam_proxy PUBLIC rapteam::semantics PRIVATE fmt::fmt)
# The Semantics and ProxyState, which the Proxy hides behind its queries (not installed).
target_include_directories(rapteam_proxy PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../semantics/internal)
