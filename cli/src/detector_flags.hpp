// Flags shared by the detector subcommands (detect, eval): detector, model, mode, seed, threads,
// and
// `--option NAME=VALUE` overrides of any numeric detector option (also used by train and run);
// the same override flag for any Options struct with Set (run's `--controller-option`).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "glassbot/detector/detection.hpp"
#include "glassbot/detector/glass_detector.hpp"
#include "glassbot/detector/options.hpp"
#include "glassbot/detector/reward_model.hpp"
#include "glassbot/error.hpp"

namespace glassbot::cli {

// Adds the repeatable `FLAG NAME=VALUE` flag that overrides fields of an Options struct with
// Set and FieldNames (what = "detector", "controller"; header = where their defaults are).
template <typename Options>
void AddOverrideFlag(CLI::App& cmd, const std::string& flag, const std::string& what,
                     const std::string& header, std::vector<std::string>& overrides) {
  std::string names;
  for (const std::string& name : Options::FieldNames()) names += (names.empty() ? "" : ", ") + name;
  cmd.add_option(flag, overrides,
                 "Override a " + what + " option, NAME=VALUE, repeatable (defaults and ranges in " +
                     header + "): " + names);
}

// Applies NAME=VALUE overrides given with `flag` to `options`; throws Error naming the flag and
// the bad text.
template <typename Options>
void ApplyOverrides(const std::string& flag, const std::vector<std::string>& overrides, Options& options) {
  for (const std::string& text : overrides) {
    const size_t equals = text.find('=');
    if (equals == std::string::npos) throw Error(flag + ": '" + text + "' is not NAME=VALUE");
    options.Set(text.substr(0, equals), text.substr(equals + 1));
  }
}

// `--option NAME=VALUE`: any numeric detector option.
inline void AddDetectorOptionFlag(CLI::App& cmd, std::vector<std::string>& overrides) {
  AddOverrideFlag<detector::Options>(cmd, "--option", "detector",
                                     "detector/include/glassbot/detector/options.hpp", overrides);
}
inline void ApplyDetectorOptions(const std::vector<std::string>& overrides, detector::Options& options) {
  ApplyOverrides("--option", overrides, options);
}

// `--detector NAME`: the help text every subcommand that runs a detector shows.
inline std::string DetectorFlagHelp() {
  return "Detector: " + detector::DetectorChoices() +
         " (crba = the paper's collective-reward detector, net = the shipped glass segmenter, "
         "onnx:FILE = your own ONNX segmentation model, contract in detector/models/README.md, "
         "truth = the ground-truth mask of a rendered frame, none = sees nothing)";
}

struct DetectorFlags {
  std::string name = "crba";  // --detector
  std::string model = detector::DefaultModelPath();
  CLI::Option* model_flag = nullptr;
  std::string mode = "fast";
  std::uint64_t seed = 1;
  int threads = 1;
  std::vector<std::string> overrides;  // --option NAME=VALUE

  void AddTo(CLI::App& cmd) {
    cmd.add_option("--detector", name, DetectorFlagHelp())->capture_default_str();
    model_flag =
        cmd.add_option("--model", model, "Reward-model file (JSON) of crba")->capture_default_str();
    cmd.add_option("--mode", mode, "fast (random selection) or native (exhaustive best k)")
        ->capture_default_str();
    cmd.add_option("--seed", seed, "Seed of every random draw; same seed, same result")
        ->capture_default_str();
    cmd.add_option("--threads", threads, "Threads the regions are spread over, 1..64 (results do not change)")
        ->capture_default_str();
    AddDetectorOptionFlag(cmd, overrides);
  }

  // Throws Error naming the flag when a value is bad.
  detector::Options ToOptions() const {
    detector::Options options;
    options.mode = detector::ModeFromString(mode);
    if (threads < 1 || threads > 64) throw Error("--threads: " + std::to_string(threads) + " is not in [1, 64]");
    options.threads = threads;
    ApplyDetectorOptions(overrides, options);
    options.Validate();
    return options;
  }

  // The detector the flags name, its model loaded and checked. Throws Error naming the flag.
  std::unique_ptr<detector::GlassDetector> Make() const {
    CheckModelFlag(name, model_flag, "--model");  // the name is checked here too
    detector::DetectorConfig config;
    config.options = ToOptions();
    config.reward_model_path = model;
    try {
      return detector::MakeDetector(name, config);
    } catch (const Error& e) {
      throw Error("--detector " + name + ": " + e.what());
    }
  }

  // `--model` is crba's reward model: given with another detector it would be ignored.
  static void CheckModelFlag(const std::string& name, const CLI::Option* model_flag,
                             const std::string& flag) {
    if (model_flag == nullptr || model_flag->count() == 0) return;
    detector::CheckRewardModelGiven(name, flag);
  }
};

}  // namespace glassbot::cli
