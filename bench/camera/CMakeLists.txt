# Frame selection speed (seed 002, section V workload); figures in docs/frame-selection.md.
rapteam_add_benchmark(camera_bench
  SOURCES frame_selection_bench.cpp
  LIBS rapteam::camera)

# Not a speed measurement: a soundness sweep too long for the unit tests (docs/frame-selection.md).
rapteam_add_benchmark(camera_soundness_sweep
  SOURCES soundness_sweep_bench.cpp
  LIBS rapteam::camera)

# The benchmark's instances as `rapteam frame` input, to time the command on the same problem.
add_executable(frame_workload frame_workload.cpp)
target_link_libraries(frame_workload PRIVATE rapteam::camera)
rapteam_set_compile_options(frame_workload)
