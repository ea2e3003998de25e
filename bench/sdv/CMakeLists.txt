# bench/sdv: spatial dynamic voting. Full analysis and one incremental vote from 10 to 1,000,000
# votes on the seeds' 160 x 160 grid; time per vote is reported as items per second.
rapteam_add_benchmark(rapteam_sdv_bench
  SOURCES sdv_bench.cpp
  LIBS rapteam::sdv)

# The benchmark's crowd as `rapteam sdv` input, to time the command on the same votes.
add_executable(rapteam_sdv_workload sdv_workload.cpp)
target_link_libraries(rapteam_sdv_workload PRIVATE rapteam::sdv)
rapteam_set_compile_options(rapteam_sdv_workload)
