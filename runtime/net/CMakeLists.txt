# Layer net: proxies across processes (issue 12). The wire format's codec (wire/), the Link
# contract and the reliable transport over it; the TCP and MQTT links live in their own targets
# (tcp/, mqtt/) so that a deployment links only the one it uses.
rapteam_add_library(rapteam_net ALIAS rapteam::net INSTALL SOURCES
  wire/codec.cpp)
target_link_libraries(rapteam_net PUBLIC rapteam::proxy PRIVATE nlohmann_json::nlohmann_json)
