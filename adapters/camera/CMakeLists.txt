# adapters/camera: frame selection for a shared pan-tilt-zoom camera (seed 002). rapteam::camera is
# a plain library, usable without any proxy; rapteam_camera_cli adds `rapteam frame`.
find_package(Boost 1.74 REQUIRED GLOBAL)

rapteam_add_library(rapteam_camera ALIAS rapteam::camera INSTALL SOURCES
  src/polygon.cpp
  src/problem.cpp
  src/lattice.cpp
  src/prepared_requests.cpp
  src/layer_raster.cpp
  src/pruner.cpp
  src/worker_pool.cpp
  src/frame_selection.cpp
  src/workload.cpp
  src/frame_json.cpp
  src/svg.cpp
  src/frame_store.cpp)
target_link_libraries(rapteam_camera PUBLIC rapteam::core
  PRIVATE Boost::headers fmt::fmt nlohmann_json::nlohmann_json rapteam::core_json rapteam::core_sqlite
          Threads::Threads)

add_library(rapteam_camera_cli STATIC cli/frame_command.cpp)
target_include_directories(rapteam_camera_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli/include)
target_link_libraries(rapteam_camera_cli PUBLIC rapteam::command PRIVATE rapteam::camera)
rapteam_set_compile_options(rapteam_camera_cli)
add_subdirectory(adapter)
