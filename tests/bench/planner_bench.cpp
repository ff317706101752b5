// The local planner's cost per camera frame, on recorded frames of a drive through the
// two_panes_gap layout (fake_world.hpp: the panes seen by a perfect detector at 320x240, the
// walls by a 29-ray laser): the whole Step, and the camera's projection alone.
#include <benchmark/benchmark.h>

#include <vector>

#include "../controller/fake_world.hpp"
#include "glassbot/controller/floor_evidence.hpp"
#include "glassbot/controller/planner.hpp"

namespace glassbot::controller {
namespace {

struct Recorded {
  std::vector<detector::Detection> detections;
  std::vector<RangeScan> scans;
  std::vector<Observation> observations;
};

// The frames a drive from the start to the goal sees (the observations point into the vectors).
const Recorded& TwoPanesGap() {
  static const Recorded recorded = [] {
    testing::World world;
    world.walls = {{{-1.6, 2.3}, {10.1, 2.3}}, {{-1.6, -1.3}, {10.1, -1.3}}};
    world.panes = {{{{3.2, -0.95}, {3.2, 0.2}}, 1.3}, {{{4.4, 0.95}, {4.4, 1.95}}, 1.3}};
    testing::RunSetup setup;
    setup.goal = {7.5, 0.5};
    setup.camera_width = 320;
    setup.camera_height = 240;
    Planner planner;
    const testing::Run run = testing::Drive(world, planner, setup);
    Recorded r;
    const CameraGeometry camera = testing::Camera(320, 240);
    const LaserGeometry laser = testing::Laser();
    Pose pose = setup.start;
    for (std::size_t k = 0; k < run.poses.size(); ++k) {
      r.detections.push_back(testing::View(world, pose, camera));
      r.scans.push_back(testing::Scan(world, pose, laser));
      Observation obs;
      obs.t = 0.1 * k;
      obs.odometry = pose;
      obs.goal = setup.goal;
      obs.camera = camera;
      obs.laser = laser;
      r.observations.push_back(obs);
      pose = run.poses[k];
    }
    for (std::size_t k = 0; k < r.observations.size(); ++k) {
      r.observations[k].detection = &r.detections[k];
      r.observations[k].scan = &r.scans[k];
    }
    return r;
  }();
  return recorded;
}

// One planner frame (grid update, distance field, navigation function, the dynamic window),
// frame after frame of the drive; the planner starts afresh at the end of the recording.
void BM_PlannerStep(benchmark::State& bench) {
  const Recorded& recorded = TwoPanesGap();
  Planner planner;
  std::size_t k = 0;
  for (auto _ : bench) {
    if (k == recorded.observations.size()) {
      bench.PauseTiming();
      planner.Reset();
      k = 0;
      bench.ResumeTiming();
    }
    benchmark::DoNotOptimize(planner.Step(recorded.observations[k++]));
  }
  bench.counters["frames"] = static_cast<double>(recorded.observations.size());
  bench.SetItemsProcessed(bench.iterations());
}
BENCHMARK(BM_PlannerStep)->Unit(benchmark::kMicrosecond);

// The camera's part alone: the lowest glass pixel of each column of a 320x240 map and its
// projection onto the floor.
void BM_CameraEvidence(benchmark::State& bench) {
  const Recorded& recorded = TwoPanesGap();
  const PlannerOptions options;
  FloorEvidence evidence;
  std::size_t k = 0;
  for (auto _ : bench) {
    const Observation& obs = recorded.observations[k];
    k = (k + 1) % recorded.observations.size();
    evidence.clear();
    AddCameraEvidence(detector::LowestGlass(*obs.detection, options.glass_probability), obs.camera,
                      options, evidence);
    benchmark::DoNotOptimize(evidence.free.data());
  }
  bench.SetItemsProcessed(bench.iterations());
}
BENCHMARK(BM_CameraEvidence)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace glassbot::controller

BENCHMARK_MAIN();
