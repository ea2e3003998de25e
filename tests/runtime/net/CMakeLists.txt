# Tests of the net layer: the real-time executor, the wire codec, links and the transports over them.
rapteam_add_test(net_test SOURCES
  asio_executor_test.cpp
  codec_rejection_test.cpp
  codec_roundtrip_test.cpp
  heartbeat_test.cpp
  reliable_transport_test.cpp
  reliable_window_test.cpp
  two_proxies_test.cpp
  LIBS rapteam::net rapteam::harness nlohmann_json::nlohmann_json fmt::fmt)

rapteam_add_fuzz_target(fuzz_wire_decode
  SOURCES fuzz_wire_decode.cpp
  LIBS rapteam::net
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/wire_decode)

add_subdirectory(tcp)
add_subdirectory(mqtt)
add_subdirectory(remote)
