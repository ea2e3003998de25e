# Tests of the net layer: the real-time executor, the wire codec, links and the transports over them.
rapteam_add_test(net_test SOURCES
  asio_executor_test.cpp
  LIBS rapteam::net)
add_subdirectory(mqtt)
