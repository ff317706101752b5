// Feature maps, once per frame: colour conversions, box filters, morphological max/min for the
// Michelson contrast, and a distance transform to the nearest specular highlight.
#include "features.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "glassbot/error.hpp"

namespace glassbot::detector::internal {

int ScaledLength(double reference_px, double scale, int min_px) {
  return std::max(min_px, static_cast<int>(std::lround(reference_px * scale)));
}

double MichelsonContrast(double i_max, double i_min) {
  const double sum = i_max + i_min;
  return sum > 0.0 ? (i_max - i_min) / sum : 0.0;
}

FeatureMaps ComputeFeatureMaps(const cv::Mat& bgr, const Options& options) {
  if (bgr.empty()) throw Error("image: empty (0 x 0 pixels)");
  if (bgr.type() != CV_8UC3) {
    throw Error("image: type " + std::to_string(bgr.type()) + " is not 8-bit 3-channel BGR");
  }
  FeatureMaps maps;
  maps.scale = bgr.cols / options.reference_width_px;
  const int smooth = ScaledLength(options.smoothing_px, maps.scale);
  const int patch = 2 * ScaledLength(options.patch_radius_px, maps.scale) + 1;

  // chroma and luma from one conversion; node values are local means so pixel noise cancels
  cv::Mat ycrcb;
  cv::cvtColor(bgr, ycrcb, cv::COLOR_BGR2YCrCb);
  cv::Mat channels[3];
  cv::split(ycrcb, channels);
  channels[0].convertTo(maps.intensity, CV_32F);
  channels[1].convertTo(maps.cr, CV_32F);
  channels[2].convertTo(maps.cb, CV_32F);
  cv::blur(maps.cr, maps.cr, cv::Size(smooth, smooth));
  cv::blur(maps.cb, maps.cb, cv::Size(smooth, smooth));

  // HSV saturation S = 255 (max - min) / max, without the hue the detector does not use
  cv::Mat saturation8(bgr.size(), CV_8U);
  for (int y = 0; y < bgr.rows; ++y) {
    const cv::Vec3b* in = bgr.ptr<cv::Vec3b>(y);
    std::uint8_t* out = saturation8.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      const int hi = std::max({in[x][0], in[x][1], in[x][2]});
      const int lo = std::min({in[x][0], in[x][1], in[x][2]});
      out[x] = hi == 0 ? 0 : static_cast<std::uint8_t>((255 * (hi - lo) + hi / 2) / hi);
    }
  }
  saturation8.convertTo(maps.saturation, CV_32F);

  // local Michelson contrast from the patch's max and min intensity (separable morphology)
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(patch, patch));
  cv::Mat i_max, i_min;
  cv::dilate(channels[0], i_max, kernel);
  cv::erode(channels[0], i_min, kernel);
  maps.michelson.create(bgr.size(), CV_32F);
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* hi = i_max.ptr<std::uint8_t>(y);
    const std::uint8_t* lo = i_min.ptr<std::uint8_t>(y);
    float* out = maps.michelson.ptr<float>(y);
    for (int x = 0; x < bgr.cols; ++x) out[x] = static_cast<float>(MichelsonContrast(hi[x], lo[x]));
  }

  // specular highlights: bright, unsaturated and well above the local mean (cf. [9])
  const int window = ScaledLength(options.highlight_window_px, maps.scale);
  cv::Mat local_mean;
  cv::blur(maps.intensity, local_mean, cv::Size(window, window));
  maps.highlight.create(bgr.size(), CV_8U);
  for (int y = 0; y < bgr.rows; ++y) {
    const float* luma = maps.intensity.ptr<float>(y);
    const float* mean = local_mean.ptr<float>(y);
    const std::uint8_t* sat = saturation8.ptr<std::uint8_t>(y);
    std::uint8_t* out = maps.highlight.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      const bool is_highlight = luma[x] >= options.highlight_min_intensity &&
                                sat[x] <= options.highlight_max_saturation &&
                                luma[x] - mean[x] >= options.highlight_min_excess;
      out[x] = is_highlight ? 255 : 0;
    }
  }
  if (cv::countNonZero(maps.highlight) == 0) {
    // no highlight at all: every point is "far", a distance no Gaussian reward survives
    maps.highlight_distance = cv::Mat(bgr.size(), CV_32F, cv::Scalar(1e6));
  } else {
    cv::distanceTransform(maps.highlight == 0, maps.highlight_distance, cv::DIST_L2, cv::DIST_MASK_3);
    maps.highlight_distance *= 1.0 / maps.scale;
  }
  cv::blur(maps.saturation, maps.saturation, cv::Size(smooth, smooth));
  return maps;
}

bool SampleNormalizedPatch(const cv::Mat& intensity, int x, int y, int radius, int samples,
                           float* out) {
  const int n = samples * samples;
  double sum = 0.0;
  for (int j = 0; j < samples; ++j) {
    const int py = std::clamp(y - radius + (2 * radius * j) / (samples - 1), 0, intensity.rows - 1);
    const float* row = intensity.ptr<float>(py);
    for (int i = 0; i < samples; ++i) {
      const int px =
          std::clamp(x - radius + (2 * radius * i) / (samples - 1), 0, intensity.cols - 1);
      out[j * samples + i] = row[px];
      sum += row[px];
    }
  }
  const double mean = sum / n;
  double norm2 = 0.0;
  for (int i = 0; i < n; ++i) {
    out[i] = static_cast<float>(out[i] - mean);
    norm2 += static_cast<double>(out[i]) * out[i];
  }
  // below ~1 grey level of spread the correlation is noise
  if (norm2 < n * 1.0) {
    std::fill(out, out + n, 0.0f);
    return false;
  }
  const float inv = static_cast<float>(1.0 / std::sqrt(norm2));
  for (int i = 0; i < n; ++i) out[i] *= inv;
  return true;
}

double NormalizedCrossCorrelation(const float* a, const float* b, int size) {
  float dot = 0.0f;
  for (int i = 0; i < size; ++i) dot += a[i] * b[i];
  return std::clamp(static_cast<double>(dot), -1.0, 1.0);
}

}  // namespace glassbot::detector::internal
