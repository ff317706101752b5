// Sweep throughput: episodes per hour of the shipped corridor sweep (the first 45 episodes:
// detectors crba, truth and none alike) with 1 and 2 jobs, with the per-frame split of each
// detector; and what a reused EpisodeRunner saves in set-up against a fresh RunEpisode.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "glassbot/file_io.hpp"
#include "glassbot/sim/episode.hpp"
#include "glassbot/sim/sweep.hpp"
#include "glassbot/sim/sweep_run.hpp"

namespace glassbot::sim {
namespace {

const char* const kCorridor = GLASSBOT_SOURCE_DIR "/scenes/sweeps/corridor_pane.yaml";

// arg = jobs. The sweep is cut to its first 45 episodes (15 samples x 3 detectors).
void BM_CorridorSweep(benchmark::State& bench) {
  Sweep sweep = LoadSweep(kCorridor);
  sweep.samples = 15;
  SweepRunOptions options;
  options.jobs = static_cast<int>(bench.range(0));
  options.progress = false;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("glassbot_sweep_bench_" + std::to_string(::getpid()));
  SweepRunSummary summary;
  for (auto _ : bench) {
    std::filesystem::remove_all(dir);
    summary = RunSweep(sweep, dir.string(), options);
  }
  bench.counters["episodes_per_hour"] = summary.EpisodesPerHour();
  // per-frame split by detector, from the records
  std::map<std::string, std::map<std::string, double>> split;
  std::map<std::string, int> frames;
  std::istringstream lines(ReadFile(dir / "episodes.jsonl"));
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json r = nlohmann::json::parse(line);
    const std::string c = r["detector"];
    const int n = r["frames"];
    frames[c] += n;
    for (const char* stage : {"physics", "render", "detect"})
      split[c][stage] += r["timing_ms"][stage].get<double>() * n;
  }
  for (const auto& [c, stages] : split)
    for (const auto& [stage, total] : stages)
      bench.counters[c + "_" + stage + "_ms"] = total / std::max(1, frames[c]);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_CorridorSweep)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// Set-up before the first frame of a crba episode: a fresh RunEpisode (arg 0) makes the GL
// context, compiles the shaders, generates the textures and loads the model; a reused runner
// (arg 1) only switches the scene.
void BM_EpisodeSetup(benchmark::State& bench) {
  const Sweep sweep = LoadSweep(kCorridor);
  const SweepEpisode episode = MakeSweepEpisode(sweep, 0);
  EpisodeOptions options = sweep.episode;
  options.max_time_s = 0.05;  // one frame: the set-up dominates
  EpisodeRunner runner;
  runner.Run(episode.scene, episode.agent, episode.seed, options);
  double setup_ms = 0;
  for (auto _ : bench) {
    if (bench.range(0) == 1) {
      runner.Run(episode.scene, episode.agent, episode.seed, options);
      setup_ms = runner.last_setup_ms();
    } else {
      EpisodeRunner fresh;
      fresh.Run(episode.scene, episode.agent, episode.seed, options);
      setup_ms = fresh.last_setup_ms();
    }
  }
  bench.counters["setup_ms"] = setup_ms;
}
BENCHMARK(BM_EpisodeSetup)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace glassbot::sim

BENCHMARK_MAIN();
