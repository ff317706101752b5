// Fuzz harness: a sweep file (sim::ParseSweep, its base scene resolving against scenes/sweeps/),
// then the first and last episode it defines, as `glassbot sweep` makes them before running.
#include "fuzz_target.hpp"
#include "glassbot/sim/sweep.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return glassbot::fuzz::Run([&] {
    const glassbot::sim::Sweep sweep =
        glassbot::sim::ParseSweep(std::string(glassbot::fuzz::AsText(data, size)), "fuzz_sweep.yaml",
                                  glassbot::fuzz::SourcePath("scenes/sweeps"));
    if (sweep.EpisodeCount() > 0) {
      glassbot::sim::MakeSweepEpisode(sweep, 0);
      glassbot::sim::MakeSweepEpisode(sweep, sweep.EpisodeCount() - 1);
    }
  });
}
