# rapteam::net_tcp: the Link over direct TCP connections with mutual TLS (OpenSSL), and the
# team's keys (`rapteam keys`). A deployment over MQTT does not link it, nor OpenSSL.
find_package(OpenSSL REQUIRED GLOBAL)  # GLOBAL: the tests use OpenSSL::Crypto too
rapteam_add_library(rapteam_net_tcp ALIAS rapteam::net_tcp INSTALL SOURCES
  endpoint.cpp
  tls_config.cpp
  tls_context.cpp
  outgoing.cpp
  incoming.cpp
  tcp_link.cpp
  team_keys.cpp)
# No public header includes OpenSSL: private (a static link still carries it, and the package
# config finds it).
target_link_libraries(rapteam_net_tcp PUBLIC rapteam::net PRIVATE OpenSSL::SSL OpenSSL::Crypto)
