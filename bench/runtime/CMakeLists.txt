# Belief processing and role allocation on the in-process transport.
rapteam_add_benchmark(runtime_bench
  SOURCES belief_processing_bench.cpp allocation_bench.cpp
  LIBS rapteam::harness)
