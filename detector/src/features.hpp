// Per-frame feature maps (paper section II), each computed once per image: Cr, Cb, saturation,
// intensity, specular highlights and their distance transform, local Michelson contrast.
#pragma once

#include <opencv2/core.hpp>

#include "glassbot/detector/options.hpp"

namespace glassbot::detector::internal {

struct FeatureMaps {
  double scale = 1.0;   // image width / Options::reference_width_px
  cv::Mat cr, cb;       // CV_32F, YCrCb chroma, box-smoothed, 8-bit units
  cv::Mat saturation;   // CV_32F, HSV saturation, box-smoothed, [0, 255]
  cv::Mat intensity;    // CV_32F, luma Y, unsmoothed (the NCC patches sample it)
  cv::Mat michelson;    // CV_32F, (Imax - Imin) / (Imax + Imin) over the patch, [0, 1]
  cv::Mat highlight;    // CV_8U, 255 where a specular highlight pixel is
  cv::Mat highlight_distance;  // CV_32F, distance to the nearest highlight, reference px
};

// A length given at the reference width, in pixels of this image; at least min_px.
int ScaledLength(double reference_px, double scale, int min_px = 1);

// (Imax - Imin) / (Imax + Imin); 0 for a black patch.
double MichelsonContrast(double i_max, double i_min);

// Throws Error if bgr is empty or not CV_8UC3.
FeatureMaps ComputeFeatureMaps(const cv::Mat& bgr, const Options& options);

// Samples samples x samples intensities on an evenly spaced lattice spanning the square of
// half side `radius` around (x, y) (clamped to the image), then makes them zero-mean and of unit
// norm so that a dot product of two patches is their normalized cross-correlation. Returns false
// (and zeros) for a flat patch, whose NCC is undefined.
bool SampleNormalizedPatch(const cv::Mat& intensity, int x, int y, int radius, int samples,
                           float* out);

// NCC of two patches made by SampleNormalizedPatch: their dot product, in [-1, 1].
double NormalizedCrossCorrelation(const float* a, const float* b, int size);

}  // namespace glassbot::detector::internal
