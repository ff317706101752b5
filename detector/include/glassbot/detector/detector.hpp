// The collective-reward based detector of semi-transparent objects (paper sections III-IV):
// feature maps, point nodes, Cr-Cb clustering, support fitness, selection of k suitably-fit
// exterior points, feature rewards, collective rewards, the ensemble and the region scan.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "glassbot/detector/detection.hpp"
#include "glassbot/detector/options.hpp"
#include "glassbot/detector/overlay.hpp"
#include "glassbot/detector/reward_model.hpp"

namespace glassbot::detector {

class Detector {
 public:
  // Throws Error if the options are invalid.
  explicit Detector(RewardModel model, Options options = {});

  // bgr: CV_8UC3, any size > 0; throws Error on an empty image or another type.
  // Same image + seed => same result, for any Options::threads.
  Detection Detect(const cv::Mat& bgr, std::uint64_t seed) const;

  const Options& options() const { return options_; }
  const RewardModel& model() const { return model_; }

 private:
  RewardModel model_;
  Options options_;
};

// Ground truth in the detector's terms: same grid and interior nodes as Detect; a node is
// transparent where mask (CV_8UC1, nonzero = transparent) is nonzero; a region's ratio is its
// share of glass pixels, highlighted above the detection ratio (the rule of every per-pixel
// detector, DetectFromGlassPixels). Throws Error on an empty mask or another type.
Detection DetectFromMask(const cv::Mat& mask, const Options& options);

}  // namespace glassbot::detector
