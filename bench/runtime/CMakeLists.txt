# Belief processing and role allocation on the in-process transport.
rapteam_add_benchmark(runtime_bench
  SOURCES belief_processing_bench.cpp allocation_bench.cpp
  LIBS rapteam::harness)

# Two proxies over TCP (plain and mutual TLS) and MQTT on loopback, beside the in-process
# transport.
rapteam_add_benchmark(net_tcp_bench
  SOURCES net_tcp_bench.cpp
  LIBS rapteam::net_tcp rapteam::net_mqtt rapteam::net_mqtt_testing)

# The wire codec per message, and ReliableTransport over a MemoryLink beside the in-process one.
rapteam_add_benchmark(net_bench
  SOURCES net_bench.cpp
  LIBS rapteam::net)

# Two proxies through a Mosquitto broker on loopback (ReliableTransport over MqttLink), beside the
# in-process transport: messages per second and round-trip percentiles.
rapteam_add_benchmark(net_mqtt_bench
  SOURCES mqtt_bench.cpp
  LIBS rapteam::net_mqtt rapteam::net_mqtt_testing)

# A proxy's inputs per second with its journal off and on (NORMAL, FULL), and its recovery time.
if(TARGET rapteam::journal)
  rapteam_add_benchmark(journal_bench SOURCES journal_bench.cpp
    LIBS rapteam::journal rapteam::harness)
endif()
