# Google Benchmark suites; scripts/bench runs them and writes results/bench.json.
glassbot_add_benchmark(detector_bench
  SOURCES detector_bench.cpp
  LIBS glassbot::detector)
