# The remote-RAP adapter (runtime/net/remote/) on loopback, on the simulated clock: WebSocket, the
# hello deadline and cap, one connection per RAP. One program; Boost.Beast in its client only.
rapteam_add_test(remote_rap_test SOURCES remote_rap_test.cpp
  LIBS rapteam::net_remote rapteam::proxy nlohmann_json::nlohmann_json)
