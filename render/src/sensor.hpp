// The optional sensor model: optics blur, vignetting, seeded gaussian noise, JPEG round trip.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "glassbot/render/renderer.hpp"

namespace glassbot::render::internal {

class SensorModel {
 public:
  explicit SensorModel(const Options& options) : options_(options) {}
  bool enabled() const {
    return options_.noise_sigma > 0 || options_.blur_sigma_px > 0 || options_.vignetting > 0 ||
           options_.jpeg_quality > 0;
  }
  // Applies the model in place to a CV_8UC3 image; the same image and seed give the same result.
  void Apply(cv::Mat& bgr, std::uint64_t seed);

 private:
  Options options_;
  cv::Mat gain_;     // vignetting gain per pixel (CV_32FC3), rebuilt when the size changes
  cv::Mat work_;     // CV_32FC3 scratch
  cv::Mat noise_;    // CV_32FC3 scratch
};

}  // namespace glassbot::render::internal
