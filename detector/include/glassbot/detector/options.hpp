// Options of the collective-reward detector: the region grid, point nodes, clustering, support
// fitness functions and the feature maps. Lengths are pixels at the 640 px reference width and
// scale with the image width, so one set of options serves any resolution.
#pragma once

#include <string>
#include <vector>

#include "glassbot/detector/detection.hpp"

namespace glassbot::detector {

struct Options {
  Mode mode = Mode::kFast;  // kFast: random selection (paper III-B); kNative: exhaustive best k
  int threads = 1;          // regions spread over this many threads, [1, 64]; results identical for any value
  int rows = 3;             // region grid rows, [1, 32] (paper: 3)
  int cols = 4;             // region grid columns, [1, 32] (paper: 4; 12 regions of 1/12 image area)
  double detection_ratio_threshold = 0.25;  // region highlighted when its detection ratio exceeds this, [0, 1)

  double reference_width_px = 640;  // width at which the pixel lengths below hold, > 0
  // Images wider than this are analysed downscaled to this width (area averaging): the
  // paper's resolution, at which the lengths below are set (the shipped model's training
  // images are 320 px wide). A 12-megapixel photograph then shows its cues at about the scale
  // they were learnt at, without its sensor noise and JPEG blocks at full size, and costs what
  // a 640 px frame costs. Regions and nodes are reported in the image's own pixels.
  // 0 = every image at full resolution; else [16, 16384].
  int analysis_width_px = 640;
  double interior_stride_px = 20;   // node spacing inside R (paper: 1 node to 20 px), >= exterior stride
  double exterior_stride_px = 10;   // node spacing outside R (paper: 1 to 10 px), > 0; denser = slower

  int clusters = 8;            // coarse k-means clusters in Cr-Cb, [1, 64]
  int kmeans_iterations = 10;  // k-means iterations, [1, 1000]; coarse clustering needs few
  int kmeans_subsample = 2;    // centres fitted on every n-th lattice node per axis, [1, 8]; 1 = all
  int k = 32;                  // suitably-fit exterior points per interior point, [1, 1024]
  double sigma_c = 1.5;        // eq. (2) std of the cluster-rank difference, > 0
  double sigma_d = 24.0;       // eq. (2) std of the Cr-Cb centre distance, 8-bit units, > 0
  double sigma_distance_px = 120;  // distance fitness W_D: std of the image distance, > 0
  double mask_offset_px = 40;      // rejection mask centred at (p_i.x, p_i.y + this) (paper: 40)
  int min_candidates = 16;         // fewer exterior nodes in the mask: grow it, [1, 4096]
  double mask_growth = 1.5;        // factor by which the mask grows, > 1

  double smoothing_px = 5;     // box filter side for node Cr, Cb, saturation, > 0; suppresses noise
  double patch_radius_px = 12; // half side of the Michelson and NCC patches, > 0 (12 beat 6 and 20
                               // on held-out renders: texture needs room to show its contrast)
  int ncc_samples = 5;         // NCC patch samples per side, [2, 15]; more = slower, finer
  double highlight_min_intensity = 215;   // highlight pixel: intensity Y at least this, [0, 255]
  double highlight_max_saturation = 70;   // and HSV saturation at most this, [0, 255]
  double highlight_min_excess = 35;       // and Y above every pixel of a ring around it (just
                                          // outside a window x 2 window rectangle, upright or
                                          // lying) by this, [0, 255]
  double highlight_window_px = 31;        // that window's side, > 0: a spot or a short streak
                                          // that fits inside and stands out all round is a
                                          // highlight; a bright area reaching into both rings
                                          // (a white wall, a long stripe, a white tile between
                                          // grout lines) is not

  // Throws glassbot::Error naming the field and the broken bound.
  void Validate() const;

  // Sets the numeric field called `name` (as spelled above, e.g. "sigma_d") from `value`; throws
  // Error naming both when the name is unknown or the value is not a number of the field's type.
  // The result is not validated (call Validate once all overrides are in).
  void Set(const std::string& name, const std::string& value);
  // The names Set accepts, in declaration order.
  static std::vector<std::string> FieldNames();

  bool operator==(const Options&) const = default;
};

}  // namespace glassbot::detector
