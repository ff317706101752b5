// Renderer speed on the two_panes_gap scene from the robot's start camera, readback included:
// frames/s at 320x240 and 640x480 with and without scene reflections, and (with a glFinish after
// each pass) the cost of each pass.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "glassbot/render/renderer.hpp"
#include "glassbot/scenes/loader.hpp"

namespace {

using namespace glassbot;

// two_panes_gap once the shipped scenes are in the tree, else the renderer tests' pane room
const scenes::Scene& Scene() {
  static const scenes::Scene scene = [] {
    const std::string shipped = std::string(GLASSBOT_SOURCE_DIR) + "/scenes/two_panes_gap.yaml";
    return scenes::LoadScene(std::filesystem::exists(shipped)
                                 ? shipped
                                 : std::string(GLASSBOT_SOURCE_DIR) +
                                       "/tests/data/render/pane_room.yaml");
  }();
  return scene;
}

void Run(benchmark::State& state, bool sync_passes) {
  const scenes::Scene& scene = Scene();
  render::Options options;
  options.sync_passes = sync_passes;
  options.reflections = state.range(2) != 0;
  render::Renderer renderer(scene, options);
  const render::CameraModel camera = render::CameraModel::FromFov(
      static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
      scene.robot.camera.hfov_deg);
  const Eigen::Isometry3d X_WC =
      scenes::Scene::RobotPose(scene.robot.start) * scene.robot.camera.X_RC();
  renderer.Render(camera, X_WC);  // first frame: shader compilation, target allocation
  render::FrameTiming sum;
  for (auto _ : state) {
    const render::Frame& frame = renderer.Render(camera, X_WC);
    benchmark::DoNotOptimize(frame.bgr.data);
    sum.reflection_ms += frame.timing.reflection_ms;
    sum.opaque_ms += frame.timing.opaque_ms;
    sum.glass_ms += frame.timing.glass_ms;
    sum.readback_ms += frame.timing.readback_ms;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  state.counters["reflection_ms"] = sum.reflection_ms / n;
  state.counters["opaque_ms"] = sum.opaque_ms / n;
  state.counters["glass_ms"] = sum.glass_ms / n;
  state.counters["readback_ms"] = sum.readback_ms / n;
}

// the throughput a caller gets
void BM_RenderTwoPanesGap(benchmark::State& state) { Run(state, false); }
// per-pass costs: each pass is finished before the next starts (slower overall)
void BM_RenderTwoPanesGapPasses(benchmark::State& state) { Run(state, true); }

// Args: width, height, scene reflections (1, the default) or the sky gradient only (0)
BENCHMARK(BM_RenderTwoPanesGap)
    ->Args({320, 240, 1})->Args({640, 480, 1})->Args({320, 240, 0})->Args({640, 480, 0})
    ->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_RenderTwoPanesGapPasses)->Args({320, 240, 1})->Args({640, 480, 1})->UseRealTime()
    ->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
