// Data generation at 320x240 on the shipped training spec: images/s of sample + render + PNG
// encoding (the files of one image), with one and two worker threads, each with its own
// renderer (what `glassbot datagen --jobs J` runs, minus the file writes).
#include <benchmark/benchmark.h>

#include <string>

#include "glassbot/scenes/datagen_spec.hpp"
#include "glassbot/sim/datagen.hpp"

namespace {

using namespace glassbot;

const scenes::DatagenSpec& Spec() {
  static const scenes::DatagenSpec spec =
      scenes::LoadDatagenSpec(std::string(GLASSBOT_SOURCE_DIR) + "/scenes/datagen/train.yaml");
  return spec;
}

void BM_DatagenImage(benchmark::State& state) {
  const scenes::DatagenSpec& spec = Spec();
  sim::DatagenRenderer renderer;
  // warm the renderer's caches (programs per light layout, texture variants) as a long run does
  const int offset = 100000 * (state.thread_index() + 1);
  for (int i = 0; i < 150; ++i) renderer.Render(scenes::SampleDatagen(spec, 1, offset + i));
  int index = 0;
  for (auto _ : state) {
    const sim::DatagenFiles files = renderer.Render(scenes::SampleDatagen(spec, 1, index++));
    benchmark::DoNotOptimize(files.image.data());
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_DatagenImage)->Threads(1)->Threads(2)->UseRealTime()->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
