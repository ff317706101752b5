// The detector interface and factory: names, what each detector reads, the per-pixel region rule.
#include "glassbot/detector/glass_detector.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "glassbot/detector/detector.hpp"
#include "glassbot/detector/evaluation.hpp"
#include "glassbot/error.hpp"
#include "synthetic_images.hpp"

namespace glassbot::detector {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::kBadInput);
    return e.what();
  }
  return "no error";
}

DetectorInput MaskInput(const cv::Mat& mask) {
  DetectorInput input;
  input.truth = mask;
  input.size = mask.size();
  return input;
}

TEST(GlassDetectorTest, TheFactoryKnowsEveryNameAndSaysWhatReplacedTheOldOnes) {
  for (const std::string name : {"crba", "truth", "none"})
    EXPECT_EQ(MakeDetector(name, {})->name(), name);
  EXPECT_THAT(ErrorOf([] { MakeDetector("yolo", {}); }),
              HasSubstr("detector: 'yolo' is not one of crba, net, onnx:FILE, truth, none"));
  EXPECT_THAT(ErrorOf([] { ParseDetectorName("oracle"); }), HasSubstr("write truth"));
  EXPECT_THAT(ErrorOf([] { ParseDetectorName("blind"); }), HasSubstr("write none"));
  DetectorConfig missing;
  missing.reward_model_path = "/nonexistent/model.json";
  EXPECT_THAT(ErrorOf([&] { MakeDetector("crba", missing); }),
              HasSubstr("/nonexistent/model.json"));
  DetectorConfig bad;
  bad.options.k = 0;
  EXPECT_THAT(ErrorOf([&] { MakeDetector("none", bad); }), HasSubstr("k = 0"));
}

TEST(GlassDetectorTest, EachDetectorSaysWhatItReadsAndFailsClearlyWithoutIt) {
  EXPECT_TRUE(MakeDetector("crba", {})->needs().color);
  EXPECT_TRUE(MakeDetector("truth", {})->needs().truth);
  EXPECT_FALSE(MakeDetector("none", {})->needs().color);
  EXPECT_FALSE(MakeDetector("none", {})->needs().truth);
  DetectorInput photo;
  photo.bgr = cv::Mat(48, 64, CV_8UC3, cv::Scalar(90, 90, 90));
  photo.size = photo.bgr.size();
  EXPECT_THAT(ErrorOf([&] { MakeDetector("truth", {})->Detect(photo, 1); }),
              HasSubstr("detector truth: needs a ground-truth mask"));
  EXPECT_THAT(
      ErrorOf([&] { MakeDetector("crba", {})->Detect(MaskInput(cv::Mat(48, 64, CV_8UC1)), 1); }),
      HasSubstr("detector crba: needs a colour image"));
}

// The paper's detector behind the interface gives what it gives on its own.
TEST(GlassDetectorTest, CrbaThroughTheInterfaceIsTheCollectiveRewardDetector) {
  const cv::Rect pane(40, 30, 60, 50);
  const cv::Mat image =
      testing::MakeScene(160, 120, testing::Background::kTiles, 7, &pane, nullptr).bgr;
  DetectorInput input;
  input.bgr = image;
  input.size = image.size();
  const Detection a = MakeDetector("crba", {})->Detect(input, 5);
  const Detection b = Detector(RewardModel::Load(DefaultModelPath())).Detect(image, 5);
  ASSERT_EQ(a.regions.size(), b.regions.size());
  for (size_t r = 0; r < a.regions.size(); ++r) EXPECT_EQ(a.regions[r].ratio, b.regions[r].ratio);
  EXPECT_TRUE(a.probability.empty());
}

// A region is highlighted when more than 0.25 of its pixels are glass, whatever the nodes see.
TEST(GlassDetectorTest, TruthHighlightsTheRegionsMoreThanAQuarterOfWhosePixelsAreGlass) {
  // 640x480: regions of 160x160; glass over 30 % of region (0, 0) and 20 % of region (0, 1)
  cv::Mat mask(480, 640, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(0, 0, 160, 48)) = 255;    // 30 % of region (0, 0)
  mask(cv::Rect(160, 0, 160, 32)) = 255;  // 20 % of region (0, 1)
  const Detection d = MakeDetector("truth", {})->Detect(MaskInput(mask), 1);
  EXPECT_NEAR(d.At(0, 0).ratio, 0.3, 1e-9);
  EXPECT_NEAR(d.At(0, 1).ratio, 0.2, 1e-9);
  EXPECT_TRUE(d.At(0, 0).highlighted);
  EXPECT_FALSE(d.At(0, 1).highlighted);
  EXPECT_EQ(d.HighlightedCount(), 1);
  // the nodes are crba's, so node-level figures compare one to one
  EXPECT_EQ(d.nodes.size(), DetectFromMask(mask, {}).nodes.size());
}

TEST(GlassDetectorTest, AProbabilityMapGivesNodeScoresAndTravelsWithTheDetection) {
  cv::Mat probability(120, 160, CV_32FC1, cv::Scalar(0.2f));
  probability(cv::Rect(0, 0, 40, 40)) = 0.9f;
  const cv::Mat glass = probability >= 0.5f;
  const Detection d = DetectFromGlassPixels(glass, probability, {});
  ASSERT_EQ(d.probability.width, 160);
  ASSERT_EQ(d.probability.height, 120);
  EXPECT_FLOAT_EQ(d.probability.At(5, 5), 0.9f);
  EXPECT_FLOAT_EQ(d.probability.At(100, 100), 0.2f);
  for (const Node& n : d.nodes) {
    EXPECT_EQ(n.transparent, n.x < 40 && n.y < 40);
    EXPECT_FLOAT_EQ(static_cast<float>(n.score), n.transparent ? 0.9f : 0.2f);
  }
  EXPECT_TRUE(d.At(0, 0).highlighted);  // 40x40 of a 40x40 region
  EXPECT_EQ(d.HighlightedCount(), 1);
}

TEST(GlassDetectorTest, NoneSeesNothingInAGridOfTheFramesGeometry) {
  DetectorInput input;
  input.size = {320, 240};
  const Detection d = MakeDetector("none", {})->Detect(input, 1);
  EXPECT_EQ(d.width, 320);
  EXPECT_EQ(d.regions.size(), 12u);
  EXPECT_EQ(d.HighlightedCount(), 0);
  EXPECT_EQ(d.At(2, 3).x + d.At(2, 3).w, 320);
  EXPECT_THAT(ErrorOf([] { MakeDetector("none", {})->Detect(DetectorInput{}, 1); }),
              HasSubstr("the input has no size"));
}

TEST(ScoresTest, MccIsNotFooledByHighlightingEverythingWhereMostIsGlass) {
  Scores all;  // 8 of 10 glass, everything called glass: F1 0.89, MCC 0
  for (int i = 0; i < 10; ++i) all.Add(true, i < 8);
  EXPECT_NEAR(all.F1(), 16.0 / 18.0, 1e-12);
  EXPECT_EQ(all.Mcc(), 0.0);
  Scores perfect;
  for (int i = 0; i < 10; ++i) perfect.Add(i < 8, i < 8);
  EXPECT_NEAR(perfect.Mcc(), 1.0, 1e-12);
  Scores inverted;
  for (int i = 0; i < 10; ++i) inverted.Add(i >= 8, i < 8);
  EXPECT_NEAR(inverted.Mcc(), -1.0, 1e-12);
}

}  // namespace
}  // namespace glassbot::detector
