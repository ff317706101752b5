// 2-D synthetic training images: a floor/wall background made of perspective-warped texture
// tiles under uneven light, then glass, opaque and shadow patches painted far to near, then the
// camera (blur, colour cast, noise, JPEG). Glass is composited from the cues of paper section II.
#include "glassbot/scenes/synth2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/scenes/texture.hpp"
#include "image_ops.hpp"

namespace glassbot::scenes {
namespace internal {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kTilePx = 256;   // texture tile resolution for the background surfaces
constexpr int kSuper = 2;      // supersampling of the background warp (anti-aliasing)
constexpr int kPolyShift = 4;  // fixed-point bits for anti-aliased polygon filling
constexpr std::uint8_t kLabelOpaque = 1, kLabelGlass = 2;

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double Uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }
  int Int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }
  double Sign() { return Chance(0.5) ? 1.0 : -1.0; }
  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

// The image being painted: float BGR in [0, 1] (sRGB-encoded, as a camera stores it), the same
// without glass (optional), and per-pixel ownership for the mask and the patch list.
struct Canvas {
  cv::Mat img;
  cv::Mat clean;
  cv::Mat labels;   // CV_8UC1
  cv::Mat owner;    // CV_16UC1: 1 + patch index, 0 = background
  double px = 1.0;  // pixels per pixel at the 640 px reference width
};

// One patch before painting: its outline and what the painter needs to know of its geometry.
struct Item {
  std::string kind;
  bool glass = false;
  bool shadow = false;
  std::vector<cv::Point2f> outline;  // closed polygon, image coordinates
  float bottom = 0;                  // y where it meets the floor (painting order)
  cv::Point2f centre;                // ellipse/spill centre; bottle axis at its base
  float half_width = 0;              // bottle body radius; ellipse/spill x semi-axis
  float height = 0;                  // bottle height
  std::vector<std::pair<cv::Point2f, cv::Point2f>> edges;  // pane edges (for highlights, frame)
  bool framed = false;
};

// ---------------------------------------------------------------------------------------------
// colours

cv::Vec3f Hsv(double h, double s, double v) { return HsvToBgr(h, s, v); }

Texture RandomTexture(TextureKind kind, Random& r) {
  Texture t;
  t.kind = kind;
  t.seed = r.engine()();
  cv::Vec3f a, b;
  switch (kind) {
    case TextureKind::kTiles: {
      const double h = r.Uniform(0, 360), v = r.Uniform(0.5, 0.95);
      a = Hsv(h, r.Uniform(0.0, 0.25), v);
      b = r.Chance(0.3) ? Hsv(r.Uniform(0, 360), r.Uniform(0.1, 0.5), r.Uniform(0.2, 0.8))
                        : Hsv(h, r.Uniform(0.0, 0.15), v * r.Uniform(0.45, 0.85));
      break;
    }
    case TextureKind::kWood: {
      const double h = r.Uniform(18, 42), v = r.Uniform(0.35, 0.8);
      a = Hsv(h, r.Uniform(0.3, 0.7), v);
      b = Hsv(h + r.Uniform(-6, 6), r.Uniform(0.4, 0.8), v * r.Uniform(0.45, 0.75));
      break;
    }
    case TextureKind::kCarpet: {
      const double h = r.Uniform(0, 360), v = r.Uniform(0.2, 0.65);
      a = Hsv(h, r.Uniform(0.05, 0.5), v);
      b = Hsv(h + r.Uniform(-40, 40), r.Uniform(0.05, 0.5), v * r.Uniform(0.6, 1.3));
      break;
    }
    case TextureKind::kBrick: {
      a = r.Chance(0.7) ? Hsv(r.Uniform(4, 28), r.Uniform(0.35, 0.7), r.Uniform(0.3, 0.65))
                        : Hsv(r.Uniform(20, 60), r.Uniform(0.0, 0.12), r.Uniform(0.4, 0.75));
      b = Hsv(r.Uniform(20, 50), r.Uniform(0.02, 0.15), r.Uniform(0.5, 0.85));
      break;
    }
    case TextureKind::kStripes: {
      a = Hsv(r.Uniform(0, 360), r.Uniform(0.05, 0.7), r.Uniform(0.3, 0.95));
      b = r.Chance(0.5) ? Hsv(r.Uniform(0, 360), r.Uniform(0.05, 0.7), r.Uniform(0.3, 0.95))
                        : a * r.Uniform(0.5, 0.8);
      break;
    }
    case TextureKind::kPoster:
    default: {
      a = Hsv(r.Uniform(20, 60), r.Uniform(0.0, 0.15), r.Uniform(0.7, 0.95));
      b = Hsv(r.Uniform(0, 360), r.Uniform(0.4, 0.9), r.Uniform(0.25, 0.8));
      break;
    }
  }
  t.color_a = SrgbBgrToLinearRgb(a);
  t.color_b = SrgbBgrToLinearRgb(b);
  return t;
}

cv::Mat TileFloat(const Texture& t, int size) {
  cv::Mat f;
  MakeTextureTile(t, size).convertTo(f, CV_32FC3, 1.0 / 255.0);
  return f;
}

// ---------------------------------------------------------------------------------------------
// drawing helpers

std::vector<cv::Point> ToFixed(const std::vector<cv::Point2f>& pts, cv::Point2f offset = {}) {
  std::vector<cv::Point> out;
  out.reserve(pts.size());
  const float s = static_cast<float>(1 << kPolyShift);
  for (const auto& p : pts)
    out.emplace_back(std::lround((p.x - offset.x) * s), std::lround((p.y - offset.y) * s));
  return out;
}

// anti-aliased coverage of a polygon in `roi`, CV_32FC1 in [0, 1]
cv::Mat Coverage(const std::vector<cv::Point2f>& outline, const cv::Rect& roi) {
  cv::Mat m = cv::Mat::zeros(roi.size(), CV_8U);
  std::vector<std::vector<cv::Point>> polys{ToFixed(outline, cv::Point2f(roi.tl()))};
  cv::fillPoly(m, polys, 255, cv::LINE_AA, kPolyShift);
  cv::Mat f;
  m.convertTo(f, CV_32F, 1.0 / 255.0);
  return f;
}

cv::Rect BoundsOf(const std::vector<cv::Point2f>& pts, int margin, cv::Size image) {
  cv::Rect r = cv::boundingRect(pts);
  r.x -= margin;
  r.y -= margin;
  r.width += 2 * margin + 1;
  r.height += 2 * margin + 1;
  return r & cv::Rect(0, 0, image.width, image.height);
}

cv::Mat Times(const cv::Mat& m, const cv::Scalar& k) {
  cv::Mat out;
  cv::multiply(m, k, out);
  return out;
}

cv::Mat Replicate3(const cv::Mat& m) {
  cv::Mat out;
  cv::merge(std::vector<cv::Mat>{m, m, m}, out);
  return out;
}

// dst = dst * (1 - alpha) + src * alpha on a float BGR ROI
void Blend(cv::Mat dst, const cv::Mat& src, const cv::Mat& alpha) {
  cv::Mat a3 = Replicate3(alpha);
  cv::Mat out = dst.mul(cv::Scalar::all(1.0) - a3) + src.mul(a3);
  out.copyTo(dst);
}

// marks the pixels a patch owns (coverage >= 0.5)
void Claim(Canvas& c, const cv::Rect& roi, const cv::Mat& alpha, std::uint8_t label, int id) {
  cv::Mat owned = alpha >= 0.5f;
  c.labels(roi).setTo(label, owned);
  c.owner(roi).setTo(id, owned);
}

cv::Point2f Lerp(cv::Point2f a, cv::Point2f b, float t) { return a + (b - a) * t; }

// ---------------------------------------------------------------------------------------------
// background

struct Background {
  std::string layout;
  std::vector<TextureKind> surfaces;
  std::vector<float> floor_top;  // per column: first floor row (height = no floor in the column)
};

// renders one repeating texture through the homography H (image -> texture pixel), supersampled
// kSuper x kSuper per output pixel against aliasing of the minified far floor
cv::Mat WarpSurface(const cv::Mat& tile, const cv::Matx33d& H_tex_img, cv::Size size) {
  const cv::Matx33d S(1.0 / kSuper, 0, 0.5 / kSuper - 0.5, 0, 1.0 / kSuper, 0.5 / kSuper - 0.5, 0,
                      0, 1);
  cv::Mat big, out;
  cv::warpPerspective(tile, big, H_tex_img * S, size * kSuper,
                      cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_WRAP);
  cv::resize(big, out, size, 0, 0, cv::INTER_AREA);
  return out;
}

// a floor seen from a camera looking forward and down: the image rectangle maps to a trapezoid
// of the texture plane, wider far away (top), rotated and shifted at random
cv::Matx33d FloorMap(cv::Size s, Random& r) {
  const double wb = r.Uniform(1.2, 4.5);           // repeats across the bottom row
  const double wt = wb * r.Uniform(1.6, 3.6);      // repeats across the top row
  const double depth = wb * r.Uniform(1.2, 3.0);   // repeats from bottom to top row
  const double shift = r.Uniform(-0.3, 0.3) * wt;  // camera not square to the pattern
  const double angle = r.Chance(0.5) ? r.Uniform(-0.15, 0.15) : r.Uniform(0, 2 * kPi);
  const double ox = r.Uniform(0, 1), oy = r.Uniform(0, 1);
  cv::Point2f img[4] = {{0, 0},
                        {static_cast<float>(s.width), 0},
                        {static_cast<float>(s.width), static_cast<float>(s.height)},
                        {0, static_cast<float>(s.height)}};
  const double ca = std::cos(angle), sa = std::sin(angle);
  auto tex = [&](double u, double v) {
    return cv::Point2f(static_cast<float>(kTilePx * (ca * u - sa * v + ox)),
                       static_cast<float>(kTilePx * (sa * u + ca * v + oy)));
  };
  cv::Point2f t[4] = {tex(shift - wt / 2, -depth), tex(shift + wt / 2, -depth), tex(wb / 2, 0),
                      tex(-wb / 2, 0)};
  return cv::getPerspectiveTransform(img, t);
}

// a wall seen nearly frontally: mild keystone and yaw, small roll
cv::Matx33d WallMap(cv::Size s, Random& r) {
  const double w = r.Uniform(1.2, 5.0);
  const double aspect = static_cast<double>(s.height) / s.width;
  const double left_h = w * aspect * r.Uniform(0.85, 1.15);
  const double right_h = left_h * r.Uniform(0.8, 1.25);
  const double roll = r.Uniform(-0.04, 0.04);
  const double ox = r.Uniform(0, 1), oy = r.Uniform(0, 1);
  const double cr = std::cos(roll), sr = std::sin(roll);
  auto tex = [&](double u, double v) {
    return cv::Point2f(static_cast<float>(kTilePx * (cr * u - sr * v + ox)),
                       static_cast<float>(kTilePx * (sr * u + cr * v + oy)));
  };
  cv::Point2f img[4] = {{0, 0},
                        {static_cast<float>(s.width), 0},
                        {static_cast<float>(s.width), static_cast<float>(s.height)},
                        {0, static_cast<float>(s.height)}};
  cv::Point2f t[4] = {tex(0, (left_h - right_h) / 2), tex(w, 0), tex(w, right_h),
                      tex(0, left_h - (left_h - right_h) / 2)};
  return cv::getPerspectiveTransform(img, t);
}

// a family for a surface: floors prefer floor-like families and walls wall-like ones, when the
// allowed list has any
TextureKind PickFamily(const std::vector<TextureKind>& allowed, bool floor, Random& r) {
  std::vector<TextureKind> preferred;
  for (TextureKind k : allowed) {
    const bool floor_like = k == TextureKind::kTiles || k == TextureKind::kWood ||
                            k == TextureKind::kCarpet || k == TextureKind::kStripes;
    const bool wall_like = k != TextureKind::kCarpet && k != TextureKind::kWood;
    if (floor ? floor_like : wall_like) preferred.push_back(k);
  }
  const auto& from = (preferred.empty() || r.Chance(0.15)) ? allowed : preferred;
  return from[r.Int(0, static_cast<int>(from.size()) - 1)];
}

Background PaintBackground(Canvas& c, const Synth2dOptions& o, Random& r) {
  const int W = o.width, H = o.height;
  const cv::Size size(W, H);
  const cv::Rect full(0, 0, W, H);
  const float fw = static_cast<float>(W), fh = static_cast<float>(H);
  Background bg;
  const double u = r.Uniform(0, 1);
  bg.layout = u < 0.3 ? "floor" : u < 0.45 ? "wall" : u < 0.85 ? "floor_wall" : "corner";

  // the floor/wall boundary as a polyline across the image
  std::vector<cv::Point2f> boundary;
  if (bg.layout == "floor") {
    boundary = {{0, -1}, {fw, -1}};
  } else if (bg.layout == "wall") {
    boundary = {{0, fh + 1}, {fw, fh + 1}};
  } else if (bg.layout == "floor_wall") {
    const float yl = static_cast<float>(r.Uniform(0.12, 0.55)) * fh;
    boundary = {{0, yl}, {fw, yl + static_cast<float>(r.Uniform(-0.15, 0.15)) * fh}};
  } else {
    const float xc = static_cast<float>(r.Uniform(0.25, 0.75)) * fw;
    const float yc = static_cast<float>(r.Uniform(0.15, 0.4)) * fh;
    boundary = {{0, yc + static_cast<float>(r.Uniform(0.08, 0.3)) * fh},
                {xc, yc},
                {fw, yc + static_cast<float>(r.Uniform(0.08, 0.3)) * fh}};
  }

  const bool has_floor = bg.layout != "wall";
  const bool has_wall = bg.layout != "floor";
  cv::Mat img(size, CV_32FC3, cv::Scalar::all(0));
  cv::Mat floor_alpha = cv::Mat::zeros(size, CV_32F);
  if (has_floor) {
    const TextureKind fam = PickFamily(o.families, true, r);
    bg.surfaces.push_back(fam);
    img = WarpSurface(TileFloat(RandomTexture(fam, r), kTilePx), FloorMap(size, r), size) *
          r.Uniform(0.75, 1.1);
    std::vector<cv::Point2f> poly = boundary;
    poly.push_back({fw, fh + 2});
    poly.push_back({0, fh + 2});
    floor_alpha = Coverage(poly, full);
  }
  if (has_wall) {
    const TextureKind fam = PickFamily(o.families, false, r);
    bg.surfaces.push_back(fam);
    cv::Mat tile = TileFloat(RandomTexture(fam, r), kTilePx);
    cv::Mat wall = WarpSurface(tile, WallMap(size, r), size) * r.Uniform(0.7, 1.1);
    if (bg.layout == "corner") {
      // the second wall: same material, other orientation and light
      cv::Mat right = WarpSurface(tile, WallMap(size, r), size) * r.Uniform(0.6, 1.1);
      const float xc = boundary[1].x;
      Blend(right, wall, Coverage({{-2, -2}, {xc, -2}, {xc, fh + 2}, {-2, fh + 2}}, full));
      wall = right;
    }
    Blend(img, wall, 1.0 - floor_alpha);
    // skirting board along the boundary
    if (has_floor && r.Chance(0.5)) {
      const float hb = static_cast<float>(c.px * r.Uniform(4, 14));
      std::vector<cv::Point2f> band = boundary;
      for (auto it = boundary.rbegin(); it != boundary.rend(); ++it)
        band.push_back({it->x, it->y - hb});
      const cv::Vec3f colour = r.Chance(0.5)
                                   ? Hsv(0, 0, r.Uniform(0.6, 0.95))
                                   : Hsv(r.Uniform(0, 60), r.Uniform(0, 0.5), r.Uniform(0.1, 0.6));
      Blend(img, cv::Mat(size, CV_32FC3, cv::Scalar(colour[0], colour[1], colour[2])),
            Coverage(band, full));
    }
    // ambient occlusion: the floor darkens towards the wall
    if (has_floor) {
      cv::Mat ao;
      cv::GaussianBlur(1.0 - floor_alpha, ao, cv::Size(), c.px * r.Uniform(6, 20));
      img = img.mul(Replicate3(1.0 - r.Uniform(0.1, 0.35) * ao.mul(floor_alpha)));
    }
  }
  c.img = img;

  // uneven light: broad blotches, a gradient, vignetting
  cv::Mat light = 1.0 + r.Uniform(0.04, 0.18) * SmoothNoise(c.img.size(), W / 4.0, r.engine());
  const double gx = r.Uniform(-0.25, 0.25), gy = r.Uniform(-0.25, 0.25);
  const double vig = r.Uniform(0.0, 0.35);
  for (int y = 0; y < H; ++y) {
    float* l = light.ptr<float>(y);
    const double ny = 2.0 * y / H - 1.0;
    for (int x = 0; x < W; ++x) {
      const double nx = 2.0 * x / W - 1.0;
      l[x] *=
          static_cast<float>((1.0 + gx * nx + gy * ny) * (1.0 - vig * 0.5 * (nx * nx + ny * ny)));
    }
  }
  c.img = c.img.mul(Replicate3(light));

  // floor top per column
  bg.floor_top.assign(W, static_cast<float>(H));
  for (int x = 0; x < W; ++x) {
    const float bx = x + 0.5f;
    for (std::size_t k = 0; k + 1 < boundary.size(); ++k) {
      const auto& p = boundary[k];
      const auto& q = boundary[k + 1];
      if (bx >= p.x && bx <= q.x) {
        bg.floor_top[x] = std::clamp(p.y + (q.y - p.y) * (bx - p.x) / (q.x - p.x), 0.0f, fh);
      }
    }
  }
  return bg;
}

// ---------------------------------------------------------------------------------------------
// shapes

// y of a random point standing on the floor at column x (anywhere below the floor top; for a
// wall-only image anywhere in the lower part: the floor is just out of view)
float StandY(const Background& bg, float x, int H, Random& r, double lo = 0.08, double hi = 1.15) {
  const int col = std::clamp(static_cast<int>(x), 0, static_cast<int>(bg.floor_top.size()) - 1);
  float top = bg.floor_top[col];
  if (top >= H - 1) top = 0.45f * H;
  return static_cast<float>(top + r.Uniform(lo, 1.0) * (hi * H - top));
}

Item MakePaneItem(const Background& bg, cv::Size s, Random& r) {
  Item it;
  it.kind = "pane";
  const float W = static_cast<float>(s.width), H = static_cast<float>(s.height);
  const float w = static_cast<float>(r.Uniform(0.18, 0.8)) * W;
  const float x0 = static_cast<float>(r.Uniform(-0.15, 1.0)) * W - 0.5f * w;
  const float x1 = x0 + w;
  const float yb0 = StandY(bg, x0, s.height, r, 0.2, 1.25);
  const float yb1 = yb0 + static_cast<float>(r.Uniform(-0.08, 0.08)) * H;
  const float hl = static_cast<float>(r.Uniform(0.45, 1.6)) * H;
  const float hr = hl * static_cast<float>(r.Uniform(0.75, 1.33));
  const float lean = static_cast<float>(r.Uniform(-0.03, 0.03)) * W;
  const cv::Point2f bl(x0, yb0), br(x1, yb1), tr(x1 + lean, yb1 - hr), tl(x0 + lean, yb0 - hl);
  it.outline = {tl, tr, br, bl};
  it.edges = {{tl, bl}, {tr, br}, {tl, tr}, {bl, br}};
  it.bottom = std::max(yb0, yb1);
  it.centre = (tl + br) * 0.5f;
  it.framed = r.Chance(0.4);
  return it;
}

// radius profile (fraction of the body radius) over height fraction z in [0, 1]
double BottleProfile(int variant, double z, double shoulder, double neck, double taper) {
  switch (variant) {
    case 0: {  // bottle: body, rounded shoulder, neck
      if (z < shoulder) return 1.0;
      if (z < shoulder + 0.18) {
        const double t = (z - shoulder) / 0.18;
        return neck + (1.0 - neck) * 0.5 * (1.0 + std::cos(kPi * t));
      }
      return neck;
    }
    case 1:  // tumbler: straight taper
      return 1.0 + (taper - 1.0) * z;
    default:  // vase: bulging body, narrower mouth
      return 0.75 + 0.35 * std::sin(kPi * std::min(1.0, z * 1.15)) + (taper - 1.0) * 0.3 * z;
  }
}

std::vector<cv::Point2f> LatheOutline(cv::Point2f base, float radius, float height, int variant,
                                      Random& r) {
  const double shoulder = r.Uniform(0.45, 0.68), neck = r.Uniform(0.28, 0.45);
  const double taper = r.Uniform(1.0, 1.35);
  const float ellipse = static_cast<float>(r.Uniform(0.08, 0.3));  // view from above
  const int n = 24;
  std::vector<cv::Point2f> left, right;
  for (int i = 0; i <= n; ++i) {
    const double z = static_cast<double>(i) / n;
    const float rr = radius * static_cast<float>(BottleProfile(variant, z, shoulder, neck, taper));
    const float y = base.y - static_cast<float>(z) * height;
    left.push_back({base.x - rr, y});
    right.push_back({base.x + rr, y});
  }
  std::vector<cv::Point2f> out(left.begin(), left.end());
  // top rim: upper half of the mouth's ellipse
  const float rt = right.back().x - base.x;
  for (int i = 1; i < 12; ++i) {
    const double a = kPi + kPi * i / 12.0;
    out.push_back({base.x + rt * static_cast<float>(std::cos(a)),
                   left.back().y + ellipse * rt * static_cast<float>(std::sin(a))});
  }
  out.insert(out.end(), right.rbegin(), right.rend());
  // base: lower half of the bottom ellipse
  for (int i = 1; i < 12; ++i) {
    const double a = kPi * i / 12.0;
    out.push_back({base.x + radius * static_cast<float>(std::cos(a)),
                   base.y + ellipse * radius * static_cast<float>(std::sin(a))});
  }
  return out;
}

Item MakeBottleItem(const Background& bg, cv::Size s, Random& r, const std::string& kind) {
  Item it;
  it.kind = kind;
  const float x = static_cast<float>(r.Uniform(0.05, 0.95) * s.width);
  const float yb = StandY(bg, x, s.height, r, 0.1, 1.0);
  const float near = std::clamp(yb / s.height, 0.3f, 1.0f);
  it.height = static_cast<float>(r.Uniform(0.2, 0.65)) * s.height * near;
  it.half_width = it.height * static_cast<float>(r.Uniform(0.13, 0.3));
  it.centre = {x, yb};
  it.bottom = yb;
  it.outline = LatheOutline(it.centre, it.half_width, it.height, r.Int(0, 2), r);
  return it;
}

// a blob: ellipse with a few low harmonics on its radius, squashed by perspective
std::vector<cv::Point2f> BlobOutline(cv::Point2f c, float radius, float squash, double wobble,
                                     Random& r) {
  double amp[4], phase[4];
  for (int k = 0; k < 4; ++k) {
    amp[k] = r.Uniform(0, wobble) / (k + 1);
    phase[k] = r.Uniform(0, 2 * kPi);
  }
  std::vector<cv::Point2f> out;
  const int n = 72;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    double f = 1.0;
    for (int k = 0; k < 4; ++k) f += amp[k] * std::cos((k + 2) * a + phase[k]);
    out.push_back({c.x + radius * static_cast<float>(f * std::cos(a)),
                   c.y + squash * radius * static_cast<float>(f * std::sin(a))});
  }
  return out;
}

Item MakeEllipseItem(const Background& bg, cv::Size s, Random& r) {
  Item it;
  it.kind = "ellipse";
  const float x = static_cast<float>(r.Uniform(0.05, 0.95) * s.width);
  const float y = StandY(bg, x, s.height, r, 0.05, 1.0);
  it.half_width = static_cast<float>(r.Uniform(0.06, 0.3) * s.width);
  const float b = it.half_width * static_cast<float>(r.Uniform(0.3, 0.9));
  std::vector<cv::Point> pts;
  cv::ellipse2Poly(cv::Point(std::lround(x * 16), std::lround(y * 16)),
                   cv::Size(std::lround(it.half_width * 16), std::lround(b * 16)),
                   static_cast<int>(r.Uniform(-12, 12)), 0, 360, 5, pts);
  for (const auto& p : pts) it.outline.push_back({p.x / 16.0f, p.y / 16.0f});
  it.centre = {x, y};
  it.bottom = y + b;
  return it;
}

Item MakeSpillItem(const Background& bg, cv::Size s, Random& r, const std::string& kind) {
  Item it;
  it.kind = kind;
  const float x = static_cast<float>(r.Uniform(0.05, 0.95) * s.width);
  const float y = StandY(bg, x, s.height, r, 0.15, 1.0);
  const float near = std::clamp(y / s.height, 0.3f, 1.0f);
  it.half_width = static_cast<float>(r.Uniform(0.06, 0.28) * s.width) * near;
  it.centre = {x, y};
  it.outline =
      BlobOutline(it.centre, it.half_width, static_cast<float>(r.Uniform(0.28, 0.6)), 0.35, r);
  it.bottom = y;
  return it;
}

Item MakeBoxItem(const Background& bg, cv::Size s, Random& r) {
  Item it;
  it.kind = "box";
  const float x = static_cast<float>(r.Uniform(0.0, 1.0) * s.width);
  const float yb = StandY(bg, x, s.height, r, 0.1, 1.05);
  const float near = std::clamp(yb / s.height, 0.3f, 1.0f);
  const float w = static_cast<float>(r.Uniform(0.08, 0.4) * s.width) * near;
  const float h = static_cast<float>(r.Uniform(0.08, 0.45) * s.height) * near;
  const float dx = static_cast<float>(r.Uniform(-0.3, 0.3)) * w;
  const float dy = static_cast<float>(r.Uniform(0.1, 0.35)) * w;
  // front face then the top face receding (dx, -dy): a hexagon outline
  const cv::Point2f bl(x - w / 2, yb), br(x + w / 2, yb), tr(x + w / 2, yb - h),
      tl(x - w / 2, yb - h);
  const cv::Point2f d(dx, -dy);
  if (dx >= 0)
    it.outline = {bl, tl, tl + d, tr + d, br + d, br};
  else
    it.outline = {bl, tl + d, tr + d, tr, br, bl + d};
  it.edges = {{tl, tr}, {tl + d, tr + d}};
  it.centre = {x, yb};
  it.half_width = w / 2;
  it.height = h;
  it.bottom = yb;
  return it;
}

Item MakeFlatItem(const Background& bg, cv::Size s, Random& r) {
  Item it;
  it.kind = "textured";
  const float x = static_cast<float>(r.Uniform(0.0, 1.0) * s.width);
  const float y = StandY(bg, x, s.height, r, 0.0, 1.1);
  const float w = static_cast<float>(r.Uniform(0.1, 0.45) * s.width);
  const float h = w * static_cast<float>(r.Uniform(0.25, 1.2));
  const float skew = static_cast<float>(r.Uniform(-0.25, 0.25)) * w;
  it.outline = {
      {x - w / 2 + skew, y - h}, {x + w / 2 + skew, y - h}, {x + w / 2, y}, {x - w / 2, y}};
  it.centre = {x, y - h / 2};
  it.bottom = y;
  return it;
}

// ---------------------------------------------------------------------------------------------
// glass

// unit gradient of the inside distance (points inward) and the distance itself
void InsideDistance(const cv::Mat& alpha, cv::Mat& dist, cv::Mat& nx, cv::Mat& ny) {
  cv::Mat inside = alpha >= 0.5f;
  cv::distanceTransform(inside, dist, cv::DIST_L2, 3);
  cv::Mat smooth;
  cv::GaussianBlur(dist, smooth, cv::Size(), 1.5);
  cv::Sobel(smooth, nx, CV_32F, 1, 0, 3, 0.125);
  cv::Sobel(smooth, ny, CV_32F, 0, 1, 3, 0.125);
  cv::Mat mag;
  cv::magnitude(nx, ny, mag);
  mag = cv::max(mag, 1e-3);
  nx /= mag;
  ny /= mag;
}

// the highlight strokes of one glass or shiny patch, drawn into `h` (ROI coordinates)
int DrawHighlights(const Item& it, const cv::Rect& roi, double px, Random& r, cv::Mat& h) {
  const cv::Point2f o(roi.tl());
  const int strokes = r.Int(1, 3);
  auto thick = [&] { return std::max(1, static_cast<int>(std::lround(px * r.Uniform(1.0, 4.0)))); };
  auto line = [&](cv::Point2f a, cv::Point2f b, double value, int t) {
    cv::line(h, ToFixed({a - o})[0], ToFixed({b - o})[0], value, t, cv::LINE_AA, kPolyShift);
  };
  for (int k = 0; k < strokes; ++k) {
    const double value = r.Uniform(0.6, 1.8);
    if (it.kind == "pane") {
      const auto& [a, b] = it.edges[r.Int(0, static_cast<int>(it.edges.size()) - 1)];
      const cv::Point2f inward = it.centre - Lerp(a, b, 0.5f);
      const float in_f = static_cast<float>(r.Uniform(0.02, 0.25));
      const float t0 = static_cast<float>(r.Uniform(0.0, 0.6));
      const float t1 = std::min(1.0f, t0 + static_cast<float>(r.Uniform(0.08, 0.45)));
      if (r.Chance(0.6)) {  // a streak along an edge
        line(Lerp(a, b, t0) + inward * in_f, Lerp(a, b, t1) + inward * in_f, value, thick());
      } else {  // the diagonal glare of a window: parallel slanted bars
        const cv::Point2f p = Lerp(a, b, t0) + inward * in_f;
        const cv::Point2f d = (inward + (b - a) * 0.5f) * static_cast<float>(r.Uniform(0.3, 0.9));
        line(p, p + d, value, thick());
        const cv::Point2f gap = (b - a) * static_cast<float>(r.Uniform(0.03, 0.1));
        if (r.Chance(0.6)) line(p + gap, p + gap + d, value * 0.8, thick());
      }
    } else if (it.kind == "bottle" || it.kind == "cylinder" || it.kind == "box") {
      const float side = static_cast<float>(r.Sign() * r.Uniform(0.25, 0.7)) * it.half_width;
      const float z0 = static_cast<float>(r.Uniform(0.05, 0.4));
      const float z1 = z0 + static_cast<float>(r.Uniform(0.1, 0.45));
      const cv::Point2f base = it.centre + cv::Point2f(side, 0);
      line(base - cv::Point2f(0, z0 * it.height), base - cv::Point2f(0, z1 * it.height), value,
           thick());
    } else {  // ellipse, spill, blob: an arc along the rim and small light reflections
      const cv::Point2f c = it.centre - o;
      if (r.Chance(0.5)) {
        const double start = r.Uniform(180, 330);
        const float a = it.half_width * static_cast<float>(r.Uniform(0.55, 0.9));
        cv::ellipse(h, cv::Point(std::lround(c.x * 16), std::lround(c.y * 16)),
                    cv::Size(std::lround(a * 16), std::lround(a * 0.45 * 16)), 0, start,
                    start + r.Uniform(25, 80), value, thick(), cv::LINE_AA, kPolyShift);
      } else {
        const cv::Point2f at =
            c + cv::Point2f(static_cast<float>(r.Uniform(-0.6, 0.6)) * it.half_width,
                            static_cast<float>(r.Uniform(-0.25, 0.25)) * it.half_width);
        const double len = px * r.Uniform(3, 14);
        cv::ellipse(h, cv::Point(std::lround(at.x * 16), std::lround(at.y * 16)),
                    cv::Size(std::lround(len * 16), std::lround(std::max(1.0, len * 0.25) * 16)),
                    r.Uniform(-30, 30), 0, 360, value, cv::FILLED, cv::LINE_AA, kPolyShift);
      }
    }
  }
  return strokes;
}

// screen-blends near-white highlights `h` (ROI, unbounded) into `dst` where `alpha` allows
void ApplyHighlights(cv::Mat dst, cv::Mat h, const cv::Mat& alpha, double px, Random& r) {
  // strokes fade in and out along their length rather than being uniform bars
  cv::Mat fade =
      cv::max(0.75 + 0.6 * SmoothNoise(h.size(), px * r.Uniform(6, 16), r.engine()), 0.0);
  h = h.mul(fade);
  cv::GaussianBlur(h, h, cv::Size(), px * r.Uniform(0.6, 1.6));
  cv::Mat glow;
  cv::GaussianBlur(h, glow, cv::Size(), px * r.Uniform(3.0, 7.0));
  h = cv::min(h + 0.35 * glow, 1.0);
  h = h.mul(alpha);
  const cv::Vec3f light = Hsv(r.Uniform(20, 220), r.Uniform(0.0, 0.08), 1.0);
  // screen blend toward the light colour: 1 - (1 - x)(1 - h L)
  cv::Mat hl = Times(Replicate3(h), cv::Scalar(light[0], light[1], light[2]));
  cv::Mat out = cv::Scalar::all(1.0) - (cv::Scalar::all(1.0) - dst).mul(cv::Scalar::all(1.0) - hl);
  out.copyTo(dst);
}

// Glints on the background (before any patch, so glass shows them refracted like the rest):
// near-white spots and short streaks of a few px at the 640 px reference, each with its glow.
int PaintGlints(Canvas& c, const Synth2dOptions& o, Random& r) {
  const int n = r.Int(1, o.max_glints);
  const double px = c.px;
  cv::Mat h = cv::Mat::zeros(c.img.size(), CV_32F);
  for (int k = 0; k < n; ++k) {
    const cv::Point2d at(r.Uniform(0, c.img.cols), r.Uniform(0, c.img.rows));
    const double length = px * r.Uniform(1.5, 9.0);
    const double width = std::max(0.75, length * r.Uniform(0.2, 1.0));
    cv::ellipse(h, cv::Point(std::lround(at.x * 16), std::lround(at.y * 16)),
                cv::Size(std::lround(length * 16), std::lround(width * 16)), r.Uniform(0, 180), 0,
                360, r.Uniform(0.7, 1.8), cv::FILLED, cv::LINE_AA, kPolyShift);
  }
  ApplyHighlights(c.img, h, cv::Mat::ones(h.size(), CV_32F), px, r);
  return n;
}

void PaintGlass(Canvas& c, const Item& it, int id, const Synth2dOptions& o, Random& r,
                Synth2dPatch& patch) {
  const double px = c.px;
  const double s = r.Uniform(o.strength_min, o.strength_max);
  auto cue = [&](double max) { return s * r.Uniform(0.25, 1.0) * max; };
  patch.strength = s;
  patch.refraction_px = cue(o.refraction_px * px);
  patch.blur_px = cue(o.blur_px * px);
  patch.tint = cue(o.tint);
  patch.veil = cue(o.veil);
  patch.desaturation = cue(o.desaturation);
  const bool is_spill = it.kind == "spill";
  if (is_spill) {  // a thin film: little bending, tint or blur; mostly reflection
    patch.refraction_px *= 0.4;
    patch.blur_px *= 0.4;
    patch.tint *= 0.3;
  }
  const int margin = static_cast<int>(std::ceil(patch.refraction_px * 3 + 3 * patch.blur_px)) + 4;
  const cv::Rect roi = BoundsOf(it.outline, margin, c.img.size());
  if (roi.empty()) return;
  cv::Mat alpha = Coverage(it.outline, roi);
  cv::Mat dist, nx, ny;
  InsideDistance(alpha, dist, nx, ny);

  // refraction: a smooth random field plus a shape-specific lens term, sampled from the
  // whole image so the displaced background can come from outside the patch
  const double amp = patch.refraction_px;
  cv::Mat dx = SmoothNoise(roi.size(), px * r.Uniform(12, 40), r.engine()) * (0.5 * amp);
  cv::Mat dy = SmoothNoise(roi.size(), px * r.Uniform(12, 40), r.engine()) * (0.5 * amp);
  const double shift_x = r.Uniform(-1, 1) * amp, shift_y = r.Uniform(-1, 1) * amp;
  const double lens = r.Uniform(-0.6, 0.9) * s;  // > 0 squeezes the view, < 0 magnifies
  const double edge_amp = (it.kind == "pane" ? 0.4 : 1.5) * amp;
  const double edge_w = px * r.Uniform(3, 10);
  cv::Mat map_x(roi.size(), CV_32F), map_y(roi.size(), CV_32F);
  for (int y = 0; y < roi.height; ++y) {
    for (int x = 0; x < roi.width; ++x) {
      const double gx = x + roi.x, gy = y + roi.y;
      double ox = dx.at<float>(y, x), oy = dy.at<float>(y, x);
      if (it.kind == "pane") {
        ox += shift_x;
        oy += shift_y;
      } else if (it.kind == "bottle") {
        ox -= lens * (gx - it.centre.x);
      } else if (it.kind == "ellipse") {
        ox -= 0.4 * lens * (gx - it.centre.x);
        oy -= 0.4 * lens * (gy - it.centre.y);
      }
      const double e = edge_amp * std::exp(-dist.at<float>(y, x) / edge_w);
      ox += e * nx.at<float>(y, x);
      oy += e * ny.at<float>(y, x);
      map_x.at<float>(y, x) = static_cast<float>(gx + ox);
      map_y.at<float>(y, x) = static_cast<float>(gy + oy);
    }
  }
  cv::Mat seen;
  cv::remap(c.img, seen, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
  if (patch.blur_px > 0.2) cv::GaussianBlur(seen, seen, cv::Size(), patch.blur_px);

  // lower saturation: pull chroma toward luminance
  {
    std::vector<cv::Mat> ch;
    cv::split(seen, ch);
    cv::Mat luma = 0.114 * ch[0] + 0.587 * ch[1] + 0.299 * ch[2];
    for (auto& m : ch) m = luma + (m - luma) * (1.0 - patch.desaturation);
    cv::merge(ch, seen);
  }
  // tint (Cr/Cb shift) and absorption: mostly green-cyan, sometimes blue, grey, amber or green
  {
    const double u = r.Uniform(0, 1);
    double hue = u < 0.55   ? r.Uniform(150, 195)
                 : u < 0.75 ? r.Uniform(195, 235)
                 : u < 0.9  ? r.Uniform(0, 360)
                            : r.Uniform(25, 45);
    double tint = patch.tint;
    if (it.kind == "bottle" && r.Chance(0.3)) {  // coloured bottle glass
      hue = r.Chance(0.5) ? r.Uniform(90, 140) : r.Uniform(20, 40);
      tint = std::min(0.6, 3.0 * tint);
      patch.tint = tint;
    }
    const cv::Vec3f t = Hsv(hue, 1.0, 1.0);
    const double absorb = 1.0 - s * r.Uniform(0.0, 0.12);
    cv::Scalar m;
    for (int k = 0; k < 3; ++k) m[k] = absorb * (1.0 - tint * (1.0 - t[k]));
    seen = Times(seen, m);
  }
  // veil: reflection of the room (a blurred, mirrored other part of the image, or a bright
  // sky/ceiling colour), stronger toward one side (Fresnel) and at grazing edges of curved glass
  if (patch.veil > 0) {
    cv::Mat reflection;
    const cv::Vec3f sky = Hsv(r.Uniform(180, 230), r.Uniform(0, 0.15), r.Uniform(0.6, 1.0));
    cv::Mat veil(roi.size(), CV_32FC3, cv::Scalar(sky[0], sky[1], sky[2]));
    if (r.Chance(0.6)) {
      const cv::Rect src =
          cv::Rect(r.Int(0, std::max(0, c.img.cols - roi.width)),
                   r.Int(0, std::max(0, c.img.rows - roi.height)), roi.width, roi.height) &
          cv::Rect(0, 0, c.img.cols, c.img.rows);
      cv::Mat part;
      cv::resize(c.img(src), part, roi.size());
      cv::flip(part, part, 1);
      cv::GaussianBlur(part, part, cv::Size(), px * r.Uniform(3, 12));
      const double k = r.Uniform(0.3, 0.9);
      veil = veil * (1.0 - k) + part * (k * r.Uniform(1.0, 1.4));
    }
    const double angle = r.Uniform(0, 2 * kPi);
    const double ca = std::cos(angle), sa = std::sin(angle);
    const bool curved = it.kind != "pane";
    cv::Mat weight(roi.size(), CV_32F);
    for (int y = 0; y < roi.height; ++y) {
      for (int x = 0; x < roi.width; ++x) {
        const double ramp = (ca * (x - roi.width / 2.0) + sa * (y - roi.height / 2.0)) /
                            std::max(roi.width, roi.height);
        double w = 0.6 + 0.8 * ramp;
        if (curved) w += 0.6 * std::exp(-dist.at<float>(y, x) / (2.0 * edge_w));
        weight.at<float>(y, x) = static_cast<float>(std::clamp(w, 0.15, 1.0) * patch.veil);
      }
    }
    Blend(seen, veil, weight);
  }
  // rim: the glass edge seen at a grazing angle, dark for thick glass, bright for a wet meniscus
  {
    const double rim = s * r.Uniform(0.0, 0.4);
    const double width = px * r.Uniform(1.0, 3.5);
    cv::Mat e;
    cv::exp(-dist / width, e);
    e = e.mul(alpha) * rim;
    const bool bright = is_spill ? r.Chance(0.6) : r.Chance(0.25);
    cv::Mat e3 = Replicate3(e);
    if (bright)
      seen = seen + e3.mul(cv::Scalar::all(1.0) - seen);
    else
      seen = seen.mul(cv::Scalar::all(1.0) - e3);
  }
  if (r.Chance(o.p_highlight)) {
    cv::Mat h = cv::Mat::zeros(roi.size(), CV_32F);
    patch.highlights = DrawHighlights(it, roi, px, r, h);
    ApplyHighlights(seen, h, alpha, px, r);
  }
  Blend(c.img(roi), seen, alpha);
  Claim(c, roi, alpha, kLabelGlass, id);
}

// ---------------------------------------------------------------------------------------------
// opaque objects and shadows

// darkens (strength > 0) or brightens (< 0, a caustic) under the outline, softly, on both
// images; not part of any label
void PaintShadow(Canvas& c, const std::vector<cv::Point2f>& outline, double strength, double soft) {
  const int margin = static_cast<int>(std::ceil(3 * soft)) + 2;
  const cv::Rect roi = BoundsOf(outline, margin, c.img.size());
  if (roi.empty()) return;
  cv::Mat a = Coverage(outline, roi);
  cv::GaussianBlur(a, a, cv::Size(), soft);
  cv::Mat f = Replicate3(1.0 - strength * a);
  for (cv::Mat* img : {&c.img, &c.clean}) {
    if (img->empty()) continue;
    cv::Mat part = (*img)(roi);
    cv::Mat out = part.mul(f);
    out.copyTo(part);
  }
}

void PaintOpaque(Canvas& c, const Item& it, int id, const Synth2dOptions& o, Random& r,
                 Synth2dPatch& patch) {
  const double px = c.px;
  // contact shadow under objects that stand on the floor
  if (it.kind == "box" || it.kind == "cylinder") {
    const float w = it.half_width * 1.3f;
    PaintShadow(c, BlobOutline(it.centre, w, 0.25f, 0.05, r), r.Uniform(0.2, 0.5), px * 4);
  }
  const cv::Rect roi = BoundsOf(it.outline, 2, c.img.size());
  if (roi.empty()) return;
  cv::Mat alpha = Coverage(it.outline, roi);
  const cv::Vec3f base =
      Hsv(r.Uniform(0, 360), r.Chance(0.7) ? r.Uniform(0.0, 0.3) : r.Uniform(0.3, 0.75),
          r.Uniform(0.15, 0.9));
  cv::Mat colour(roi.size(), CV_32FC3, cv::Scalar(base[0], base[1], base[2]));
  const bool textured = it.kind == "textured" || (it.kind == "box" && r.Chance(0.3)) ||
                        (it.kind == "blob" && r.Chance(0.75));
  if (textured) {
    Texture t = RandomTexture(o.families[r.Int(0, static_cast<int>(o.families.size()) - 1)], r);
    cv::Mat tile = TileFloat(t, 128);
    cv::Matx33d S(128.0 / (roi.width * r.Uniform(0.5, 1.5)), 0, r.Uniform(0, 128), 0,
                  128.0 / (roi.width * r.Uniform(0.5, 1.5)), r.Uniform(0, 128), 0, 0, 1);
    colour = WarpSurface(tile, S, roi.size());
  }
  // shading: a cylinder is lit by cos of the surface angle; a box has a brighter top face
  cv::Mat shade(roi.size(), CV_32F, cv::Scalar(1.0));
  if (it.kind == "cylinder") {
    const double light = r.Uniform(-0.7, 0.7);
    for (int x = 0; x < roi.width; ++x) {
      const double u =
          std::clamp((x + roi.x - it.centre.x) / static_cast<double>(it.half_width), -1.0, 1.0);
      const double n_dot_l = std::cos(std::asin(u) - light);
      shade.col(x).setTo(0.35 + 0.75 * std::max(0.0, n_dot_l));
    }
  } else if (it.kind == "box") {
    const float top = it.centre.y - it.height - roi.y;
    if (top > 0)
      shade.rowRange(0, std::min(roi.height, static_cast<int>(top))).setTo(r.Uniform(1.1, 1.35));
  }
  // light from above (objects darken toward the floor), dark silhouette edges (occlusion)
  {
    const double fall = r.Uniform(0.0, 0.3);
    for (int y = 0; y < roi.height; ++y)
      shade.row(y) *= 1.0 + fall * (0.5 - static_cast<double>(y) / roi.height);
    cv::Mat dist, edge;
    cv::distanceTransform(alpha >= 0.5f, dist, cv::DIST_L2, 3);
    cv::exp(-dist / (px * r.Uniform(1.5, 5.0)), edge);
    shade = shade.mul(1.0 - r.Uniform(0.0, 0.3) * edge);
  }
  shade = shade.mul(1.0 + 0.08 * SmoothNoise(roi.size(), px * 20, r.engine()));
  colour = colour.mul(Replicate3(shade));
  cv::GaussianBlur(colour, colour, cv::Size(), 0.5 * px);
  if ((it.kind == "cylinder" || it.kind == "box") && r.Chance(o.p_opaque_highlight)) {
    cv::Mat h = cv::Mat::zeros(roi.size(), CV_32F);
    patch.highlights = DrawHighlights(it, roi, px, r, h);
    ApplyHighlights(colour, h, alpha, px, r);
  }
  for (cv::Mat* img : {&c.img, &c.clean})
    if (!img->empty()) Blend((*img)(roi), colour, alpha);
  Claim(c, roi, alpha, kLabelOpaque, id);
}

// a pane's frame: opaque bars along its edges (a door or window frame)
Item FrameOf(const Item& pane, double px, Random& r) {
  Item f;
  f.kind = "frame";
  f.bottom = pane.bottom;
  const float t = static_cast<float>(px * r.Uniform(4, 14));
  // outline: the pane quad grown by t, with the pane cut out, as one polygon with a slit
  const cv::Point2f c = pane.centre;
  std::vector<cv::Point2f> outer, inner;
  for (const auto& p : pane.outline) {
    cv::Point2f d = p - c;
    const float n = std::max(1.0f, std::hypot(d.x, d.y));
    outer.push_back(p + d * (t * 1.41f / n));
    inner.push_back(p);
  }
  f.outline = outer;
  f.outline.push_back(outer[0]);
  f.outline.push_back(inner[0]);
  for (auto it = inner.rbegin(); it != inner.rend(); ++it) f.outline.push_back(*it);
  f.centre = c;
  return f;
}

// ---------------------------------------------------------------------------------------------
// camera

void ApplyCamera(Canvas& c, const Synth2dOptions& o, Random& r, cv::Mat& out8, cv::Mat& clean8) {
  const double blur = c.px * r.Uniform(0.0, 1.0);
  const cv::Scalar gain(r.Uniform(0.93, 1.07), r.Uniform(0.97, 1.03), r.Uniform(0.93, 1.07));
  const double sigma =
      o.noise_sigma > 0.3 ? r.Uniform(0.3, o.noise_sigma) / 255.0 : o.noise_sigma / 255.0;
  cv::Mat noise(c.img.size(), CV_32FC3);
  cv::RNG cv_rng(r.engine()());
  cv_rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  const bool jpeg = r.Chance(o.p_jpeg);
  const int quality = r.Int(55, 95);
  auto finish = [&](cv::Mat img) {
    if (blur > 0.25) cv::GaussianBlur(img, img, cv::Size(), blur);
    img = Times(img, gain) + noise;
    cv::Mat u8;
    img.convertTo(u8, CV_8UC3, 255.0);
    if (jpeg) {
      std::vector<std::uint8_t> bytes;
      cv::imencode(".jpg", u8, bytes, {cv::IMWRITE_JPEG_QUALITY, quality});
      u8 = cv::imdecode(bytes, cv::IMREAD_COLOR);
    }
    return u8;
  };
  out8 = finish(c.img);
  if (!c.clean.empty()) clean8 = finish(c.clean);
}

}  // namespace
}  // namespace internal

// -----------------------------------------------------------------------------------------------

void Synth2dOptions::Validate() const {
  auto range = [](const char* name, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi)) {
      std::ostringstream m;
      m << "Synth2dOptions." << name << " = " << v << " is outside [" << lo << ", " << hi << "]";
      throw Error(m.str());
    }
  };
  range("width", width, 32, 4096);
  range("height", height, 32, 4096);
  if (families.empty()) throw Error("Synth2dOptions.families is empty: name at least one family");
  for (TextureKind k : families) {
    if (k == TextureKind::kNone || k == TextureKind::kImage)
      throw Error("Synth2dOptions.families: '" + ToString(k) +
                  "' is not a procedural family (tiles, wood, carpet, brick, stripes, poster)");
  }
  range("p_no_glass", p_no_glass, 0, 1);
  range("max_glass", max_glass, 1, 12);
  range("max_opaque", max_opaque, 0, 12);
  range("p_shadow", p_shadow, 0, 1);
  range("weight_pane", weight_pane, 0, 1e6);
  range("weight_bottle", weight_bottle, 0, 1e6);
  range("weight_ellipse", weight_ellipse, 0, 1e6);
  range("weight_spill", weight_spill, 0, 1e6);
  if (weight_pane + weight_bottle + weight_ellipse + weight_spill <= 0)
    throw Error("Synth2dOptions.weight_*: all glass shape weights are zero");
  range("strength_min", strength_min, 1e-6, 1);
  range("strength_max", strength_max, strength_min, 1);
  range("refraction_px", refraction_px, 0, 40);
  range("blur_px", blur_px, 0, 10);
  range("tint", tint, 0, 0.5);
  range("veil", veil, 0, 0.9);
  range("desaturation", desaturation, 0, 1);
  range("p_highlight", p_highlight, 0, 1);
  range("p_opaque_highlight", p_opaque_highlight, 0, 1);
  range("p_glints", p_glints, 0, 1);
  range("max_glints", max_glints, 1, 64);
  range("noise_sigma", noise_sigma, 0, 20);
  range("p_jpeg", p_jpeg, 0, 1);
}

std::vector<TextureKind> ParseTextureFamilies(const std::string& list) {
  constexpr TextureKind kFamilies[] = {TextureKind::kTiles,   TextureKind::kWood,
                                       TextureKind::kCarpet,  TextureKind::kBrick,
                                       TextureKind::kStripes, TextureKind::kPoster};
  std::vector<TextureKind> out;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    auto it = std::find_if(std::begin(kFamilies), std::end(kFamilies),
                           [&](TextureKind k) { return ToString(k) == name; });
    if (it == std::end(kFamilies))
      throw Error("texture family '" + name + "' in '" + list +
                  "' is not one of tiles, wood, carpet, brick, stripes, poster");
    if (std::find(out.begin(), out.end(), *it) == out.end()) out.push_back(*it);
  }
  if (out.empty() || list.back() == ',')
    throw Error("texture family list '" + list + "' is empty or ends with a comma");
  return out;
}

Synth2dSample GenerateSynth2d(const Synth2dOptions& options, std::uint64_t seed, int index) {
  using namespace internal;
  options.Validate();
  if (index < 0) throw Error("synth2d index " + std::to_string(index) + " is negative");
  Random r(Mix64(seed ^ Mix64(static_cast<std::uint64_t>(index) + 0x5EED0000ull)));
  Canvas c;
  c.px = options.width / 640.0;
  const cv::Size size(options.width, options.height);
  c.labels = cv::Mat::zeros(size, CV_8U);
  c.owner = cv::Mat::zeros(size, CV_16U);

  Synth2dSample sample;
  sample.index = index;
  Background bg = PaintBackground(c, options, r);
  sample.layout = bg.layout;
  sample.surfaces = bg.surfaces;
  {
    // an engine of its own, so the rest of the image is drawn as it was before glints existed
    Random glint_r(Mix64(seed ^ Mix64(static_cast<std::uint64_t>(index) + 0x611E7000ull)));
    if (glint_r.Chance(options.p_glints)) sample.glints = PaintGlints(c, options, glint_r);
  }
  if (options.keep_glass_free) c.clean = c.img.clone();

  // the patches, then painted far to near (by where they meet the floor)
  std::vector<Item> items;
  const int n_glass = r.Chance(options.p_no_glass) ? 0 : r.Int(1, options.max_glass);
  const bool has_floor = bg.layout != "wall";
  for (int i = 0; i < n_glass; ++i) {
    const double wsum = options.weight_pane + options.weight_bottle + options.weight_ellipse +
                        (has_floor ? options.weight_spill : 0.0);
    double u = r.Uniform(0, wsum);
    Item it;
    if ((u -= options.weight_pane) < 0)
      it = MakePaneItem(bg, size, r);
    else if ((u -= options.weight_bottle) < 0)
      it = MakeBottleItem(bg, size, r, "bottle");
    else if ((u -= options.weight_ellipse) < 0 || !has_floor)
      it = MakeEllipseItem(bg, size, r);
    else
      it = MakeSpillItem(bg, size, r, "spill");
    it.glass = true;
    items.push_back(std::move(it));
  }
  const int n_opaque = r.Int(0, options.max_opaque);
  for (int i = 0; i < n_opaque; ++i) {
    const int k = r.Int(0, 3);
    Item it = k == 0   ? MakeBoxItem(bg, size, r)
              : k == 1 ? MakeBottleItem(bg, size, r, "cylinder")
              : k == 2 ? MakeFlatItem(bg, size, r)
                       : MakeSpillItem(bg, size, r, "blob");
    items.push_back(std::move(it));
  }
  std::vector<Item> shadows;
  if (r.Chance(options.p_shadow)) {
    const int n = r.Int(1, 2);
    for (int i = 0; i < n; ++i) {
      Item it = MakeSpillItem(bg, size, r, "shadow");
      it.shadow = true;
      it.outline = BlobOutline(it.centre, it.half_width * static_cast<float>(r.Uniform(1.0, 2.5)),
                               static_cast<float>(r.Uniform(0.2, 0.7)), 0.4, r);
      shadows.push_back(std::move(it));
    }
  }
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.bottom < b.bottom; });
  items.insert(items.begin(), shadows.begin(), shadows.end());

  for (const Item& it : items) {
    Synth2dPatch patch;
    patch.kind = it.kind;
    patch.glass = it.glass;
    const int id = static_cast<int>(sample.patches.size()) + 1;
    if (it.shadow) {
      PaintShadow(c, it.outline, r.Uniform(0.12, 0.45), c.px * r.Uniform(6, 30));
    } else if (it.glass) {
      if (it.kind == "bottle" && r.Chance(0.6)) {
        // a faint shadow with a caustic: light focused by the bottle onto the floor
        const float w = it.half_width * 1.3f;
        PaintShadow(c, BlobOutline(it.centre, w, 0.25f, 0.05, r), r.Uniform(0.04, 0.2), c.px * 4);
        const cv::Point2f at =
            it.centre + cv::Point2f(static_cast<float>(r.Uniform(-0.5, 0.5)) * w, 0.1f * w);
        PaintShadow(c, BlobOutline(at, 0.35f * w, 0.3f, 0.1, r), -r.Uniform(0.05, 0.3), c.px * 2);
      }
      PaintGlass(c, it, id, options, r, patch);
    } else {
      PaintOpaque(c, it, id, options, r, patch);
    }
    patch.bbox = BoundsOf(it.outline, 0, size);
    sample.patches.push_back(patch);
    if (it.glass && it.framed) {
      Item frame = FrameOf(it, c.px, r);
      Synth2dPatch fp;
      fp.kind = frame.kind;
      fp.bbox = BoundsOf(frame.outline, 0, size);
      PaintOpaque(c, frame, static_cast<int>(sample.patches.size()) + 1, options, r, fp);
      sample.patches.push_back(fp);
    }
  }
  for (std::size_t i = 0; i < sample.patches.size(); ++i)
    sample.patches[i].visible_px = cv::countNonZero(c.owner == static_cast<int>(i + 1));

  ApplyCamera(c, options, r, sample.bgr, sample.bgr_glass_free);
  sample.labels = c.labels;
  sample.mask = c.labels == kLabelGlass;
  return sample;
}

std::string Synth2dMetaJson(const Synth2dSample& sample) {
  nlohmann::json j;
  j["index"] = sample.index;
  j["layout"] = sample.layout;
  j["family"] = sample.surfaces.empty() ? "none" : ToString(sample.surfaces[0]);
  nlohmann::json surfaces = nlohmann::json::array();
  for (TextureKind k : sample.surfaces) surfaces.push_back(ToString(k));
  j["surfaces"] = surfaces;
  j["glass_px"] = cv::countNonZero(sample.mask);
  j["glints"] = sample.glints;
  nlohmann::json patches = nlohmann::json::array();
  for (const auto& p : sample.patches) {
    nlohmann::json q;
    q["kind"] = p.kind;
    q["glass"] = p.glass;
    q["bbox"] = {p.bbox.x, p.bbox.y, p.bbox.width, p.bbox.height};
    q["visible_px"] = p.visible_px;
    if (p.glass) {
      q["strength"] = p.strength;
      q["refraction_px"] = p.refraction_px;
      q["blur_px"] = p.blur_px;
      q["tint"] = p.tint;
      q["veil"] = p.veil;
      q["desaturation"] = p.desaturation;
    }
    q["highlights"] = p.highlights;
    patches.push_back(q);
  }
  j["patches"] = patches;
  return j.dump();
}

void WriteSynth2dDataset(const std::string& dir, int count, std::uint64_t seed,
                         const Synth2dOptions& options) {
  options.Validate();
  if (count < 1) throw Error("synth2d count " + std::to_string(count) + " must be at least 1");
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const char* sub : {"images", "masks"}) {
    fs::create_directories(fs::path(dir) / sub, ec);
    if (ec) throw Error(dir + ": cannot create directory '" + sub + "': " + ec.message());
  }
  std::string meta;
  for (int i = 0; i < count; ++i) {
    Synth2dSample s = GenerateSynth2d(options, seed, i);
    char name[32];
    std::snprintf(name, sizeof(name), "%05d.png", i);
    std::vector<std::uint8_t> bytes;
    cv::imencode(".png", s.bgr, bytes);
    WriteFileAtomically(
        fs::path(dir) / "images" / name,
        std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    cv::imencode(".png", s.mask, bytes);
    WriteFileAtomically(
        fs::path(dir) / "masks" / name,
        std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    meta += Synth2dMetaJson(s) + "\n";
  }
  WriteFileAtomically(fs::path(dir) / "meta.jsonl", meta);
}

}  // namespace glassbot::scenes
