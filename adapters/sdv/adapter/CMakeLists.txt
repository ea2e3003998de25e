# rapteam::sdv_adapter: the crowd RAP adapter (docs/sdv.md, "The crowd RAP adapter"). One RAP made
# of many people who vote: it fills coordination roles that need a spatial decision with the
# majority consensus region of a voting period, thin over rapteam::sdv's Crowd. Also its roster
# parameters, simulated voters (leaders, followers, noise) and a picture of a decision.
rapteam_add_library(rapteam_sdv_adapter ALIAS rapteam::sdv_adapter INSTALL SOURCES
  src/decision.cpp
  src/decision_svg.cpp
  src/crowd_rap.cpp
  src/roster_options.cpp
  src/simulated_crowd.cpp)
target_link_libraries(rapteam_sdv_adapter PUBLIC rapteam::runtime rapteam::sdv PRIVATE fmt::fmt)
