# Layer web (issue 15): the HTTP and WebSocket server people's pages talk to (Boost.Beast, only in
# server.cpp), sign-in tokens, the team view of a proxy, and the pages every server ships
# (static/: plain HTML, JS and CSS, compiled into the library; nothing is fetched at run time).
find_package(Boost 1.74 REQUIRED GLOBAL)
rapteam_add_library(rapteam_web ALIAS rapteam::web INSTALL SOURCES
  server.cpp
  token.cpp
  team_view.cpp
  roster_token.cpp)
target_link_libraries(rapteam_web PUBLIC rapteam::proxy
  PRIVATE Boost::headers Threads::Threads nlohmann_json::nlohmann_json fmt::fmt)
rapteam_embed_web_assets(rapteam_web FUNCTION common BASE ${CMAKE_CURRENT_SOURCE_DIR}/static
  FILES common.js style.css team.html team.js)
