# Google Benchmark suites; scripts/bench runs them and writes results/bench.json.
glassbot_add_benchmark(synth2d_bench
  SOURCES synth2d_bench.cpp
  LIBS glassbot::scenes)
