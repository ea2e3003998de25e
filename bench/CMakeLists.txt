# Google Benchmark programs, one folder per component. Speed is measured here, never asserted in
# a unit test.
add_subdirectory(runtime)
rapteam_add_component_subdirectories()
