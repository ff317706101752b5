#include "features.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "glassbot/error.hpp"

namespace glassbot::detector::internal {
namespace {

TEST(MichelsonTest, IsMaxMinusMinOverMaxPlusMin) {
  EXPECT_DOUBLE_EQ(MichelsonContrast(150, 50), 0.5);
  EXPECT_DOUBLE_EQ(MichelsonContrast(200, 200), 0.0);
  EXPECT_DOUBLE_EQ(MichelsonContrast(255, 0), 1.0);
  EXPECT_DOUBLE_EQ(MichelsonContrast(0, 0), 0.0);
}

TEST(MichelsonTest, PointContrastOfAKnownPatch) {
  // left half grey 50, right half grey 150: a patch across the edge has contrast 0.5, one
  // inside either half has none
  cv::Mat image(48, 64, CV_8UC3, cv::Scalar(50, 50, 50));
  image(cv::Rect(32, 0, 32, 48)).setTo(cv::Scalar(150, 150, 150));
  const FeatureMaps maps = ComputeFeatureMaps(image, Options{});
  EXPECT_NEAR(SampleFeatures(maps, 32, 24).michelson, 0.5, 1e-3);
  EXPECT_NEAR(SampleFeatures(maps, 8, 24).michelson, 0.0, 1e-6);
  EXPECT_NEAR(SampleFeatures(maps, 56, 24).michelson, 0.0, 1e-6);
}

TEST(SaturationTest, MatchesHsv) {
  EXPECT_EQ(Saturation(cv::Vec3b(0, 0, 255)), 255);
  EXPECT_EQ(Saturation(cv::Vec3b(100, 100, 100)), 0);
  EXPECT_EQ(Saturation(cv::Vec3b(100, 200, 200)), 128);  // 255 * 100 / 200, rounded
  EXPECT_EQ(Saturation(cv::Vec3b(0, 0, 0)), 0);
}

cv::Mat Gradient(int width, int height, bool inverted) {
  cv::Mat image(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const int v = 20 + (x * 7 + y * 3) % 200;
      const int g = inverted ? 240 - v : v;
      image.at<cv::Vec3b>(y, x) = cv::Vec3b(g, g, g);
    }
  return image;
}

TEST(NccTest, OneForTheSamePatchMinusOneForItsNegativeUndefinedWhenFlat) {
  const Options options;
  const FeatureMaps maps = ComputeFeatureMaps(Gradient(64, 64, false), options);
  const FeatureMaps negative = ComputeFeatureMaps(Gradient(64, 64, true), options);
  const int n = options.ncc_samples * options.ncc_samples;
  std::vector<float> a(n), b(n), c(n);
  ASSERT_TRUE(SampleNormalizedPatch(maps, 20, 20, options.ncc_samples, a.data()));
  ASSERT_TRUE(SampleNormalizedPatch(maps, 20, 20, options.ncc_samples, b.data()));
  ASSERT_TRUE(SampleNormalizedPatch(negative, 20, 20, options.ncc_samples, c.data()));
  EXPECT_NEAR(NormalizedCrossCorrelation(a.data(), b.data(), n), 1.0, 1e-5);
  EXPECT_NEAR(NormalizedCrossCorrelation(a.data(), c.data(), n), -1.0, 1e-5);

  const FeatureMaps flat = ComputeFeatureMaps(cv::Mat(64, 64, CV_8UC3, cv::Scalar(90, 90, 90)), options);
  EXPECT_FALSE(SampleNormalizedPatch(flat, 20, 20, options.ncc_samples, a.data()));
}

TEST(NccTest, AffineIntensityChangeKeepsCorrelation) {
  // glass that lowers contrast and tints keeps the pattern: NCC is invariant to gain and offset
  cv::Mat image = Gradient(64, 64, false);
  cv::Mat dimmed;
  image.convertTo(dimmed, CV_8UC3, 0.5, 40);
  const Options options;
  const int n = options.ncc_samples * options.ncc_samples;
  std::vector<float> a(n), b(n);
  SampleNormalizedPatch(ComputeFeatureMaps(image, options), 30, 30, options.ncc_samples, a.data());
  SampleNormalizedPatch(ComputeFeatureMaps(dimmed, options), 30, 30, options.ncc_samples, b.data());
  EXPECT_GT(NormalizedCrossCorrelation(a.data(), b.data(), n), 0.99);
}

TEST(HighlightTest, BrightUnsaturatedSpotIsAHighlightAndDistanceGrowsAwayFromIt) {
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(90, 110, 100));
  cv::circle(image, cv::Point(100, 100), 4, cv::Scalar(250, 250, 250), cv::FILLED);
  const FeatureMaps maps = ComputeFeatureMaps(image, Options{});
  EXPECT_EQ(maps.highlight.at<std::uint8_t>(100, 100), 255);
  EXPECT_EQ(maps.highlight.at<std::uint8_t>(200, 250), 0);
  const float near = SampleFeatures(maps, 102, 100).highlight_distance;
  const float mid = SampleFeatures(maps, 130, 100).highlight_distance;
  const float far = SampleFeatures(maps, 250, 200).highlight_distance;
  EXPECT_LT(near, 10.0f);
  EXPECT_LT(near, mid);
  EXPECT_LT(mid, far);
  // distances are in reference (640 px) pixels: 30 px at 320 wide is about 60
  EXPECT_NEAR(mid, 2 * (30 - 4), 12);
}

TEST(HighlightTest, ABrightFlatWallIsNoHighlight) {
  // a large white surface is bright and unsaturated but not above its local mean
  const FeatureMaps maps = ComputeFeatureMaps(cv::Mat(240, 320, CV_8UC3, cv::Scalar(245, 245, 245)), Options{});
  EXPECT_EQ(cv::countNonZero(maps.highlight), 0);
}

TEST(HighlightTest, BrightTilesBetweenDarkGroutAreNoHighlightButASpotBesideThemIs) {
  // white tiles between 2 px grout lines on the left half, at every pitch from 8 to 24 px (so
  // that some cell centre lines up with the ring), a grey wall with one small bright spot on
  // the right half: each tile pixel is far above its opening (the grout: a top-hat took the
  // tiles for highlights), yet other tile pixels as bright lie all round it
  for (int pitch = 8; pitch <= 24; ++pitch) {
    cv::Mat image(240, 320, CV_8UC3, cv::Scalar(120, 125, 120));
    cv::rectangle(image, cv::Rect(0, 0, 160, 240), cv::Scalar(236, 238, 234), cv::FILLED);
    const cv::Scalar grout(90, 110, 95);
    for (int i = 0; i < 240; i += pitch) {
      cv::rectangle(image, cv::Rect(0, i, 160, 2), grout, cv::FILLED);
      if (i < 160) cv::rectangle(image, cv::Rect(i, 0, 2, 240), grout, cv::FILLED);
    }
    cv::circle(image, cv::Point(240, 120), 3, cv::Scalar(252, 252, 252), cv::FILLED);
    const FeatureMaps maps = ComputeFeatureMaps(image, Options{});
    EXPECT_EQ(cv::countNonZero(maps.highlight(cv::Rect(0, 0, 160, 240))), 0) << "pitch " << pitch;
    EXPECT_EQ(maps.highlight.at<std::uint8_t>(120, 240), 255) << "pitch " << pitch;
  }
}

TEST(HighlightTest, AShortStreakIsAHighlightALongStripeIsNot) {
  // a reflected tube light: a bright streak 4 x 24 px, upright on the left and lying on the
  // right, over a grey pane; and a bright stripe of the same width across the whole image
  cv::Mat image(240, 320, CV_8UC3, cv::Scalar(110, 115, 112));
  cv::rectangle(image, cv::Rect(60, 60, 4, 24), cv::Scalar(250, 250, 250), cv::FILLED);
  cv::rectangle(image, cv::Rect(200, 60, 24, 4), cv::Scalar(250, 250, 250), cv::FILLED);
  cv::rectangle(image, cv::Rect(120, 0, 4, 240), cv::Scalar(250, 250, 250), cv::FILLED);
  const FeatureMaps maps = ComputeFeatureMaps(image, Options{});
  EXPECT_EQ(maps.highlight.at<std::uint8_t>(72, 61), 255);
  EXPECT_EQ(maps.highlight.at<std::uint8_t>(61, 212), 255);
  EXPECT_EQ(cv::countNonZero(maps.highlight(cv::Rect(110, 0, 24, 240))), 0);
}

TEST(FeatureMapsTest, RejectsEmptyAndWrongTypeImages) {
  EXPECT_THROW(ComputeFeatureMaps(cv::Mat(), Options{}), Error);
  EXPECT_THROW(ComputeFeatureMaps(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), Options{}), Error);
}

}  // namespace
}  // namespace glassbot::detector::internal
