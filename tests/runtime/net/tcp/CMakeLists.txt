# The TCP link (plain and mutual TLS, on loopback) and the team's keys. Key fixtures are made at
# test time by make_team_keys, in the test's own temporary folder; none is committed.
rapteam_add_test(net_tcp_test SOURCES
  tcp_link_test.cpp
  shared_connection_test.cpp
  tls_link_test.cpp
  team_keys_test.cpp
  reliable_over_tcp_test.cpp
  plan_over_tcp_test.cpp
  LIBS rapteam::net_tcp rapteam::harness OpenSSL::Crypto fmt::fmt)

# `rapteam keys`, run as a user runs it.
rapteam_add_test(keys_command_tests SOURCES keys_command_test.cpp LIBS rapteam::net_tcp)
target_compile_definitions(keys_command_tests PRIVATE RAPTEAM_CLI="$<TARGET_FILE:rapteam>")
add_dependencies(keys_command_tests rapteam)
