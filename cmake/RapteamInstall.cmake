# Installs the libraries marked INSTALL, their headers, the schemas and a CMake package, so that an
# adapter author's project can find_package(rapteam) and link rapteam::runtime.
include(CMakePackageConfigHelpers)

get_property(installed_targets GLOBAL PROPERTY RAPTEAM_INSTALLED_TARGETS)
install(TARGETS ${installed_targets}
        EXPORT rapteamTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Each target's public include/ folder, if it has one (rapteam_runtime, which only bundles the
# layers, has none). Internal headers (runtime/semantics/internal/) are never installed.
foreach(target IN LISTS installed_targets)
  get_target_property(dir ${target} SOURCE_DIR)
  if(IS_DIRECTORY ${dir}/include)  # rapteam::runtime, an aggregate of the layers, has none
    install(DIRECTORY ${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()

install(EXPORT rapteamTargets NAMESPACE rapteam:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rapteam)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/rapteamConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/rapteamConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rapteam
                              PATH_VARS RAPTEAM_SCHEMA_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rapteamConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rapteamConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rapteamConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rapteam)
