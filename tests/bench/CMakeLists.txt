# Google Benchmark suites; scripts/bench runs them and writes results/bench.json.
glassbot_add_benchmark(sim_bench
  SOURCES sim_bench.cpp
  LIBS glassbot::sim glassbot::scenes)
