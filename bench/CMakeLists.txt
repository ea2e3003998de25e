# Google Benchmark programs, one folder per component. Speed is measured here, never asserted in
# a unit test.
add_subdirectory(runtime)
if(RAPTEAM_WITH_SDV)
  add_subdirectory(sdv)
endif()
if(RAPTEAM_WITH_CAMERA)
  add_subdirectory(camera)
endif()
if(RAPTEAM_WITH_RESCUE)
  add_subdirectory(rescue)
endif()
