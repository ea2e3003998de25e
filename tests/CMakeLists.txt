# One folder per component, as in the source tree.
add_subdirectory(runtime)
rapteam_add_component_subdirectories()
add_subdirectory(web)
add_subdirectory(layers)
add_subdirectory(install)
add_subdirectory(configure)
