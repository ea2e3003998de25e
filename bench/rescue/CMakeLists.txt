# Benchmarks of rapteam::rescue_sim: steps per second of the simulated city at the default scale
# and at the scale of issue 3 (1,000 brigades, 500 simultaneous fires).
rapteam_add_benchmark(rapteam_rescue_sim_bench
  SOURCES simulation_bench.cpp
  LIBS rapteam::rescue_sim)

# Whole rescue-team runs: the city, the proxies, the adapters and the simulated fire chief.
rapteam_add_benchmark(rapteam_rescue_team_bench
  SOURCES team_run_bench.cpp
  LIBS rapteam::rescue_team)

# The journals of the default rescue run: their size and inputs (issue 14, docs/journal.md).
if(TARGET rapteam::journal)
  rapteam_add_benchmark(rapteam_rescue_journal_bench SOURCES journal_size_bench.cpp
    LIBS rapteam::rescue_team rapteam::journal)
endif()
