// Flags shared by the detector subcommands (detect, eval): model, mode, seed, threads.
#pragma once

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "glassbot/detector/detection.hpp"
#include "glassbot/detector/options.hpp"
#include "glassbot/detector/reward_model.hpp"
#include "glassbot/error.hpp"

namespace glassbot::cli {

struct DetectorFlags {
  std::string model = detector::DefaultModelPath();
  std::string mode = "fast";
  std::uint64_t seed = 1;
  int threads = 1;

  void AddTo(CLI::App& cmd) {
    cmd.add_option("--model", model, "Reward-model file (JSON)")->capture_default_str();
    cmd.add_option("--mode", mode, "fast (random selection) or native (exhaustive best k)")
        ->capture_default_str();
    cmd.add_option("--seed", seed, "Seed of every random draw; same seed, same result")
        ->capture_default_str();
    cmd.add_option("--threads", threads, "Threads the regions are spread over, 1..64 (results do not change)")
        ->capture_default_str();
  }

  // Throws Error naming the flag when a value is bad.
  detector::Options ToOptions() const {
    detector::Options options;
    options.mode = detector::ModeFromString(mode);
    if (threads < 1 || threads > 64) throw Error("--threads: " + std::to_string(threads) + " is not in [1, 64]");
    options.threads = threads;
    options.Validate();
    return options;
  }
};

}  // namespace glassbot::cli
