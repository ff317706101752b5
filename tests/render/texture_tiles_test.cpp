// The mipmap chain the renderer uploads for each texture: GL's level sizes, and each level the
// 2x2 box average of the one above (what glGenerateMipmap is specified to approximate).
#include "texture_tiles.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

namespace glassbot::render::internal {
namespace {

TEST(MipChainTest, HalvesEachLevelDownToOnePixelAsGlSizesThem) {
  const std::vector<cv::Mat> levels = MipChain(cv::Mat(100, 100, CV_8UC3, cv::Scalar(1, 2, 3)));
  // GL: level l is max(1, floor(size / 2^l)), 1 + floor(log2(100)) = 7 levels
  const std::vector<int> sizes = {100, 50, 25, 12, 6, 3, 1};
  ASSERT_EQ(levels.size(), sizes.size());
  for (std::size_t l = 0; l < sizes.size(); ++l) {
    EXPECT_EQ(levels[l].cols, sizes[l]) << "level " << l;
    EXPECT_EQ(levels[l].rows, sizes[l]) << "level " << l;
    EXPECT_EQ(levels[l].type(), CV_8UC3);
  }
  EXPECT_EQ(levels.back().at<cv::Vec3b>(0, 0), cv::Vec3b(1, 2, 3));  // a flat tile stays flat
}

TEST(MipChainTest, EachLevelIsTheBoxAverageOfTheOneAbove) {
  // one-pixel stripes of 40 and 200 in a 256 px tile: every coarser level is their mean, 120,
  // with no bias (each level rounding up would brighten the far floor of every render)
  cv::Mat tile(256, 256, CV_8UC3);
  for (int x = 0; x < tile.cols; ++x) tile.col(x).setTo(cv::Scalar::all(x % 2 ? 200 : 40));
  const std::vector<cv::Mat> levels = MipChain(tile);
  ASSERT_EQ(levels.size(), 9u);
  EXPECT_EQ(levels[0].at<cv::Vec3b>(5, 7), cv::Vec3b(200, 200, 200));  // level 0 is the tile
  for (std::size_t l = 1; l < levels.size(); ++l) {
    double lo = 0, hi = 0;
    cv::minMaxLoc(levels[l].reshape(1), &lo, &hi);
    EXPECT_EQ(lo, 120.0) << "level " << l;
    EXPECT_EQ(hi, 120.0) << "level " << l;
  }
}

}  // namespace
}  // namespace glassbot::render::internal
