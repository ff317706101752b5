// Feature maps, once per frame (colour conversion, highlight map, a coarse
// distance transform), and the per-point features read from them.
#include "features.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <opencv2/imgproc.hpp>

#include "glassbot/error.hpp"

namespace glassbot::detector::internal {

namespace {
// Cell side of the highlight-distance lattice, reference px: far below the Gaussian's sigma
// (tens of px), so the quantisation does not show in the reward, and 4x cheaper than 4 px.
constexpr double kHighlightLatticePx = 8.0;
}  // namespace

int ScaledLength(double reference_px, double scale, int min_px) {
  return std::max(min_px, static_cast<int>(std::lround(reference_px * scale)));
}

double MichelsonContrast(double i_max, double i_min) {
  const double sum = i_max + i_min;
  return sum > 0.0 ? (i_max - i_min) / sum : 0.0;
}

int Saturation(const cv::Vec3b& bgr) {
  const int hi = std::max({bgr[0], bgr[1], bgr[2]});
  const int lo = std::min({bgr[0], bgr[1], bgr[2]});
  return hi == 0 ? 0 : (255 * (hi - lo) + hi / 2) / hi;
}

void HighlightRing::Compute(const cv::Mat& luma, int half_x, int half_y, int band) {
  // each side of the ring is a rectangle (the top and bottom ones cover the corners); its
  // maximum for every pixel is a dilation, read at the offset of that side (a rectangle
  // reaching past the image counts its pixels inside only)
  cv::dilate(luma, side_max_x, cv::Mat::ones(band, 2 * (half_x + band) + 1, CV_8U));
  cv::dilate(luma, side_max_y, cv::Mat::ones(2 * half_y + 1, band, CV_8U));
  offset_x = half_x + 1 + band / 2;
  offset_y = half_y + 1 + band / 2;
}

int HighlightRing::Max(int x, int y) const {
  // a side past the image edge has no pixel to count
  int ring = 0;
  const auto side = [&ring](const cv::Mat& max, int row, int col) {
    if (row >= 0 && row < max.rows && col >= 0 && col < max.cols)
      ring = std::max<int>(ring, max.at<std::uint8_t>(row, col));
  };
  side(side_max_x, y - offset_y, x);
  side(side_max_x, y + offset_y, x);
  side(side_max_y, y, x - offset_x);
  side(side_max_y, y, x + offset_x);
  return ring;
}

FeatureMaps ComputeFeatureMaps(const cv::Mat& bgr, const Options& options) {
  FeatureMaps maps;
  ComputeFeatureMaps(bgr, options, maps);
  return maps;
}

void CheckImage(const cv::Mat& bgr) {
  if (bgr.empty()) throw Error("image: empty (0 x 0 pixels)");
  if (bgr.type() != CV_8UC3) {
    throw Error("image: type " + std::to_string(bgr.type()) + " is not 8-bit 3-channel BGR");
  }
}

void ComputeFeatureMaps(const cv::Mat& bgr, const Options& options, FeatureMaps& maps) {
  CheckImage(bgr);
  maps.bgr = bgr;
  maps.scale = bgr.cols / options.reference_width_px;
  maps.smooth_radius = ScaledLength(options.smoothing_px, maps.scale) / 2;
  maps.patch_radius = ScaledLength(options.patch_radius_px, maps.scale);
  cv::cvtColor(bgr, maps.ycrcb, cv::COLOR_BGR2YCrCb);
  cv::Mat& luma = maps.luma;
  cv::extractChannel(maps.ycrcb, luma, 0);

  // specular highlights (cf. [9]): small, bright, unsaturated, locally maximal spots. A pixel
  // is one when it is brighter by highlight_min_excess than every pixel of a ring around it,
  // the band just outside a window x 2 window rectangle centred on it, upright or lying: a
  // spot or a short streak that fits in the rectangle stands out all round. A white wall or a
  // long stripe reaches into both rings; so does a bright texture cell beside other bright
  // cells (white tiles between grout lines), which a top-hat (Y minus its opening) took for
  // highlights: on validation renders 96 % of its pixels lay off glass and a quarter of the
  // glass-free views had some; of the rings', 22 % and 5 %. The band is a sixth of the window
  // thick (3 px at least), so a thin grout line cannot cover it.
  const int window = ScaledLength(options.highlight_window_px, maps.scale) | 1;
  const int half = window / 2;
  const int band = std::max(3, window / 6) | 1;
  maps.rings[0].Compute(maps.luma, half, 2 * half, band);
  maps.rings[1].Compute(maps.luma, 2 * half, half, band);
  // the patch extremes of Michelson contrast for every pixel at once (separable rectangle
  // filters), instead of a patch scan per node; pixels outside the image do not count
  const cv::Mat patch = cv::getStructuringElement(
      cv::MORPH_RECT, cv::Size(2 * maps.patch_radius + 1, 2 * maps.patch_radius + 1));
  cv::dilate(luma, maps.patch_max, patch);
  cv::erode(luma, maps.patch_min, patch);
  maps.highlight.create(bgr.size(), CV_8U);
  maps.highlight.setTo(0);
  bool any = false;
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* l = luma.ptr<std::uint8_t>(y);
    const cv::Vec3b* pixels = bgr.ptr<cv::Vec3b>(y);
    std::uint8_t* h = maps.highlight.ptr<std::uint8_t>(y);
    for (int x = 0; x < bgr.cols; ++x) {
      // most pixels fail the cheap brightness test first
      if (l[x] < options.highlight_min_intensity) continue;
      if (l[x] - maps.rings[0].Max(x, y) < options.highlight_min_excess &&
          l[x] - maps.rings[1].Max(x, y) < options.highlight_min_excess)
        continue;
      if (Saturation(pixels[x]) > options.highlight_max_saturation) continue;
      h[x] = 255;
      any = true;
    }
  }

  // distance to the nearest highlight on a coarse lattice: a cell holds a highlight if any of
  // its pixels does
  maps.highlight_step = ScaledLength(kHighlightLatticePx, maps.scale);
  const cv::Size coarse((bgr.cols + maps.highlight_step - 1) / maps.highlight_step,
                        (bgr.rows + maps.highlight_step - 1) / maps.highlight_step);
  if (!any) {
    // no highlight at all: every point is "far", a distance no Gaussian reward survives
    maps.highlight_distance.create(coarse, CV_32F);
    maps.highlight_distance.setTo(1e6);
    return;
  }
  cv::Mat cells = cv::Mat::zeros(coarse, CV_8U);
  for (int y = 0; y < bgr.rows; ++y) {
    const std::uint8_t* h = maps.highlight.ptr<std::uint8_t>(y);
    std::uint8_t* c = cells.ptr<std::uint8_t>(y / maps.highlight_step);
    for (int x = 0; x < bgr.cols; ++x) c[x / maps.highlight_step] |= h[x];
  }
  cv::distanceTransform(cells == 0, maps.highlight_distance, cv::DIST_L2, cv::DIST_MASK_5);
  maps.highlight_distance *= maps.highlight_step / maps.scale;
}

PointFeatures SampleFeatures(const FeatureMaps& maps, int x, int y) {
  PointFeatures f;
  // box means of Cr, Cb and saturation: node values that pixel noise does not move
  const int r = maps.smooth_radius;
  const int x0 = std::max(0, x - r), x1 = std::min(maps.bgr.cols - 1, x + r);
  const int y0 = std::max(0, y - r), y1 = std::min(maps.bgr.rows - 1, y + r);
  int cr = 0, cb = 0, saturation = 0;
  for (int v = y0; v <= y1; ++v) {
    const cv::Vec3b* ycc = maps.ycrcb.ptr<cv::Vec3b>(v);
    const cv::Vec3b* bgr = maps.bgr.ptr<cv::Vec3b>(v);
    for (int u = x0; u <= x1; ++u) {
      cr += ycc[u][1];
      cb += ycc[u][2];
      saturation += Saturation(bgr[u]);
    }
  }
  const float n = static_cast<float>((x1 - x0 + 1) * (y1 - y0 + 1));
  f.cr = cr / n;
  f.cb = cb / n;
  f.saturation = saturation / n;

  // local Michelson contrast of the intensity over the patch
  f.michelson = static_cast<float>(
      MichelsonContrast(maps.patch_max.at<std::uint8_t>(y, x), maps.patch_min.at<std::uint8_t>(y, x)));
  f.highlight_distance =
      maps.highlight_distance.at<float>(y / maps.highlight_step, x / maps.highlight_step);
  return f;
}

bool SampleNormalizedPatch(const FeatureMaps& maps, int x, int y, int samples, float* out) {
  const int n = samples * samples;
  const int radius = maps.patch_radius;
  // lattice offsets once; clamping only matters within `radius` of the border
  int xs[16], ys[16];
  for (int i = 0; i < samples; ++i) {
    const int offset = -radius + (2 * radius * i) / (samples - 1);
    xs[i] = std::clamp(x + offset, 0, maps.ycrcb.cols - 1);
    ys[i] = std::clamp(y + offset, 0, maps.ycrcb.rows - 1);
  }
  const int step = static_cast<int>(maps.ycrcb.step1());
  const std::uint8_t* data = maps.ycrcb.data;
  int sum = 0;
  for (int j = 0; j < samples; ++j) {
    const std::uint8_t* row = data + static_cast<size_t>(ys[j]) * step;
    for (int i = 0; i < samples; ++i) {
      const int value = row[3 * xs[i]];
      out[j * samples + i] = static_cast<float>(value);
      sum += value;
    }
  }
  const float mean = static_cast<float>(sum) / n;
  float norm2 = 0.0f;
  for (int i = 0; i < n; ++i) {
    out[i] -= mean;
    norm2 += out[i] * out[i];
  }
  // below ~1 grey level of spread the correlation is noise
  if (norm2 < n * 1.0f) {
    std::fill(out, out + n, 0.0f);
    return false;
  }
  const float inv = 1.0f / std::sqrt(norm2);
  for (int i = 0; i < n; ++i) out[i] *= inv;
  return true;
}

double NormalizedCrossCorrelation(const float* a, const float* b, int size) {
  // Eigen's dot product is vectorised (a plain float loop is not, without -ffast-math)
  const float dot = Eigen::Map<const Eigen::VectorXf>(a, size).dot(Eigen::Map<const Eigen::VectorXf>(b, size));
  return std::clamp(static_cast<double>(dot), -1.0, 1.0);
}

}  // namespace glassbot::detector::internal
