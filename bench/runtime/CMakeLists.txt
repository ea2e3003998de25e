# Belief processing and role allocation on the in-process transport.
rapteam_add_benchmark(runtime_bench
  SOURCES belief_processing_bench.cpp allocation_bench.cpp
  LIBS rapteam::harness)

# Two proxies over TCP (plain and mutual TLS) on loopback, beside the in-process transport.
rapteam_add_benchmark(net_tcp_bench SOURCES net_tcp_bench.cpp LIBS rapteam::net_tcp)
