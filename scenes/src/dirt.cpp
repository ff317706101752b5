// The dirt layer of glass: dust as thresholded fractal noise with fine grit, dried water streaks
// running down the surface, and fingerprint smudges (oval blobs with faint ridge rings), all
// drawn on a torus so the tile repeats without seams.
#include "glassbot/scenes/dirt.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "glassbot/error.hpp"
#include "image_ops.hpp"
#include "random_draws.hpp"

namespace glassbot::scenes {
namespace {

using internal::BlurPeriodic;
using internal::FractalNoise;
using internal::Uniform;

// dust: a film whose density drifts over the surface (a smooth field between 0.4 and 1 of
// `coverage`), heavier blotches where a finer field peaks, and grit (sparse specks)
cv::Mat Dust(double coverage, int n, std::mt19937_64& rng) {
  const cv::Mat drift = FractalNoise(n, 3, 3, 0.5, rng);     // unit variance, ~20 cm features
  const cv::Mat blotches = FractalNoise(n, 12, 3, 0.6, rng);  // ~5 cm features
  cv::Mat film = 0.7 + 0.3 * drift;
  cv::max(film, 0.4, film);
  cv::min(film, 1.0, film);
  cv::Mat heavy = (blotches - 1.2) * 0.8;  // the top tenth or so of the finer field
  cv::max(heavy, 0.0, heavy);
  cv::Mat dust = coverage * (film + heavy);
  cv::Mat grit(n, n, CV_32F);
  cv::RNG cv_rng(rng());
  cv_rng.fill(grit, cv::RNG::UNIFORM, 0.0, 1.0);
  cv::threshold(grit, grit, 1.0 - 0.01 * coverage, 1.0, cv::THRESH_BINARY);
  return dust + 0.8 * BlurPeriodic(grit, 0.5);
}

// dried streaks: thin vertical runs of varying density, a few per tile
void Streaks(cv::Mat& dust, double coverage, std::mt19937_64& rng) {
  const int n = dust.cols;
  const int count = static_cast<int>(std::lround(12.0 * coverage));
  cv::Mat streaks = cv::Mat::zeros(n, n, CV_32F);
  for (int i = 0; i < count; ++i) {
    const double x = Uniform(rng, 0, n), y0 = Uniform(rng, 0, n);
    const double length = Uniform(rng, 0.15, 0.6) * n, width = Uniform(rng, 0.6, 2.0);
    const double strength = Uniform(rng, 0.2, 0.5), wobble = Uniform(rng, 0.0, 3.0);
    const int steps = static_cast<int>(length);
    for (int s = 0; s < steps; ++s) {
      const double y = y0 + s;
      const double xs = x + wobble * std::sin(s * 0.05 + i);
      const double fade = 1.0 - static_cast<double>(s) / steps;  // thins out where it ran dry
      for (int dx = -3; dx <= 3; ++dx) {
        const int col = ((static_cast<int>(std::lround(xs)) + dx) % n + n) % n;
        const int row = (static_cast<int>(y) % n + n) % n;
        const double w = std::exp(-0.5 * (dx * dx) / (width * width));
        float& value = streaks.at<float>(row, col);
        value = std::max(value, static_cast<float>(strength * fade * w));
      }
    }
  }
  dust += BlurPeriodic(streaks, 0.7);
}

// fingerprints: oval smudges about 2 cm long with ridge rings, each a greasy film that is
// densest at its core; `count` of them on the tile, wrapped at its edges
cv::Mat Fingerprints(double density, double scale_m, int n, std::mt19937_64& rng) {
  cv::Mat prints = cv::Mat::zeros(n, n, CV_32F);
  const double px_per_m = n / scale_m;
  const int count = static_cast<int>(std::lround(density * 15.0 * scale_m * scale_m / 0.36));
  for (int i = 0; i < count; ++i) {
    const double cx = Uniform(rng, 0, n), cy = Uniform(rng, 0, n);
    const double a = Uniform(rng, 0.009, 0.013) * px_per_m;  // semi-axes of the oval (m -> px)
    const double b = a * Uniform(rng, 0.65, 0.85);
    const double angle = Uniform(rng, 0.0, std::numbers::pi);
    const double strength = Uniform(rng, 0.35, 0.8);
    const double ridge_px = std::max(1.2, 0.0009 * px_per_m);  // ridges 0.5 mm apart, resolved
                                                               // where the tile is fine enough
    const double c = std::cos(angle), s = std::sin(angle);
    const int reach = static_cast<int>(std::ceil(a)) + 1;
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        const double u = (dx * c + dy * s) / a, v = (-dx * s + dy * c) / b;
        const double r = std::sqrt(u * u + v * v);
        if (r > 1.0) continue;
        const double film = (1.0 - r * r) * strength;
        const double ridges = 0.6 + 0.4 * std::cos(2.0 * std::numbers::pi * r * a / ridge_px);
        const int row = ((static_cast<int>(std::lround(cy)) + dy) % n + n) % n;
        const int col = ((static_cast<int>(std::lround(cx)) + dx) % n + n) % n;
        float& value = prints.at<float>(row, col);
        value = std::max(value, static_cast<float>(film * ridges));
      }
    }
  }
  return BlurPeriodic(prints, 0.5);
}

}  // namespace

cv::Mat MakeDirtTile(const Dirt& dirt, int size_px) {
  if (size_px < 8 || size_px > 4096)
    throw Error("dirt tile size " + std::to_string(size_px) + " px must be in [8, 4096]");
  const int n = size_px;
  // one engine per layer, so more fingerprints never move the dust
  std::mt19937_64 dust_rng(internal::Mix64(dirt.seed * 2 + 1));
  std::mt19937_64 print_rng(internal::Mix64(dirt.seed * 2 + 2));
  cv::Mat dust = cv::Mat::zeros(n, n, CV_32F), prints = cv::Mat::zeros(n, n, CV_32F);
  if (dirt.dust > 0.0f) {
    dust = Dust(dirt.dust, n, dust_rng);
    Streaks(dust, dirt.dust, dust_rng);
  }
  if (dirt.fingerprints > 0.0f) prints = Fingerprints(dirt.fingerprints, dirt.scale_m, n, print_rng);
  cv::Mat tile;
  const cv::Mat zero = cv::Mat::zeros(n, n, CV_32F);
  cv::merge(std::vector<cv::Mat>{dust, prints, zero}, tile);
  tile.convertTo(tile, CV_8UC3, 255.0);  // saturating
  return tile;
}

}  // namespace glassbot::scenes
