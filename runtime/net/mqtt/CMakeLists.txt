# rapteam::net_mqtt: the Link through an MQTT broker (libmosquitto), in a target of its own so that
# a deployment over TCP does not need libmosquitto. rapteam::net_mqtt_testing starts a Mosquitto
# broker for tests and benchmarks (never installed).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MOSQUITTO REQUIRED IMPORTED_TARGET GLOBAL libmosquitto)

rapteam_add_library(rapteam_net_mqtt ALIAS rapteam::net_mqtt INSTALL SOURCES
  batch.cpp
  mqtt_link.cpp
  session.cpp
  topics.cpp)
target_link_libraries(rapteam_net_mqtt PUBLIC rapteam::net PRIVATE PkgConfig::MOSQUITTO)

add_subdirectory(testing)
