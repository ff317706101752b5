// Procedural texture tiles: seamless repeats, distinct families, colours, image files.
#include "glassbot/scenes/texture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "glassbot/error.hpp"

namespace glassbot::scenes {
namespace {

constexpr TextureKind kProcedural[] = {
    TextureKind::kTiles,   TextureKind::kWood,   TextureKind::kCarpet, TextureKind::kBrick,
    TextureKind::kStripes, TextureKind::kPoster, TextureKind::kRandom};

Texture Make(TextureKind kind, std::uint64_t seed = 7) {
  Texture t;
  t.kind = kind;
  t.seed = seed;
  t.color_a = {0.6f, 0.45f, 0.3f};
  t.color_b = {0.08f, 0.1f, 0.15f};
  return t;
}

// mean absolute difference between two rows or columns of a BGR image
double LineDiff(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  const cv::Scalar m = cv::mean(d);
  return (m[0] + m[1] + m[2]) / 3.0;
}

// Seams: the step across the wrap (last column -> first, last row -> first) against the steps
// between neighbouring columns and rows inside the tile. Over several seeds the wrap must look
// like any other place of the pattern: on average no larger than twice the typical step, and
// never far above the largest step inside (two pattern edges may meet at the wrap by chance).
struct SeamStats {
  double wrap = 0, typical = 0, largest = 0;
};
SeamStats Seam(const cv::Mat& tile, bool columns) {
  const int n = columns ? tile.cols : tile.rows;
  auto line = [&](int i) { return columns ? tile.col(i) : tile.row(i); };
  SeamStats s;
  for (int i = 0; i + 1 < n; ++i) {
    const double d = LineDiff(line(i), line(i + 1));
    s.typical += d / (n - 1);
    s.largest = std::max(s.largest, d);
  }
  s.wrap = LineDiff(line(n - 1), line(0));
  return s;
}

void ExpectSeamless(const std::vector<cv::Mat>& tiles, const std::string& what) {
  for (bool columns : {true, false}) {
    double wrap = 0, typical = 0;
    for (const cv::Mat& tile : tiles) {
      const SeamStats s = Seam(tile, columns);
      EXPECT_LE(s.wrap, 2.0 * s.largest + 1.0) << what << (columns ? " left/right" : " top/bottom");
      wrap += s.wrap / tiles.size();
      typical += s.typical / tiles.size();
    }
    EXPECT_LE(wrap, 2.0 * typical + 1.0) << what << (columns ? " left/right" : " top/bottom");
  }
}

std::vector<cv::Mat> Tiles(TextureKind kind, int size, int crop = 0) {
  std::vector<cv::Mat> out;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    cv::Mat t = MakeTextureTile(Make(kind, seed), size);
    out.push_back(crop > 0 ? t(cv::Rect(0, 0, crop, crop)).clone() : t);
  }
  return out;
}

TEST(TextureTest, ProceduralTilesRepeatWithoutSeams) {
  for (TextureKind kind : kProcedural) {
    std::vector<cv::Mat> tiles = Tiles(kind, 128);
    ASSERT_EQ(tiles[0].type(), CV_8UC3);
    ASSERT_EQ(tiles[0].size(), cv::Size(128, 128));
    ExpectSeamless(tiles, ToString(kind));
  }
}

TEST(TextureTest, SeamCheckCatchesCroppedTiles) {
  // a crop of a larger repeat is not seamless: the same statistic must see the seam
  for (TextureKind kind : {TextureKind::kTiles, TextureKind::kPoster}) {
    double wrap = 0, typical = 0;
    for (const cv::Mat& tile : Tiles(kind, 160, 100)) {
      const SeamStats s = Seam(tile, true);
      wrap += s.wrap;
      typical += s.typical;
    }
    EXPECT_GT(wrap, 2.0 * typical + 1.0) << ToString(kind);
  }
}

TEST(TextureTest, FamiliesLookDifferent) {
  for (std::size_t i = 0; i < std::size(kProcedural); ++i) {
    for (std::size_t j = i + 1; j < std::size(kProcedural); ++j) {
      cv::Mat a = MakeTextureTile(Make(kProcedural[i]), 96);
      cv::Mat b = MakeTextureTile(Make(kProcedural[j]), 96);
      EXPECT_GT(LineDiff(a, b), 5.0)
          << ToString(kProcedural[i]) << " vs " << ToString(kProcedural[j]);
    }
  }
}

TEST(TextureTest, SameSeedSameTileOtherSeedOtherTile) {
  for (TextureKind kind : kProcedural) {
    cv::Mat a = MakeTextureTile(Make(kind, 11), 64);
    cv::Mat b = MakeTextureTile(Make(kind, 11), 64);
    cv::Mat c = MakeTextureTile(Make(kind, 12), 64);
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0) << ToString(kind);
    EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0) << ToString(kind);
  }
}

TEST(TextureTest, FlatColourIsSrgbEncodedLinearColour) {
  Texture t;
  t.kind = TextureKind::kNone;
  t.color_a = {0.5f, 0.2f, 0.0f};  // linear RGB
  cv::Mat tile = MakeTextureTile(t, 16);
  const cv::Vec3b p = tile.at<cv::Vec3b>(5, 5);
  EXPECT_EQ(p[2], 188);  // sRGB(0.5) = 0.7354
  EXPECT_EQ(p[1], 124);  // sRGB(0.2) = 0.4845
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(cv::norm(tile, cv::Mat(16, 16, CV_8UC3, cv::Scalar(p[0], p[1], p[2])), cv::NORM_INF),
            0.0);
}

TEST(TextureTest, ColoursOfTheMaterialAreUsed) {
  for (TextureKind kind : kProcedural) {
    Texture red = Make(kind), blue = Make(kind);
    red.color_a = {0.7f, 0.1f, 0.1f};
    red.color_b = {0.4f, 0.05f, 0.05f};
    blue.color_a = {0.1f, 0.1f, 0.7f};
    blue.color_b = {0.05f, 0.05f, 0.4f};
    const cv::Scalar r = cv::mean(MakeTextureTile(red, 64));
    const cv::Scalar b = cv::mean(MakeTextureTile(blue, 64));
    EXPECT_GT(r[2], r[0]) << ToString(kind);  // BGR: red channel dominates
    EXPECT_GT(b[0], b[2]) << ToString(kind);
  }
}

TEST(TextureTest, ImageTextureIsLoadedAndResized) {
  const auto path = std::filesystem::temp_directory_path() / "glassbot_texture_test.png";
  cv::Mat img(40, 60, CV_8UC3, cv::Scalar(10, 200, 30));
  ASSERT_TRUE(cv::imwrite(path.string(), img));
  Texture t;
  t.kind = TextureKind::kImage;
  t.image = path.string();
  cv::Mat tile = MakeTextureTile(t, 32);
  EXPECT_EQ(tile.size(), cv::Size(32, 32));
  EXPECT_NEAR(cv::mean(tile)[1], 200.0, 1.0);
  std::filesystem::remove(path);
}

TEST(TextureTest, MissingImageNamesTheFile) {
  Texture t;
  t.kind = TextureKind::kImage;
  t.image = "no/such/texture.png";
  try {
    MakeTextureTile(t, 32);
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/texture.png"), std::string::npos) << e.what();
    EXPECT_EQ(e.kind(), Error::Kind::kBadInput);
  }
}

TEST(TextureTest, BadTileSizeThrows) {
  EXPECT_THROW(MakeTextureTile(Make(TextureKind::kTiles), 4), Error);
  EXPECT_THROW(MakeTextureTile(Make(TextureKind::kTiles), 5000), Error);
}

}  // namespace
}  // namespace glassbot::scenes
