# rapteam::camera_adapter: the camera director RAP adapter (docs/frame-selection.md, "The camera
# director"). A RAP that fills the frame-selection coordination role with rapteam::camera's
# Algorithm 2, the simulated pan-tilt-zoom camera it commands (and the interface a real one
# implements), the camera's own RAP adapter, and their roster parameters.
rapteam_add_library(rapteam_camera_adapter ALIAS rapteam::camera_adapter INSTALL SOURCES
  src/binding_fields.cpp
  src/ptz_camera.cpp
  src/camera_rap.cpp
  src/director.cpp
  src/roster_options.cpp)
target_link_libraries(rapteam_camera_adapter PUBLIC rapteam::runtime rapteam::camera PRIVATE fmt::fmt)
