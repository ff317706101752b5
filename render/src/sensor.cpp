// A cheap webcam: lens blur, cos^4-like vignetting, read noise and optional JPEG compression.
#include "sensor.hpp"

#include <random>
#include <vector>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace glassbot::render::internal {

void SensorModel::Apply(cv::Mat& bgr, std::uint64_t seed) {
  if (!enabled()) return;
  if (options_.blur_sigma_px > 0)
    cv::GaussianBlur(bgr, bgr, cv::Size(0, 0), options_.blur_sigma_px);
  if (options_.vignetting > 0 || options_.noise_sigma > 0) {
    bgr.convertTo(work_, CV_32FC3);
    if (options_.vignetting > 0) {
      if (gain_.size() != bgr.size()) {
        // radial falloff, 1 at the centre, 1 - vignetting in the corners
        gain_.create(bgr.size(), CV_32FC3);
        const double cx = 0.5 * (bgr.cols - 1), cy = 0.5 * (bgr.rows - 1);
        const double r2_max = cx * cx + cy * cy;
        for (int y = 0; y < bgr.rows; ++y)
          for (int x = 0; x < bgr.cols; ++x) {
            const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / r2_max;
            const float g = static_cast<float>(1.0 - options_.vignetting * r2 * r2 * 0.5 -
                                               options_.vignetting * r2 * 0.5);
            gain_.at<cv::Vec3f>(y, x) = {g, g, g};
          }
      }
      cv::multiply(work_, gain_, work_);
    }
    if (options_.noise_sigma > 0) {
      // the seeded engine picks the state of OpenCV's fast generator, so noise stays cheap
      std::mt19937_64 engine(seed);
      cv::RNG rng(engine());
      noise_.create(bgr.size(), CV_32FC3);
      rng.fill(noise_, cv::RNG::NORMAL, 0.0, options_.noise_sigma);
      work_ += noise_;
    }
    work_.convertTo(bgr, CV_8UC3);  // rounds and saturates
  }
  if (options_.jpeg_quality > 0) {
    std::vector<std::uint8_t> bytes;
    cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, options_.jpeg_quality});
    cv::imdecode(bytes, cv::IMREAD_COLOR, &bgr);
  }
}

}  // namespace glassbot::render::internal
