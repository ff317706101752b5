// What rendering through the Python module costs over the C++ renderer: the same scene, pose and
// size rendered with render::Renderer (the buffers reused) and with glassbot.Renderer.render
// from an embedded interpreter (each frame's buffers handed to NumPy, RGB order, the mask).
#include <benchmark/benchmark.h>
#include <pybind11/embed.h>

#include <string>

#include "glassbot/render/renderer.hpp"
#include "glassbot/render/robot_view.hpp"
#include "glassbot/scenes/loader.hpp"

namespace {

namespace py = pybind11;
using namespace glassbot;

const std::string kScene = std::string(GLASSBOT_SOURCE_DIR) + "/scenes/two_panes_gap.yaml";

void BM_RenderCpp(benchmark::State& state) {
  const scenes::Scene scene = scenes::LoadScene(kScene);
  render::Renderer renderer(scene);
  const render::RobotView view =
      render::ViewFromRobot(scene, scene.robot.start, static_cast<int>(state.range(0)),
                            static_cast<int>(state.range(1)));
  renderer.Render(view.camera, view.X_WC);  // shader compilation, target allocation
  for (auto _ : state) {
    const render::Frame& frame = renderer.Render(view.camera, view.X_WC);
    benchmark::DoNotOptimize(frame.bgr.data);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
}

void BM_RenderPython(benchmark::State& state) {
  py::module_::import("sys").attr("path").attr("insert")(0, GLASSBOT_PYTHON_DIR);
  py::module_ glassbot = py::module_::import("glassbot");
  py::object scene = glassbot.attr("Scene").attr("load")(kScene);
  py::object renderer = glassbot.attr("Renderer")(scene, state.range(0), state.range(1));
  py::object render = renderer.attr("render");
  render();
  for (auto _ : state) {
    py::dict frame = render();
    benchmark::DoNotOptimize(frame.ptr());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                             benchmark::Counter::kIsRate);
}

// Args: width, height
BENCHMARK(BM_RenderCpp)->Args({64, 48})->Args({320, 240})->Args({640, 480})->UseRealTime()
    ->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_RenderPython)->Args({64, 48})->Args({320, 240})->Args({640, 480})->UseRealTime()
    ->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

int main(int argc, char** argv) {
  py::scoped_interpreter interpreter;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();  // the interpreter holds the GIL, as a Python program does
  benchmark::Shutdown();
  return 0;
}
