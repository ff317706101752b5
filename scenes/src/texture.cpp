// Procedural texture tiles. Every family is built from periodic pieces (noise on a torus,
// shapes drawn at all nine wrap offsets, integer cycles per tile), so the tile repeats seamlessly.
#include "glassbot/scenes/texture.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/image_header.hpp"
#include "image_ops.hpp"
#include "random_draws.hpp"

namespace glassbot::scenes {
namespace {

using internal::BlurPeriodic;
using internal::FractalNoise;
using internal::PeriodicNoise;
using internal::Uniform;
using internal::UniformInt;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double Normal(std::mt19937_64& rng, double sigma) {
  return std::normal_distribution<double>(0.0, sigma)(rng);
}

// linear colours of the texture in BGR order, as cv types for drawing
cv::Vec3f Bgr(const Eigen::Vector3f& rgb) { return {rgb.z(), rgb.y(), rgb.x()}; }
cv::Scalar ToScalar(const cv::Vec3f& v) { return {v[0], v[1], v[2]}; }
cv::Vec3f Scaled(const cv::Vec3f& v, double f) { return v * static_cast<float>(f); }

// a + (b - a) * t per pixel; t is CV_32FC1 (not clamped, so t may overshoot for contrast)
cv::Mat Mix(const cv::Vec3f& a, const cv::Vec3f& b, const cv::Mat& t) {
  std::vector<cv::Mat> channels(3);
  for (int c = 0; c < 3; ++c) channels[c] = a[c] + (b[c] - a[c]) * t;
  cv::Mat out;
  cv::merge(channels, out);
  return out;
}

// image *= factor (CV_32FC1) on every channel
void Modulate(cv::Mat& image, const cv::Mat& factor) {
  cv::Mat f3;
  cv::merge(std::vector<cv::Mat>{factor, factor, factor}, f3);
  cv::multiply(image, f3, image);
}

// calls draw(dx, dy) for the nine copies a shape needs to wrap around a torus of side n
template <typename Draw>
void DrawWrapped(int n, Draw draw) {
  for (int dy = -n; dy <= n; dy += n)
    for (int dx = -n; dx <= n; dx += n) draw(dx, dy);
}

// floor or wall tiles: square faces with per-tile shade, grout lines centred on the tile
// boundaries (half at each edge of the repeat), a faint marble cloud
cv::Mat Tiles(const Texture& t, int n, std::mt19937_64& rng) {
  const int per_side = UniformInt(rng, 2, 4);
  const double cell = static_cast<double>(n) / per_side;
  const double half_grout = std::max(0.6, n * Uniform(rng, 0.006, 0.016));
  const bool checker = Uniform(rng, 0, 1) < 0.3;
  const cv::Vec3f a = Bgr(t.color_a), b = Bgr(t.color_b);
  const cv::Vec3f grout = checker ? Scaled(a + b, 0.4) : b;
  cv::Mat img(n, n, CV_32FC3, ToScalar(grout));
  for (int j = 0; j < per_side; ++j) {
    for (int i = 0; i < per_side; ++i) {
      const cv::Vec3f face = (checker && (i + j) % 2) ? b : a;
      const double shade = 1.0 + Normal(rng, 0.035);
      cv::Point2d p0(i * cell + half_grout, j * cell + half_grout);
      cv::Point2d p1((i + 1) * cell - half_grout, (j + 1) * cell - half_grout);
      cv::rectangle(img,
                    cv::Rect(cv::Point(std::lround(p0.x), std::lround(p0.y)),
                             cv::Point(std::lround(p1.x), std::lround(p1.y))),
                    ToScalar(Scaled(face, shade)), cv::FILLED);
    }
  }
  img = BlurPeriodic(img, 0.5 * n / 256.0);
  cv::Mat marble = FractalNoise(n, 3, 5, 0.6, rng);
  Modulate(img, 1.0 + 0.05 * marble);
  return img;
}

// planks along x: per-plank grain rings (integer cycles per repeat, warped by smooth noise),
// fibre streaks, dark seams between planks and butt joints
cv::Mat Wood(const Texture& t, int n, std::mt19937_64& rng) {
  const int planks = UniformInt(rng, 3, 6);
  const double plank_h = static_cast<double>(n) / planks;
  const int rings = planks * UniformInt(rng, 3, 8);
  cv::Mat warp = PeriodicNoise(n, n, 2, 6 * planks, rng);
  cv::Mat streak = PeriodicNoise(n, n, 3, std::max(8, n / 3), rng);
  std::vector<double> phase(planks), bright(planks), mix_shift(planks);
  for (int p = 0; p < planks; ++p) {
    phase[p] = Uniform(rng, 0, 1);
    bright[p] = 1.0 + Normal(rng, 0.07);
    mix_shift[p] = Normal(rng, 0.12);
  }
  cv::Mat mix(n, n, CV_32F), shade(n, n, CV_32F);
  for (int y = 0; y < n; ++y) {
    const int p = std::min(planks - 1, static_cast<int>(y / plank_h));
    const float* w = warp.ptr<float>(y);
    const float* s = streak.ptr<float>(y);
    float* m = mix.ptr<float>(y);
    float* sh = shade.ptr<float>(y);
    for (int x = 0; x < n; ++x) {
      const double ring =
          std::sin(kTwoPi * (rings * y / static_cast<double>(n) + 0.3 * w[x] + phase[p]));
      m[x] = static_cast<float>(0.45 + mix_shift[p] + 0.22 * ring + 0.16 * s[x]);
      sh[x] = static_cast<float>(bright[p]);
    }
  }
  cv::Mat img = Mix(Bgr(t.color_a), Bgr(t.color_b), mix);
  // seams as a darkening map, drawn wrapped so the seam on row 0 continues on row n-1
  cv::Mat seams(n, n, CV_32F, cv::Scalar(1.0));
  const int seam_w = std::max(1, static_cast<int>(std::lround(n / 200.0)));
  DrawWrapped(n, [&](int dx, int dy) {
    for (int p = 0; p <= planks; ++p) {
      const int y = static_cast<int>(std::lround(p * plank_h)) + dy;
      cv::line(seams, {0, y}, {n - 1, y}, 0.45, seam_w);
    }
  });
  for (int p = 0; p < planks; ++p) {
    const int joints = UniformInt(rng, 0, 2);
    for (int j = 0; j < joints; ++j) {
      const int x = UniformInt(rng, 0, n - 1);
      const int y0 = static_cast<int>(std::lround(p * plank_h));
      const int y1 = static_cast<int>(std::lround((p + 1) * plank_h));
      DrawWrapped(n, [&](int dx, int dy) {
        cv::line(seams, {x + dx, y0 + dy}, {x + dx, y1 + dy}, 0.5, seam_w);
      });
    }
  }
  seams = BlurPeriodic(seams, 0.6 * n / 256.0);
  cv::multiply(shade, seams, shade);
  Modulate(img, shade);
  return img;
}

// carpet: two colours mixed by soft blotches, strong per-fibre grain and a loop-scale pile
cv::Mat Carpet(const Texture& t, int n, std::mt19937_64& rng) {
  cv::Mat blotch = FractalNoise(n, UniformInt(rng, 2, 6), 3, 0.5, rng);
  cv::Mat pile = FractalNoise(n, std::max(4, n / 10), 2, 0.5, rng);
  cv::Mat fibre = BlurPeriodic(PeriodicNoise(n, n, n, n, rng), 0.4 * n / 256.0);
  cv::Mat mix;
  cv::Mat arg = -(blotch * Uniform(rng, 0.4, 1.5) + 0.8 * pile);
  cv::exp(arg, mix);
  mix = 1.0 / (1.0 + mix);  // logistic: soft regions of each colour
  cv::Mat img = Mix(Bgr(t.color_a), Bgr(t.color_b), mix);
  Modulate(img, 1.0 + 0.2 * fibre + 0.1 * pile);
  return img;
}

// running-bond brick: even number of courses, odd courses offset by half a brick, mortar in
// color_b, each brick its own shade and speckle
cv::Mat Brick(const Texture& t, int n, std::mt19937_64& rng) {
  const int courses = 2 * UniformInt(rng, 2, 5);
  // bricks about 2 to 3 times as long as high
  const int per_course =
      std::max(1, static_cast<int>(std::lround(courses / Uniform(rng, 2.0, 3.0))));
  const double bh = static_cast<double>(n) / courses;
  const double bw = static_cast<double>(n) / per_course;
  const double mortar = std::max(0.8, n * Uniform(rng, 0.006, 0.014));
  const cv::Vec3f a = Bgr(t.color_a), b = Bgr(t.color_b);
  cv::Mat img(n, n, CV_32FC3, ToScalar(b));
  for (int r = 0; r < courses; ++r) {
    const double offset = (r % 2) * bw / 2.0;
    for (int k = 0; k < per_course; ++k) {
      cv::Vec3f colour = a;
      for (int c = 0; c < 3; ++c) colour[c] *= static_cast<float>(1.0 + Normal(rng, 0.06));
      colour = Scaled(colour, 1.0 + Normal(rng, 0.08));
      const double x0 = offset + k * bw + mortar, y0 = r * bh + mortar;
      const cv::Rect rect(
          cv::Point(std::lround(x0), std::lround(y0)),
          cv::Point(std::lround(x0 + bw - 2 * mortar), std::lround(y0 + bh - 2 * mortar)));
      DrawWrapped(n, [&](int dx, int dy) {
        cv::rectangle(img, rect + cv::Point(dx, dy), ToScalar(colour), cv::FILLED);
      });
    }
  }
  img = BlurPeriodic(img, 0.55 * n / 256.0);
  cv::Mat speckle = BlurPeriodic(PeriodicNoise(n, n, n, n, rng), 0.8 * n / 256.0);
  cv::Mat cloud = FractalNoise(n, 6, 3, 0.5, rng);
  Modulate(img, 1.0 + 0.07 * speckle + 0.05 * cloud);
  return img;
}

// stripes across x, y or the diagonal with an integer count per repeat, optional accent line,
// fabric grain
cv::Mat Stripes(const Texture& t, int n, std::mt19937_64& rng) {
  const int count = UniformInt(rng, 2, 8);
  const int dir = UniformInt(rng, 0, 2);
  const double kx = dir == 1 ? 0.0 : 1.0, ky = dir == 0 ? 0.0 : 1.0;
  const double duty = Uniform(rng, 0.3, 0.7);
  const bool accent = Uniform(rng, 0, 1) < 0.4;
  cv::Mat mix(n, n, CV_32F);
  for (int y = 0; y < n; ++y) {
    float* m = mix.ptr<float>(y);
    for (int x = 0; x < n; ++x) {
      double f = count * (kx * x + ky * y) / n;
      f -= std::floor(f);
      m[x] = f < duty ? 0.0f : (accent && f > duty + 0.08 && f < duty + 0.13 ? 0.5f : 1.0f);
    }
  }
  mix = BlurPeriodic(mix, 0.6 * n / 256.0);
  cv::Mat img = Mix(Bgr(t.color_a), Bgr(t.color_b), mix);
  cv::Mat weave = BlurPeriodic(PeriodicNoise(n, n, n / 2, n / 2, rng), 0.5 * n / 256.0);
  Modulate(img, 1.0 + 0.04 * weave);
  return img;
}

// poster wall: blocks of colour (rectangles, discs, triangles) and text-like lines on color_a,
// drawn in 8-bit sRGB with anti-aliasing, every shape at its nine wrap offsets
cv::Mat Poster(const Texture& t, int n, std::mt19937_64& rng) {
  auto srgb8 = [](const cv::Vec3f& linear_bgr) {
    return cv::Scalar(255.0 * internal::LinearToSrgb(linear_bgr[0]),
                      255.0 * internal::LinearToSrgb(linear_bgr[1]),
                      255.0 * internal::LinearToSrgb(linear_bgr[2]));
  };
  std::vector<cv::Scalar> palette{srgb8(Bgr(t.color_b))};
  const int extra = UniformInt(rng, 1, 3);
  for (int i = 0; i < extra; ++i) {
    cv::Vec3f c =
        internal::HsvToBgr(Uniform(rng, 0, 360), Uniform(rng, 0.3, 0.9), Uniform(rng, 0.25, 0.95));
    palette.push_back(cv::Scalar(255.0 * c[0], 255.0 * c[1], 255.0 * c[2]));
  }
  cv::Mat canvas(n, n, CV_8UC3, srgb8(Bgr(t.color_a)));
  const int blocks = UniformInt(rng, 3, 7);
  for (int i = 0; i < blocks; ++i) {
    const cv::Scalar colour = palette[UniformInt(rng, 0, static_cast<int>(palette.size()) - 1)];
    const int shape = UniformInt(rng, 0, 2);
    const cv::Point c(UniformInt(rng, 0, n - 1), UniformInt(rng, 0, n - 1));
    const int w = static_cast<int>(n * Uniform(rng, 0.08, 0.45));
    const int h = static_cast<int>(n * Uniform(rng, 0.06, 0.4));
    const cv::Point tri[3] = {c, c + cv::Point(w, 0), c + cv::Point(w / 2, -h)};
    DrawWrapped(n, [&](int dx, int dy) {
      const cv::Point d(dx, dy);
      if (shape == 0) {
        cv::rectangle(canvas, cv::Rect(c + d, cv::Size(w, h)), colour, cv::FILLED, cv::LINE_AA);
      } else if (shape == 1) {
        cv::circle(canvas, c + d, w / 3, colour, cv::FILLED, cv::LINE_AA);
      } else {
        const cv::Point moved[3] = {tri[0] + d, tri[1] + d, tri[2] + d};
        cv::fillConvexPoly(canvas, moved, 3, colour, cv::LINE_AA);
      }
    });
  }
  // text-like marks: short lines of random lower-case "words"
  const int paragraphs = UniformInt(rng, 1, 4);
  for (int p = 0; p < paragraphs; ++p) {
    const double scale = n * Uniform(rng, 0.0012, 0.0028);
    const int lines = UniformInt(rng, 2, 7);
    const cv::Point origin(UniformInt(rng, 0, n - 1), UniformInt(rng, 0, n - 1));
    const bool dark = Uniform(rng, 0, 1) < 0.75;
    const cv::Scalar ink = dark ? cv::Scalar(25, 25, 30) : cv::Scalar(235, 235, 230);
    const int thickness = std::max(1, static_cast<int>(std::lround(scale * 1.2)));
    const int line_h = static_cast<int>(std::ceil(scale * 30.0));
    for (int l = 0; l < lines; ++l) {
      std::string text;
      const int chars = UniformInt(rng, 6, 22);
      for (int k = 0; k < chars; ++k)
        text += Uniform(rng, 0, 1) < 0.18 ? ' ' : static_cast<char>('a' + UniformInt(rng, 0, 25));
      const cv::Point at = origin + cv::Point(0, l * line_h);
      DrawWrapped(n, [&](int dx, int dy) {
        cv::putText(canvas, text, at + cv::Point(dx, dy), cv::FONT_HERSHEY_SIMPLEX, scale, ink,
                    thickness, cv::LINE_AA);
      });
    }
  }
  cv::Mat srgb;
  canvas.convertTo(srgb, CV_32FC3, 1.0 / 255.0);
  cv::Mat img(n, n, CV_32FC3);
  srgb.forEach<cv::Vec3f>([&](const cv::Vec3f& v, const int* pos) {
    img.at<cv::Vec3f>(pos[0], pos[1]) = {internal::SrgbToLinear(v[0]), internal::SrgbToLinear(v[1]),
                                         internal::SrgbToLinear(v[2])};
  });
  cv::Mat paper = FractalNoise(n, 8, 3, 0.5, rng);
  Modulate(img, 1.0 + 0.025 * paper);
  return img;
}

// domain randomisation (Tobin et al. 2017, "Domain randomization for transferring deep neural
// networks from simulation to the real world"): a pattern of none of the families above, so that
// to a learner no one look of a wall or floor stands for "not glass". Per seed one of: fractal
// noise, smooth or pushed into blotches; a checker or grid along a random integer direction
// (seamless); overlapping ellipses and strokes. Between color_a and color_b, with a random hue
// over part of the tile on half of the seeds.
cv::Mat RandomPattern(const Texture& t, int n, std::mt19937_64& rng) {
  cv::Mat mix(n, n, CV_32F, cv::Scalar(0));
  const int pattern = UniformInt(rng, 0, 2);
  if (pattern == 0) {
    mix =
        FractalNoise(n, UniformInt(rng, 2, 8), UniformInt(rng, 1, 5), Uniform(rng, 0.3, 0.8), rng);
    const float slope = static_cast<float>(Uniform(rng, 0.5, 6.0));  // smooth ... blotchy
    mix.forEach<float>([slope](float& v, const int*) { v = 1.0f / (1.0f + std::exp(-slope * v)); });
  } else if (pattern == 1) {
    // u along (a, b), v along (-b, a): whole periods across the tile either way, so it wraps
    const int a = UniformInt(rng, 1, 6), b = UniformInt(rng, 0, 6);
    const bool grid = Uniform(rng, 0, 1) < 0.4;
    const double line = Uniform(rng, 0.05, 0.25);
    for (int y = 0; y < n; ++y) {
      float* m = mix.ptr<float>(y);
      for (int x = 0; x < n; ++x) {
        double u = static_cast<double>(a * x + b * y) / n,
               v = static_cast<double>(a * y - b * x) / n;
        u -= std::floor(u);
        v -= std::floor(v);
        m[x] = grid ? (u < line || v < line ? 1.0f : 0.0f) : ((u < 0.5) != (v < 0.5) ? 1.0f : 0.0f);
      }
    }
    mix = BlurPeriodic(mix, 0.6 * n / 256.0);
  } else {
    const int shapes = UniformInt(rng, 4, 24);
    for (int i = 0; i < shapes; ++i) {
      const cv::Scalar value(Uniform(rng, 0, 1));
      const cv::Point c(UniformInt(rng, 0, n - 1), UniformInt(rng, 0, n - 1));
      const cv::Size axes(static_cast<int>(n * Uniform(rng, 0.02, 0.3)) + 1,
                          static_cast<int>(n * Uniform(rng, 0.02, 0.3)) + 1);
      const double angle = Uniform(rng, 0, 180);
      const bool stroke = Uniform(rng, 0, 1) < 0.35;
      const int thickness =
          stroke ? std::max(1, static_cast<int>(n * Uniform(rng, 0.005, 0.03))) : cv::FILLED;
      DrawWrapped(n, [&](int dx, int dy) {
        cv::ellipse(mix, c + cv::Point(dx, dy), axes, angle, 0, 360, value, thickness);
      });
    }
    mix = BlurPeriodic(mix, 0.8 * n / 256.0);
  }
  cv::Mat img = Mix(Bgr(t.color_a), Bgr(t.color_b), mix);
  if (Uniform(rng, 0, 1) < 0.5) {
    const cv::Vec3f hue = Bgr(internal::SrgbBgrToLinearRgb(
        internal::HsvToBgr(Uniform(rng, 0, 360), Uniform(rng, 0.3, 0.9), Uniform(rng, 0.2, 0.9))));
    cv::Mat where = FractalNoise(n, UniformInt(rng, 2, 6), 3, 0.5, rng);
    const float level = static_cast<float>(Uniform(rng, -0.5, 1.0));
    where.forEach<float>([level](float& v, const int*) {
      v = 1.0f / (1.0f + std::exp(-4.0f * (v - level)));  // a sixth to two thirds of the tile
    });
    cv::Mat where3;
    cv::merge(std::vector<cv::Mat>{where, where, where}, where3);
    const cv::Mat accent(n, n, CV_32FC3, ToScalar(hue));
    img += (accent - img).mul(where3);
  }
  return img;
}

// circular shift by (dx, dy): keeps the tile seamless and moves the wrap line off the pattern's
// own grid (plank seams, stripe edges)
cv::Mat Roll(const cv::Mat& img, int dx, int dy) {
  cv::Mat padded;
  cv::copyMakeBorder(img, padded, 0, img.rows, 0, img.cols, cv::BORDER_WRAP);
  return padded(cv::Rect(dx, dy, img.cols, img.rows)).clone();
}

}  // namespace

cv::Mat MakeTextureTile(const Texture& texture, int size_px) {
  if (size_px < 8 || size_px > 4096)
    throw Error("texture tile size " + std::to_string(size_px) + " px is outside [8, 4096]");
  if (texture.kind == TextureKind::kImage) {
    CheckImageHeader(texture.image, ReadFile(texture.image));  // before OpenCV allocates
    cv::Mat image = cv::imread(texture.image, cv::IMREAD_COLOR);
    if (image.empty())
      throw Error(texture.image + ": cannot read image texture (missing or not an image)");
    cv::Mat tile;
    cv::resize(image, tile, cv::Size(size_px, size_px), 0, 0,
               size_px < image.cols ? cv::INTER_AREA : cv::INTER_LINEAR);
    return tile;
  }
  std::mt19937_64 rng(internal::Mix64(
      texture.seed ^ (0x51ED2701ull * (static_cast<std::uint64_t>(texture.kind) + 1))));
  const int n = size_px;
  cv::Mat linear;
  switch (texture.kind) {
    case TextureKind::kNone:
      linear = cv::Mat(n, n, CV_32FC3, ToScalar(Bgr(texture.color_a)));
      break;
    case TextureKind::kTiles:
      linear = Tiles(texture, n, rng);
      break;
    case TextureKind::kWood:
      linear = Wood(texture, n, rng);
      break;
    case TextureKind::kCarpet:
      linear = Carpet(texture, n, rng);
      break;
    case TextureKind::kBrick:
      linear = Brick(texture, n, rng);
      break;
    case TextureKind::kStripes:
      linear = Stripes(texture, n, rng);
      break;
    case TextureKind::kPoster:
      linear = Poster(texture, n, rng);
      break;
    case TextureKind::kRandom:
      linear = RandomPattern(texture, n, rng);
      break;
    case TextureKind::kImage:
      GLASSBOT_CHECK(false);
  }
  if (texture.kind != TextureKind::kNone)
    linear = Roll(linear, UniformInt(rng, 0, n - 1), UniformInt(rng, 0, n - 1));
  return internal::LinearToSrgb8(linear);
}

}  // namespace glassbot::scenes
