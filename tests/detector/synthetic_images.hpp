// Hand-made test images: procedural textured backgrounds with a pasted "glass" patch (tinted,
// blurred, refracted, lower contrast, with a specular highlight) or an opaque patch.
// Independent of the synth2d generator, so the detector's tests stand on their own.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace glassbot::detector::testing {

enum class Background { kTiles = 0, kStripes, kBlobs, kBricks, kCount };

inline cv::Vec3b RandomColour(std::mt19937_64& rng, int lo = 40, int hi = 220) {
  std::uniform_int_distribution<int> c(lo, hi);
  return cv::Vec3b(c(rng), c(rng), c(rng));
}

// A textured background of the given family, with mild sensor noise.
inline cv::Mat MakeBackground(int width, int height, Background family, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  cv::Mat image(height, width, CV_8UC3);
  const double scale = width / 640.0;
  const cv::Vec3b a = RandomColour(rng), b = RandomColour(rng), c = RandomColour(rng);
  switch (family) {
    case Background::kTiles: {
      const int tile = std::max(4, static_cast<int>(40 * scale));
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) image.at<cv::Vec3b>(y, x) = ((x / tile + y / tile) % 2) ? a : b;
      break;
    }
    case Background::kStripes: {
      const double period = std::max(4.0, 24 * scale);
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const double t = 0.5 + 0.5 * std::sin(2 * M_PI * (x + 0.4 * y) / period);
          image.at<cv::Vec3b>(y, x) = a * t + b * (1 - t);
        }
      break;
    }
    case Background::kBlobs: {
      cv::Mat noise(std::max(2, height / 8), std::max(2, width / 8), CV_8UC3);
      for (int y = 0; y < noise.rows; ++y)
        for (int x = 0; x < noise.cols; ++x) noise.at<cv::Vec3b>(y, x) = (rng() % 2) ? a : c;
      cv::resize(noise, image, image.size(), 0, 0, cv::INTER_CUBIC);
      break;
    }
    case Background::kBricks:
    default: {
      image.setTo(cv::Scalar(c[0], c[1], c[2]));
      const int bw = std::max(6, static_cast<int>(60 * scale)), bh = std::max(3, static_cast<int>(24 * scale));
      const int mortar = std::max(1, static_cast<int>(3 * scale));
      for (int row = 0; row * bh < height; ++row) {
        for (int x0 = -(row % 2) * bw / 2; x0 < width; x0 += bw) {
          const cv::Vec3b brick = (rng() % 2) ? a : b;
          cv::rectangle(image, cv::Rect(x0 + mortar, row * bh + mortar, bw - 2 * mortar, bh - 2 * mortar),
                        cv::Scalar(brick[0], brick[1], brick[2]), cv::FILLED);
        }
      }
    }
  }
  cv::Mat noise(image.size(), CV_16SC3);
  cv::theRNG().state = seed + 1;
  cv::randn(noise, 0, 3);
  cv::Mat out;
  image.convertTo(out, CV_16SC3);
  out += noise;
  out.convertTo(image, CV_8UC3);
  return image;
}

// Pastes a glass patch into rect: the background behind it displaced (refraction), blurred,
// pulled toward its mean (lower contrast), tinted; one specular highlight. Marks mask with 255.
inline void PasteGlass(cv::Mat& image, cv::Mat& mask, const cv::Rect& rect, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double scale = image.cols / 640.0;
  cv::Mat behind = image(rect).clone();
  const int shift = std::max(1, static_cast<int>(6 * scale));
  cv::Mat map_x(rect.size(), CV_32F), map_y(rect.size(), CV_32F);
  for (int y = 0; y < rect.height; ++y)
    for (int x = 0; x < rect.width; ++x) {
      map_x.at<float>(y, x) = x + shift * std::sin(y * 0.15 / scale);
      map_y.at<float>(y, x) = y + shift * 0.5 * std::cos(x * 0.12 / scale);
    }
  cv::Mat refracted;
  cv::remap(behind, refracted, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REFLECT);
  const int blur = 2 * std::max(1, static_cast<int>(3 * scale)) + 1;
  cv::GaussianBlur(refracted, refracted, cv::Size(blur, blur), 0);
  const cv::Scalar mean = cv::mean(refracted);
  const cv::Vec3b tint = RandomColour(rng, 150, 255);
  cv::Mat glass;
  cv::addWeighted(refracted, 0.55, cv::Mat(rect.size(), CV_8UC3, mean), 0.25, 0, glass);
  cv::addWeighted(glass, 1.0, cv::Mat(rect.size(), CV_8UC3, cv::Scalar(tint[0], tint[1], tint[2])), 0.2, 0, glass);
  const cv::Point spot(rect.width / 3, rect.height / 4);
  cv::ellipse(glass, spot, cv::Size(std::max(1, rect.width / 14), std::max(1, rect.height / 7)), 20, 0, 360,
              cv::Scalar(252, 252, 252), cv::FILLED, cv::LINE_AA);
  glass.copyTo(image(rect));
  mask(rect).setTo(255);
}

// Pastes an opaque, textured object (not glass) into rect.
inline void PasteOpaque(cv::Mat& image, const cv::Rect& rect, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const cv::Vec3b colour = RandomColour(rng, 20, 235);
  image(rect).setTo(cv::Scalar(colour[0], colour[1], colour[2]));
  const int step = std::max(3, rect.width / 6);
  for (int x = rect.x; x < rect.x + rect.width; x += step) {
    cv::line(image, cv::Point(x, rect.y), cv::Point(x, rect.y + rect.height - 1),
             cv::Scalar(colour[0] / 2, colour[1] / 2, colour[2] / 2), std::max(1, step / 4));
  }
}

struct SyntheticImage {
  cv::Mat bgr;
  cv::Mat mask;  // 255 = glass
};

// A background with an optional glass patch and an optional opaque patch at the given rects.
inline SyntheticImage MakeScene(int width, int height, Background family, std::uint64_t seed,
                                const cv::Rect* glass, const cv::Rect* opaque) {
  SyntheticImage scene;
  scene.bgr = MakeBackground(width, height, family, seed);
  scene.mask = cv::Mat::zeros(height, width, CV_8U);
  if (opaque != nullptr) PasteOpaque(scene.bgr, *opaque, seed + 7);
  if (glass != nullptr) PasteGlass(scene.bgr, scene.mask, *glass, seed + 13);
  return scene;
}

}  // namespace glassbot::detector::testing
