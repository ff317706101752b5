// Feature maps (paper section II), computed once per frame: YCrCb, a specular-highlight map and
// its distance transform; and the per-point feature values
// (box-smoothed Cr, Cb, saturation, local Michelson contrast, NCC patches) read from them.
#pragma once

#include <opencv2/core.hpp>

#include "glassbot/detector/options.hpp"

namespace glassbot::detector::internal {

// The brightest pixel of the ring around each pixel: the band, `band` px thick, just outside the
// rectangle of half sides half_x, half_y centred on it (the highlight test).
struct HighlightRing {
  cv::Mat side_max_x, side_max_y;  // CV_8U: maxima over the top/bottom and left/right sides
  int offset_x = 0, offset_y = 0;  // from a pixel to the middle of its left/right, top/bottom sides
  void Compute(const cv::Mat& luma, int half_x, int half_y, int band);
  int Max(int x, int y) const;
};

struct FeatureMaps {
  double scale = 1.0;          // image width / Options::reference_width_px
  cv::Mat bgr;                 // the input, CV_8UC3 (shared, not copied)
  cv::Mat ycrcb;               // CV_8UC3: Y (intensity), Cr, Cb
  cv::Mat highlight;           // CV_8U, 255 where a specular highlight pixel is
  cv::Mat highlight_distance;  // CV_32F, distance to the nearest highlight, reference px, on a
                               // lattice of highlight_step px (the cue is coarse: a Gaussian of
                               // tens of px), which keeps the transform cheap
  int highlight_step = 1;
  cv::Mat patch_max, patch_min;  // CV_8U: Y's max and min over the patch around each pixel
                                 // (clamped to the image), for Michelson contrast
  int smooth_radius = 1;       // half side of the box that smooths Cr, Cb, saturation at a point
  int patch_radius = 1;        // half side of the Michelson and NCC patches
  cv::Mat luma;                // CV_8U scratch: Y
  HighlightRing rings[2];      // scratch: the upright and the lying ring of the highlight test
};

// The features of one point.
struct PointFeatures {
  float cr = 0, cb = 0;          // box means, 8-bit units
  float saturation = 0;          // box mean of HSV saturation, [0, 255]
  float michelson = 0;           // (Imax - Imin) / (Imax + Imin) over the patch, [0, 1]
  float highlight_distance = 0;  // reference px
};

// Throws Error unless `bgr` is a non-empty CV_8UC3 image.
void CheckImage(const cv::Mat& bgr);

// A length given at the reference width, in pixels of this image; at least min_px.
int ScaledLength(double reference_px, double scale, int min_px = 1);

// (Imax - Imin) / (Imax + Imin); 0 for a black patch.
double MichelsonContrast(double i_max, double i_min);

// HSV saturation 255 (max - min) / max of one BGR pixel.
int Saturation(const cv::Vec3b& bgr);

// Computes the maps of `bgr` into `maps`, reusing its buffers: frames of one size (a camera
// stream) then allocate nothing, and fresh memory costs a page fault per 4 kB, which on a
// virtual machine took longer than computing the maps. Throws Error if bgr is empty or not
// CV_8UC3.
void ComputeFeatureMaps(const cv::Mat& bgr, const Options& options, FeatureMaps& maps);
// The same into new maps.
FeatureMaps ComputeFeatureMaps(const cv::Mat& bgr, const Options& options);

PointFeatures SampleFeatures(const FeatureMaps& maps, int x, int y);

// Samples samples x samples intensities on an evenly spaced lattice spanning the square of
// half side `radius` around (x, y) (clamped to the image), then makes them zero-mean and of unit
// norm so that a dot product of two patches is their normalized cross-correlation. Returns false
// (and zeros) for a flat patch, whose NCC is undefined.
bool SampleNormalizedPatch(const FeatureMaps& maps, int x, int y, int samples, float* out);

// NCC of two patches made by SampleNormalizedPatch: their dot product, in [-1, 1].
double NormalizedCrossCorrelation(const float* a, const float* b, int size);

}  // namespace glassbot::detector::internal
