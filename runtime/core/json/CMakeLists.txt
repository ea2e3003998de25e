# rapteam::core_json, in layer core: the one checked JSON reader of the components that take JSON
# input (sdv, camera). Its own target so that only they need nlohmann-json.
rapteam_add_library(rapteam_core_json ALIAS rapteam::core_json INSTALL SOURCES json.cpp)
target_link_libraries(rapteam_core_json PUBLIC rapteam::core nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt)
