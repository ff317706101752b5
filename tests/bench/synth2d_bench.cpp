// Speed of the 2-D synthetic data: one sample (background, patches, camera) and one texture tile.
#include <benchmark/benchmark.h>

#include "glassbot/scenes/synth2d.hpp"
#include "glassbot/scenes/texture.hpp"

namespace glassbot::scenes {
namespace {

void BM_GenerateSynth2d(benchmark::State& state) {
  Synth2dOptions options;
  options.width = static_cast<int>(state.range(0));
  options.height = options.width * 3 / 4;
  int index = 0;
  for (auto _ : state) benchmark::DoNotOptimize(GenerateSynth2d(options, 1, index++));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GenerateSynth2d)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);

void BM_MakeTextureTile(benchmark::State& state) {
  Texture t;
  t.kind = static_cast<TextureKind>(state.range(0));
  std::uint64_t seed = 1;
  for (auto _ : state) {
    t.seed = seed++;
    benchmark::DoNotOptimize(MakeTextureTile(t, 256));
  }
  state.SetLabel(ToString(t.kind));
}
BENCHMARK(BM_MakeTextureTile)
    ->DenseRange(static_cast<int>(TextureKind::kTiles), static_cast<int>(TextureKind::kPoster))
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace glassbot::scenes

BENCHMARK_MAIN();
