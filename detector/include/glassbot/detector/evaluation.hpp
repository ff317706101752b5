// Evaluation of a reward model on a labelled data set: node-level and region-level precision,
// recall and F1 against the masks, in the detector's own grid and nodes.
#pragma once

#include <cstdint>
#include <string>

#include "glassbot/detector/detection.hpp"
#include "glassbot/detector/options.hpp"
#include "glassbot/detector/reward_model.hpp"

namespace glassbot::detector {

struct Scores {
  long true_positives = 0, false_positives = 0, false_negatives = 0, true_negatives = 0;
  double Precision() const;  // 0 when nothing was predicted positive
  double Recall() const;     // 0 when nothing is positive
  double F1() const;
  void Add(bool predicted, bool truth);
};

struct EvalResult {
  int images = 0;
  Scores nodes;    // a node is truly transparent where its mask pixel is nonzero
  Scores regions;  // a region truly holds glass when > threshold of its interior nodes are on glass
  double mean_total_ms = 0.0;    // mean Detect time per image
  double median_total_ms = 0.0;
};

// Adds one image's detection against its ground truth (DetectFromMask, same options).
void Accumulate(const Detection& predicted, const Detection& truth, EvalResult& result);

// Runs the detector on every item of the data set at DIR (image i gets seed + i). Throws Error
// for a bad data set.
EvalResult Evaluate(const std::string& dataset_dir, const RewardModel& model, const Options& options,
                    std::uint64_t seed);

}  // namespace glassbot::detector
