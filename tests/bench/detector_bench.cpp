// Speed of one full 12-region detector pass (paper Algorithm 1) at 320x240 and 640x480, fast and
// native mode, 1 and 2 threads, on a textured scene with a glass and an opaque patch; and of the
// shipped segmenter (net) on the same frames, on one thread.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "../detector/synthetic_images.hpp"
#include "glassbot/detector/detector.hpp"
#include "glassbot/detector/glass_detector.hpp"

namespace glassbot::detector {
namespace {

void BM_Detect(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const int height = width * 3 / 4;
  Options options;
  options.mode = state.range(1) == 0 ? Mode::kFast : Mode::kNative;
  options.threads = static_cast<int>(state.range(2));
  // OpenCV's own pool follows the thread count, so "1 thread" is really one core
  cv::setNumThreads(options.threads == 1 ? 0 : options.threads);
  const cv::Rect glass(width / 4, height / 3, width / 4, height / 3);
  const cv::Rect opaque(width * 5 / 8, height / 2, width / 6, height / 4);
  const testing::SyntheticImage scene =
      testing::MakeScene(width, height, testing::Background::kTiles, 7, &glass, &opaque);
  const Detector detector(RewardModel::Load(DefaultModelPath()), options);
  std::uint64_t seed = 1;
  Timing sum;
  for (auto _ : state) {
    const Detection detection = detector.Detect(scene.bgr, seed++);
    sum.features_ms += detection.timing.features_ms;
    sum.clustering_ms += detection.timing.clustering_ms;
    sum.rewards_ms += detection.timing.rewards_ms;
    benchmark::DoNotOptimize(detection);
  }
  // per-stage means, as the detect command reports them
  const double n = static_cast<double>(state.iterations());
  state.counters["features_ms"] = sum.features_ms / n;
  state.counters["clustering_ms"] = sum.clustering_ms / n;
  state.counters["rewards_ms"] = sum.rewards_ms / n;
  state.SetLabel(std::to_string(width) + "x" + std::to_string(height) + " " + ToString(options.mode) +
                 " threads=" + std::to_string(options.threads));
}

BENCHMARK(BM_Detect)
    ->ArgNames({"width", "native", "threads"})
    ->ArgsProduct({{320, 640}, {0, 1}, {1, 2}})
    ->Args({4032, 0, 1})  // a 12-megapixel photo, analysed at Options::analysis_width_px
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

// The segmenter: the frame resized to the network's input (its label names it), the network run
// by OpenCV dnn, the probability map resized back and scanned, all on one thread.
void BM_NetDetect(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const int height = width * 3 / 4;
  cv::setNumThreads(0);  // OpenCV's pool off: one core
  const cv::Rect glass(width / 4, height / 3, width / 4, height / 3);
  const cv::Rect opaque(width * 5 / 8, height / 2, width / 6, height / 4);
  DetectorInput input;
  input.bgr =
      testing::MakeScene(width, height, testing::Background::kTiles, 7, &glass, &opaque).bgr;
  input.size = input.bgr.size();
  const std::unique_ptr<GlassDetector> net = MakeDetector("net", {});
  std::string runs_at;
  for (const auto& [key, value] : net->Provenance())
    if (key == "runs at") runs_at = value;
  for (auto _ : state) benchmark::DoNotOptimize(net->Detect(input, 1));
  state.SetLabel(std::to_string(width) + "x" + std::to_string(height) + " net " + runs_at +
                 " threads=1");
}

BENCHMARK(BM_NetDetect)
    ->ArgName("width")
    ->Arg(320)
    ->Arg(640)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);

}  // namespace
}  // namespace glassbot::detector

BENCHMARK_MAIN();
