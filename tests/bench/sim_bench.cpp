// Simulator speed: one physics step of the robot among obstacles, and whole episodes.
// The closed-loop episodes (two_panes_gap, 320x240 at 10 Hz; crba with the turn maneuver, the
// planner with the ground truth or crba) report their real-time factor and the per-frame split;
// run them with LP_NUM_THREADS=1 and --threads=1 for the one-core figure.
//
// Built twice (CMakeLists.txt), because llvmpipe reads its thread count once a process:
// sim_bench runs the frames in order with llvmpipe's rasteriser threads, as `glassbot run` does
// by default; overlap_bench (GLASSBOT_OVERLAPPED_FRAMES) runs the same episodes with a latency of
// one camera period, each frame detected while the next renders, and rasterises in the rendering
// thread, as `glassbot run --latency 0.1` does.
#include <benchmark/benchmark.h>

#include <initializer_list>

#include "../sim/test_scenes.hpp"
#include "glassbot/render/renderer.hpp"
#include "glassbot/scenes/loader.hpp"
#include "glassbot/sim/episode.hpp"
#include "glassbot/sim/world.hpp"

namespace glassbot::sim {
namespace {

#ifdef GLASSBOT_OVERLAPPED_FRAMES
constexpr int kLatencyMs = 100;
#else
constexpr int kLatencyMs = 0;
#endif

// The closed-loop benchmarks' args (detector threads, warm) with this build's latency.
void EpisodeArgs(benchmark::internal::Benchmark* b,
                 std::initializer_list<std::pair<int, int>> threads_warm) {
  b->ArgNames({"threads", "warm", "latency_ms"});
  for (const auto& [threads, warm] : threads_warm) b->Args({threads, warm, kLatencyMs});
  b->Unit(benchmark::kMillisecond)->Iterations(1);
}

#ifndef GLASSBOT_OVERLAPPED_FRAMES  // neither renders: sim_bench alone has them
void BM_PhysicsStep(benchmark::State& bench) {
  scenes::Scene scene = testing::EmptyScene();
  testing::AddBox(scene, "crate", 3.0, 0.5, {0.4, 0.4, 0.6});
  testing::AddBox(scene, "carton", 2.0, -0.5, {0.3, 0.3, 0.3}, scenes::Physics::kDynamic);
  World world(scene);
  world.SetCommand(0.3, 0.2);
  for (auto _ : bench) world.Step();
  bench.SetItemsProcessed(bench.iterations());
}
BENCHMARK(BM_PhysicsStep);

// One blind episode: physics and control only, the floor of what an episode costs.
void BM_BlindEpisode(benchmark::State& bench) {
  scenes::Scene scene = testing::EmptyScene();
  scene.goal.position = {5.0, 0.0};
  double rtf = 0;
  for (auto _ : bench) rtf = RunEpisode(scene, Agent{"none"}, 1).summary.real_time_factor;
  bench.counters["real_time_factor"] = rtf;
}
BENCHMARK(BM_BlindEpisode)->Unit(benchmark::kMillisecond);
#endif

// One closed-loop episode of `agent` on two_panes_gap at 320x240, 10 Hz, with the bench's args
// (detector threads, warm, latency), and its real-time factor and per-frame split as counters.
void RunClosedLoop(benchmark::State& bench, const Agent& agent) {
  const scenes::Scene scene = scenes::LoadScene(GLASSBOT_SOURCE_DIR "/scenes/two_panes_gap.yaml");
  EpisodeOptions options;
  options.width = 320;
  options.height = 240;
  options.camera_rate_hz = 10.0;
  options.threads = static_cast<int>(bench.range(0));
  const bool warm = bench.range(1) == 1;
  options.latency_s = static_cast<double>(bench.range(2)) / 1000.0;
  EpisodeRunner runner;
  if (warm) runner.Run(scene, agent, 1, options);
  EpisodeSummary s;
  for (auto _ : bench) {
    s = warm ? runner.Run(scene, agent, 1, options).summary
             : RunEpisode(scene, agent, 1, options).summary;
  }
  bench.counters["real_time_factor"] = s.real_time_factor;
  bench.counters["sim_s"] = s.time_s;
  bench.counters["physics_ms"] = s.timing_ms.physics;
  bench.counters["render_ms"] = s.timing_ms.render;
  bench.counters["detect_ms"] = s.timing_ms.detect;
  bench.counters["control_ms"] = s.timing_ms.control;
}

// two_panes_gap with crba and the turn maneuver; args: detector threads, warm, latency. Cold
// (warm = 0) is a fresh RunEpisode, whose real-time factor includes making the GL context,
// compiling the shaders and generating the textures (the first renderer of a process also starts
// llvmpipe); warm (1) is the second episode of one EpisodeRunner, as in a sweep or any
// long-running process. latency_ms = 100 (one camera period, overlap_bench) detects each frame
// while the next renders (EpisodeOptions::overlap_frames); its episode is a different one (later
// commands).
void BM_ClosedLoopEpisode(benchmark::State& bench) { RunClosedLoop(bench, Agent{"crba", "turn"}); }
BENCHMARK(BM_ClosedLoopEpisode)->Apply([](benchmark::internal::Benchmark* b) {
  EpisodeArgs(b, {{1, 0}, {2, 0}, {1, 1}, {2, 1}});
});

// The same with the local planner fed the ground truth (the planner's own cost is control_ms),
// with crba and with the shipped segmenter (net); args as above.
void BM_PlannerEpisodeTruth(benchmark::State& bench) {
  RunClosedLoop(bench, Agent{"truth", "planner"});
}
BENCHMARK(BM_PlannerEpisodeTruth)->Apply([](benchmark::internal::Benchmark* b) {
  EpisodeArgs(b, {{1, 0}, {1, 1}});
});
void BM_PlannerEpisodeCrba(benchmark::State& bench) {
  RunClosedLoop(bench, Agent{"crba", "planner"});
}
BENCHMARK(BM_PlannerEpisodeCrba)->Apply([](benchmark::internal::Benchmark* b) {
  EpisodeArgs(b, {{1, 1}});
});
void BM_PlannerEpisodeNet(benchmark::State& bench) {
  RunClosedLoop(bench, Agent{"net", "planner"});
}
BENCHMARK(BM_PlannerEpisodeNet)->Apply([](benchmark::internal::Benchmark* b) {
  EpisodeArgs(b, {{1, 1}});
});

}  // namespace
}  // namespace glassbot::sim

int main(int argc, char** argv) {
#ifdef GLASSBOT_OVERLAPPED_FRAMES
  glassbot::render::UseWorkerThreadRasterisation(2);  // as glassbot run does for these frames
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
