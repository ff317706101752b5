// Trivial baselines the trained detector has to beat (issue 5): every node background, and a
// per-pixel threshold on HSV saturation alone (glass lowers saturation, paper section II),
// scored on the detector's own nodes and regions so the figures compare one to one.
#pragma once

#include <string>
#include <vector>

#include "glassbot/detector/evaluation.hpp"
#include "glassbot/detector/options.hpp"

namespace glassbot::detector {

struct SaturationBaseline {
  int threshold = 0;  // a node is transparent when its pixel's HSV saturation is below this, [0, 256]
};

// The threshold with the best node-level F1 over the data sets at DIRS. Throws Error for a bad
// data set.
SaturationBaseline FitSaturationBaseline(const std::vector<std::string>& dataset_dirs,
                                         const Options& options);

// Scores the baseline on the data set at DIR like Evaluate scores the detector.
EvalResult EvaluateSaturationBaseline(const std::string& dataset_dir, SaturationBaseline baseline,
                                      const Options& options);

// Every node background: node and region F1 are 0; the counts show how much glass there is.
EvalResult EvaluateAllBackground(const std::string& dataset_dir, const Options& options);

}  // namespace glassbot::detector
