// Periodic noise, wrap-around blur and colour conversions for textures and synthetic data.
#include "image_ops.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "glassbot/error.hpp"

namespace glassbot::scenes::internal {
namespace {

void NormaliseToUnitStd(cv::Mat& m) {
  cv::Scalar mean, stddev;
  cv::meanStdDev(m, mean, stddev);
  m -= mean[0];
  if (stddev[0] > 1e-12) m /= stddev[0];
}

}  // namespace

std::uint64_t Mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

cv::Mat PeriodicNoise(int width, int height, int cells_x, int cells_y, std::mt19937_64& rng) {
  GLASSBOT_CHECK(width > 0 && height > 0 && cells_x > 0 && cells_y > 0);
  cv::Mat small(cells_y, cells_x, CV_32F);
  cv::RNG cv_rng(rng());
  cv_rng.fill(small, cv::RNG::NORMAL, 0.0, 1.0);
  cv::Mat out;
  if (cells_x == width && cells_y == height) {
    out = small;
  } else {
    // inverse map dst -> src with pixel centres aligned, on the cells wrapped by the two cells
    // a bicubic tap reaches beyond the edge: that closes the torus (column `width` samples the
    // same source point as column 0), and keeps warpAffine on its fast path, which a tap
    // outside the source leaves for a per-tap border lookup (every pixel, for a few cells)
    constexpr int kReach = 2;
    cv::Mat wrapped;
    cv::copyMakeBorder(small, wrapped, kReach, kReach, kReach, kReach, cv::BORDER_WRAP);
    const double sx = static_cast<double>(cells_x) / width;
    const double sy = static_cast<double>(cells_y) / height;
    cv::Matx23d M(sx, 0, 0.5 * sx - 0.5 + kReach, 0, sy, 0.5 * sy - 0.5 + kReach);
    cv::warpAffine(wrapped, out, M, cv::Size(width, height),
                   cv::INTER_CUBIC | cv::WARP_INVERSE_MAP, cv::BORDER_WRAP);
  }
  NormaliseToUnitStd(out);
  return out;
}

cv::Mat FractalNoise(int size, int cells, int octaves, double gain, std::mt19937_64& rng) {
  cv::Mat sum = cv::Mat::zeros(size, size, CV_32F);
  double amplitude = 1.0;
  for (int o = 0; o < octaves && cells <= size; ++o, cells *= 2, amplitude *= gain) {
    sum += amplitude * PeriodicNoise(size, size, cells, cells, rng);
  }
  NormaliseToUnitStd(sum);
  return sum;
}

cv::Mat SmoothNoise(cv::Size size, double sigma_px, std::mt19937_64& rng) {
  cv::Mat noise(size, CV_32F);
  cv::RNG cv_rng(rng());
  cv_rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.0);
  if (sigma_px > 0.3) {
    // blur at a quarter resolution for large sigmas: same field statistics, far cheaper
    if (sigma_px > 6.0 && size.width >= 16 && size.height >= 16) {
      cv::Mat small(size.height / 4 + 1, size.width / 4 + 1, CV_32F);
      cv_rng.fill(small, cv::RNG::NORMAL, 0.0, 1.0);
      cv::GaussianBlur(small, small, cv::Size(), sigma_px / 4.0, 0, cv::BORDER_REFLECT);
      cv::resize(small, noise, size, 0, 0, cv::INTER_LINEAR);
    } else {
      cv::GaussianBlur(noise, noise, cv::Size(), sigma_px, 0, cv::BORDER_REFLECT);
    }
  }
  NormaliseToUnitStd(noise);
  return noise;
}

cv::Mat BlurPeriodic(const cv::Mat& image, double sigma_px) {
  if (sigma_px <= 0.0) return image.clone();
  const int pad =
      std::min({static_cast<int>(std::ceil(3.0 * sigma_px)) + 1, image.cols, image.rows});
  cv::Mat padded, blurred;
  cv::copyMakeBorder(image, padded, pad, pad, pad, pad, cv::BORDER_WRAP);
  cv::GaussianBlur(padded, blurred, cv::Size(), sigma_px, 0, cv::BORDER_REFLECT);
  return blurred(cv::Rect(pad, pad, image.cols, image.rows)).clone();
}

float SrgbToLinear(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

float LinearToSrgb(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

cv::Vec3f LinearRgbToSrgbBgr(const Eigen::Vector3f& rgb) {
  return {LinearToSrgb(rgb.z()), LinearToSrgb(rgb.y()), LinearToSrgb(rgb.x())};
}

Eigen::Vector3f SrgbBgrToLinearRgb(const cv::Vec3f& bgr) {
  return {SrgbToLinear(bgr[2]), SrgbToLinear(bgr[1]), SrgbToLinear(bgr[0])};
}

cv::Mat LinearToSrgb8(const cv::Mat& linear_bgr) {
  GLASSBOT_CHECK(linear_bgr.type() == CV_32FC3);
  // a 4096-entry table of the transfer function: exact to well under one 8-bit level
  static const std::array<std::uint8_t, 4096> kTable = [] {
    std::array<std::uint8_t, 4096> t{};
    for (int i = 0; i < 4096; ++i)
      t[i] = static_cast<std::uint8_t>(std::lround(255.0f * LinearToSrgb(i / 4095.0f)));
    return t;
  }();
  cv::Mat out(linear_bgr.size(), CV_8UC3);
  linear_bgr.forEach<cv::Vec3f>([&](const cv::Vec3f& v, const int* pos) {
    cv::Vec3b& o = out.at<cv::Vec3b>(pos[0], pos[1]);
    for (int c = 0; c < 3; ++c) {
      const float x = std::clamp(v[c], 0.0f, 1.0f);
      o[c] = kTable[static_cast<int>(x * 4095.0f + 0.5f)];
    }
  });
  return out;
}

cv::Vec3f HsvToBgr(double hue_deg, double saturation, double value) {
  cv::Mat hsv(1, 1, CV_32FC3,
              cv::Scalar(std::fmod(std::fmod(hue_deg, 360.0) + 360.0, 360.0),
                         std::clamp(saturation, 0.0, 1.0), std::clamp(value, 0.0, 1.0)));
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3f>(0, 0);
}

}  // namespace glassbot::scenes::internal
