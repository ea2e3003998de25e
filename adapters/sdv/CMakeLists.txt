# adapters/sdv: spatial dynamic voting (seeds 000 and 001). rapteam::sdv is a plain library, usable
# without any proxy: voter interest functions, the ensemble on a grid, consensus regions, the
# majority region, leadership and collaboration, voting sessions and their SQLite store, the JSON
# format of `rapteam sdv` and its SVG drawing. rapteam_sdv_cli adds the command to `rapteam`.
find_package(Eigen3 3.3 REQUIRED NO_MODULE GLOBAL)

rapteam_add_library(rapteam_sdv ALIAS rapteam::sdv INSTALL SOURCES
  src/image_grid.cpp
  src/covariance.cpp
  src/kernel.cpp
  src/ensemble.cpp
  src/convolution.cpp
  src/binning.cpp
  src/threshold.cpp
  src/labelling.cpp
  src/consensus.cpp
  src/leadership.cpp
  src/json_format.cpp
  src/request_analyzer.cpp
  src/voter_replacement.cpp
  src/svg.cpp
  src/voting_session.cpp
  src/crowd.cpp
  src/store.cpp)
target_link_libraries(rapteam_sdv PUBLIC rapteam::core
  PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json rapteam::core_json rapteam::core_sqlite)
# The convolution's products are rounded and added one by one, in a fixed order, on every
# instruction set its clones are built for: no fused multiply-add (src/convolution.hpp).
set_source_files_properties(src/convolution.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

add_library(rapteam_sdv_cli STATIC cli/sdv_command.cpp cli/vote_command.cpp cli/vote_server.cpp
  cli/vote_json.cpp cli/vote_page.cpp)
target_include_directories(rapteam_sdv_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli/include)
target_link_libraries(rapteam_sdv_cli PUBLIC rapteam::command rapteam::sdv rapteam::web
  nlohmann_json::nlohmann_json)
# The voting page (issue 15): plain HTML and JS, compiled in.
rapteam_embed_web_assets(rapteam_sdv_cli FUNCTION vote_pages BASE ${CMAKE_CURRENT_SOURCE_DIR}/web
  FILES vote.html vote.js)
rapteam_set_compile_options(rapteam_sdv_cli)

# The crowd RAP adapter that fills coordination roles with the library (needs the runtime).
add_subdirectory(adapter)
