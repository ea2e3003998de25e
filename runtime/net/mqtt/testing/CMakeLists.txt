# rapteam::net_mqtt_testing: a Mosquitto broker of a test's own (on the shipped configuration) and
# the child processes tests kill. Used by tests and benchmarks; not installed.
rapteam_add_library(rapteam_net_mqtt_testing ALIAS rapteam::net_mqtt_testing SOURCES
  child_process.cpp
  mosquitto_broker.cpp)
target_link_libraries(rapteam_net_mqtt_testing PUBLIC Boost::headers Threads::Threads)
target_compile_definitions(rapteam_net_mqtt_testing PRIVATE
  RAPTEAM_MOSQUITTO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/examples/deployment/mosquitto")
