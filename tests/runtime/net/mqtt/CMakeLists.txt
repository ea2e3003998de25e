# MqttLink through a Mosquitto broker each test starts on a free loopback port, with the shipped
# configuration. mqtt_test_peer is a proxy's link in a process of its own, for the tests that kill
# one.
add_executable(mqtt_test_peer mqtt_test_peer.cpp)
target_link_libraries(mqtt_test_peer PRIVATE rapteam::net_mqtt)
rapteam_set_compile_options(mqtt_test_peer)

rapteam_add_test(net_mqtt_test SOURCES
  mqtt_batch_test.cpp
  mqtt_link_test.cpp
  mqtt_tls_test.cpp
  mqtt_transport_test.cpp
  plan_over_mqtt_test.cpp
  LIBS rapteam::net_mqtt rapteam::net_mqtt_testing rapteam::harness PkgConfig::MOSQUITTO fmt::fmt)
target_compile_definitions(net_mqtt_test PRIVATE
  RAPTEAM_MQTT_TEST_PEER="$<TARGET_FILE:mqtt_test_peer>")
add_dependencies(net_mqtt_test mqtt_test_peer)
