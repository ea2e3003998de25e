# rapteam::net_remote: the remote-RAP adapter, which serves the RAP protocol
# (interfaces/rap-protocol.md) so that a RAP can be a program of its own, in any language, over
# TCP or WebSocket (ws_connection.cpp, the only file here that compiles Boost.Beast).
rapteam_add_library(rapteam_net_remote ALIAS rapteam::net_remote SOURCES
  line_json.cpp
  rap_json.cpp
  connection.cpp
  ws_connection.cpp
  remote_rap.cpp)
target_link_libraries(rapteam_net_remote PUBLIC rapteam::net PRIVATE nlohmann_json::nlohmann_json
                                                                      fmt::fmt)
