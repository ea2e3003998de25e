# Tests of rapteam::runtime: one folder per component, each adding its own test program.
add_subdirectory(core)
add_subdirectory(top)
add_subdirectory(xml)
add_subdirectory(state)
add_subdirectory(comm)
add_subdirectory(proxy)
add_subdirectory(harness)
add_subdirectory(apps)
