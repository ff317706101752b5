# Google Benchmark suites; scripts/bench runs them and writes results/bench.json.
glassbot_add_benchmark(detector_bench
  SOURCES detector_bench.cpp
  LIBS glassbot::detector)
glassbot_add_benchmark(sim_bench
  SOURCES sim_bench.cpp
  LIBS glassbot::sim glassbot::scenes)
# the same episodes with overlapped frames, rasterised as glassbot run rasterises them then
glassbot_add_benchmark(overlap_bench
  SOURCES sim_bench.cpp
  LIBS glassbot::sim glassbot::scenes)
target_compile_definitions(overlap_bench PRIVATE GLASSBOT_OVERLAPPED_FRAMES)
glassbot_add_benchmark(synth2d_bench
  SOURCES synth2d_bench.cpp
  LIBS glassbot::scenes)
glassbot_add_benchmark(render_bench
  SOURCES render_bench.cpp
  LIBS glassbot::render glassbot::scenes)
glassbot_add_benchmark(datagen_bench
  SOURCES datagen_bench.cpp
  LIBS glassbot::sim glassbot::scenes)

glassbot_add_benchmark(sweep_bench
  SOURCES sweep_bench.cpp
  LIBS glassbot::sim glassbot::scenes nlohmann_json::nlohmann_json)
glassbot_add_benchmark(planner_bench
  SOURCES planner_bench.cpp
  LIBS glassbot::controller)

# rendering through the Python module against the C++ renderer (an embedded interpreter)
if(GLASSBOT_BUILD_PYTHON)
  glassbot_add_benchmark(python_bench
    SOURCES python_bench.cpp
    LIBS glassbot::render glassbot::scenes pybind11::embed)
  target_compile_definitions(python_bench PRIVATE
    GLASSBOT_PYTHON_DIR="${PROJECT_BINARY_DIR}/python")
  add_dependencies(python_bench glassbot_python)
endif()
