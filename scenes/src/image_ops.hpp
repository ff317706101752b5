// Small image helpers shared by the procedural textures and the 2-D synthetic data: periodic
// noise (so tiles repeat without seams), wrap-around blur and drawing, colour conversions.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>

namespace glassbot::scenes::internal {

// splitmix64 finaliser: a well-mixed 64-bit hash, used to derive independent seeds.
std::uint64_t Mix64(std::uint64_t x);

// Smooth noise that repeats with period (width, height): `cells_x` x `cells_y` Gaussian values
// on a torus, interpolated bicubically. CV_32FC1, zero mean, unit standard deviation.
cv::Mat PeriodicNoise(int width, int height, int cells_x, int cells_y, std::mt19937_64& rng);

// Sum of periodic octaves starting at `cells` per side, each octave doubling the cells and
// multiplying the amplitude by `gain`. Square tile, CV_32FC1 with unit standard deviation.
cv::Mat FractalNoise(int size, int cells, int octaves, double gain, std::mt19937_64& rng);

// Non-periodic smooth noise for an image of the given size: Gaussian white noise blurred with
// `sigma_px`, rescaled to unit standard deviation. CV_32FC1.
cv::Mat SmoothNoise(cv::Size size, double sigma_px, std::mt19937_64& rng);

// Gaussian blur treating the image as a torus (keeps tiles seamless).
cv::Mat BlurPeriodic(const cv::Mat& image, double sigma_px);

// sRGB transfer function (IEC 61966-2-1) on one value in [0, 1], both directions.
float SrgbToLinear(float v);
float LinearToSrgb(float v);

// Linear RGB in [0, 1] (Eigen, RGB order) to a cv::Vec3f in sRGB-encoded BGR order, and back.
cv::Vec3f LinearRgbToSrgbBgr(const Eigen::Vector3f& rgb);
Eigen::Vector3f SrgbBgrToLinearRgb(const cv::Vec3f& bgr);

// Float BGR image with linear values in [0, 1] to 8-bit sRGB BGR (clamped, rounded).
cv::Mat LinearToSrgb8(const cv::Mat& linear_bgr);

// A colour from hue (deg), saturation and value in [0, 1], sRGB-encoded BGR in [0, 1].
cv::Vec3f HsvToBgr(double hue_deg, double saturation, double value);

}  // namespace glassbot::scenes::internal
