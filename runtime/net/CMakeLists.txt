# Layer net: proxies across processes (issue 12). The real-time executor (clock/), the wire
# format's codec (wire/), the Link contract and the reliable transport over it; the TCP and MQTT
# links live in their own targets (tcp/, mqtt/) so that a deployment links only the one it uses.
find_package(Boost 1.74 REQUIRED GLOBAL)
rapteam_add_library(rapteam_net ALIAS rapteam::net INSTALL SOURCES
  clock/asio_executor.cpp
  link/fault_injecting_link.cpp
  link/memory_link.cpp
  reliable/delivery_state.cpp
  reliable/liveness.cpp
  reliable/receive.cpp
  reliable/reliable_transport.cpp
  wire/frame_codec.cpp
  wire/limited_parse.cpp
  wire/message_decode.cpp
  wire/message_encode.cpp
  wire/reader.cpp
  wire/stream.cpp)
target_link_libraries(rapteam_net PUBLIC rapteam::proxy Boost::headers Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
add_subdirectory(tcp)
add_subdirectory(mqtt)
add_subdirectory(remote)
