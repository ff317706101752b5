# Google Benchmark suites; scripts/bench runs them and writes results/bench.json.
glassbot_add_benchmark(sim_bench
  SOURCES sim_bench.cpp
  LIBS glassbot::sim glassbot::scenes)
if(EXISTS ${PROJECT_SOURCE_DIR}/scenes/include/glassbot/scenes/loader.hpp)
  target_compile_definitions(sim_bench PRIVATE GLASSBOT_HAVE_LOADER=1)
endif()
