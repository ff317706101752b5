#include "glassbot/detector/detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <thread>
#include <tuple>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "glassbot/error.hpp"
#include "synthetic_images.hpp"

namespace glassbot::detector {
namespace {

using testing::Background;
using testing::MakeScene;

Detector MakeCrba(Mode mode = Mode::kFast, int threads = 1) {
  Options options;
  options.mode = mode;
  options.threads = threads;
  return Detector(RewardModel::Load(DefaultModelPath()), options);
}

bool SameResult(const Detection& a, const Detection& b) {
  if (a.regions.size() != b.regions.size() || a.nodes.size() != b.nodes.size()) return false;
  for (size_t n = 0; n < a.nodes.size(); ++n) {
    if (a.nodes[n].score != b.nodes[n].score || a.nodes[n].transparent != b.nodes[n].transparent) return false;
  }
  for (size_t r = 0; r < a.regions.size(); ++r) {
    if (a.regions[r].ratio != b.regions[r].ratio) return false;
  }
  return true;
}

TEST(DetectorTest, SameImageAndSeedGiveTheSameResultForAnyThreadCount) {
  const cv::Rect glass(200, 150, 200, 180);
  const auto scene = MakeScene(640, 480, Background::kBricks, 21, &glass, nullptr);
  const Detection one = MakeCrba(Mode::kFast, 1).Detect(scene.bgr, 5);
  EXPECT_TRUE(SameResult(one, MakeCrba(Mode::kFast, 1).Detect(scene.bgr, 5)));
  EXPECT_TRUE(SameResult(one, MakeCrba(Mode::kFast, 2).Detect(scene.bgr, 5)));
  EXPECT_TRUE(SameResult(one, MakeCrba(Mode::kFast, 5).Detect(scene.bgr, 5)));
  const Detection native = MakeCrba(Mode::kNative, 1).Detect(scene.bgr, 5);
  EXPECT_TRUE(SameResult(native, MakeCrba(Mode::kNative, 2).Detect(scene.bgr, 99)));  // no draws
}

TEST(DetectorTest, AFrameAfterOthersOfOtherSizesGivesWhatAFreshThreadGives) {
  // Detect reuses one analysis per thread; nothing of an earlier frame may leak into a later one
  const cv::Rect glass(200, 150, 200, 180);
  const auto scene = MakeScene(640, 480, Background::kBricks, 21, &glass, nullptr);
  const Detector detector = MakeCrba();
  Detection fresh;
  std::thread([&] { fresh = detector.Detect(scene.bgr, 5); }).join();  // a new thread: a new analysis
  const cv::Rect small_glass(60, 40, 80, 60);
  detector.Detect(MakeScene(320, 240, Background::kBlobs, 3, &small_glass, nullptr).bgr, 9);
  detector.Detect(MakeScene(333, 197, Background::kStripes, 4, nullptr, nullptr).bgr, 2);
  EXPECT_TRUE(SameResult(fresh, detector.Detect(scene.bgr, 5)));
}

TEST(DetectorTest, ReportsTheGridNodesAndTiming) {
  const auto scene = MakeScene(320, 240, Background::kTiles, 2, nullptr, nullptr);
  const Detection detection = MakeCrba().Detect(scene.bgr, 1);
  EXPECT_EQ(detection.width, 320);
  EXPECT_EQ(detection.height, 240);
  ASSERT_EQ(detection.regions.size(), 12u);
  EXPECT_EQ(detection.nodes.size(), 12u * 64u);
  for (const Region& r : detection.regions) EXPECT_EQ(r.interior_nodes, 64);
  EXPECT_EQ(detection.At(2, 3).x, 240);
  EXPECT_GT(detection.timing.total_ms, 0.0);
  EXPECT_GE(detection.timing.total_ms, detection.timing.features_ms + detection.timing.rewards_ms);
}

// Any image of at least one pixel is detected on the 4 x 3 grid; in one narrower or lower than
// the grid (one pixel wide, 3 x 2) the regions left without pixels have no nodes and are never
// highlighted (README, glassbot detect).
TEST(DetectorTest, WorksOnOddAndTinySizes) {
  for (const cv::Size size : {cv::Size(333, 197), cv::Size(17, 9), cv::Size(3, 2), cv::Size(1, 1),
                              cv::Size(1, 480), cv::Size(640, 1), cv::Size(640, 3), cv::Size(3, 640),
                              cv::Size(4001, 3)}) {
    const cv::Mat image(size, CV_8UC3, cv::Scalar(30, 120, 200));
    const Detection detection = MakeCrba().Detect(image, 1);
    ASSERT_EQ(detection.regions.size(), 12u) << size;
    for (const Region& r : detection.regions) {
      if (r.w > 0 && r.h > 0) continue;
      EXPECT_EQ(r.interior_nodes, 0) << size;
      EXPECT_FALSE(r.highlighted) << size;
    }
  }
}

TEST(DetectorTest, RejectsEmptyOrNonBgrImages) {
  EXPECT_THROW(MakeCrba().Detect(cv::Mat(), 1), Error);
  EXPECT_THROW(MakeCrba().Detect(cv::Mat(20, 20, CV_8UC1, cv::Scalar(0)), 1), Error);
  EXPECT_THROW(MakeCrba().Detect(cv::Mat(20, 20, CV_32FC3, cv::Scalar(0)), 1), Error);
  EXPECT_THROW(MakeCrba().Detect(cv::Mat(900, 1200, CV_8UC1, cv::Scalar(0)), 1), Error);  // wide
}

// A photograph far wider than the reference is analysed at the reference width: its regions
// and nodes come back in its own pixels, the regions that light up are those of its 640 px
// version, and DetectFromMask lays out the same nodes (eval and the oracle pair them by index).
TEST(DetectorTest, ALargeImageIsAnalysedAtTheReferenceWidthAndReportedInItsOwnPixels) {
  const cv::Rect glass(160, 160, 160, 160);  // region (1, 1)
  const auto scene = MakeScene(640, 480, Background::kTiles, 7, &glass, nullptr);
  cv::Mat large;
  cv::resize(scene.bgr, large, cv::Size(2560, 1920), 0, 0, cv::INTER_CUBIC);
  const Detection small = MakeCrba().Detect(scene.bgr, 7);
  const Detection big = MakeCrba().Detect(large, 7);
  EXPECT_EQ(big.width, 2560);
  EXPECT_EQ(big.height, 1920);
  for (const Region& r : big.regions) {
    EXPECT_EQ(cv::Rect(r.x, r.y, r.w, r.h), cv::Rect(640 * r.col, 640 * r.row, 640, 640));
  }
  ASSERT_EQ(big.nodes.size(), small.nodes.size());
  for (size_t n = 0; n < big.nodes.size(); ++n) {
    const Node& node = big.nodes[n];
    const Region& r = big.regions[node.region];
    EXPECT_TRUE(cv::Rect(r.x, r.y, r.w, r.h).contains(cv::Point(node.x, node.y)));
    EXPECT_NEAR(node.x, 4 * small.nodes[n].x + 1.5, 2.0);  // pixel centre to pixel centre
    EXPECT_NEAR(node.y, 4 * small.nodes[n].y + 1.5, 2.0);
  }
  int agree = 0;
  for (size_t r = 0; r < big.regions.size(); ++r) agree += big.regions[r].highlighted == small.regions[r].highlighted;
  EXPECT_GE(agree, 11);
  EXPECT_TRUE(big.At(1, 1).highlighted);

  cv::Mat mask = cv::Mat::zeros(large.size(), CV_8U);
  mask(cv::Rect(640, 640, 640, 640)).setTo(255);
  const Detection truth = DetectFromMask(mask, Options{});
  ASSERT_EQ(truth.nodes.size(), big.nodes.size());
  for (size_t n = 0; n < truth.nodes.size(); ++n) {
    EXPECT_EQ(truth.nodes[n].x, big.nodes[n].x);
    EXPECT_EQ(truth.nodes[n].y, big.nodes[n].y);
  }
  EXPECT_TRUE(truth.At(1, 1).highlighted);
  EXPECT_EQ(truth.HighlightedCount(), 1);
}

TEST(DetectorTest, InvalidOptionsAreRejectedNamingTheField) {
  Options options;
  options.k = 0;
  try {
    Detector(RewardModel(), options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("k = 0"), std::string::npos) << e.what();
  }
}

TEST(DetectorOptionsTest, SetOverridesANamedFieldAndNamesWhatIsWrong) {
  Options options;
  options.Set("sigma_d", "8.5");
  options.Set("clusters", "12");
  EXPECT_DOUBLE_EQ(options.sigma_d, 8.5);
  EXPECT_EQ(options.clusters, 12);
  EXPECT_NE(std::find(Options::FieldNames().begin(), Options::FieldNames().end(), "kmeans_subsample"),
            Options::FieldNames().end());
  for (const auto& [name, value, message] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"sigmad", "1", "'sigmad' is unknown"},
           {"clusters", "1.5", "clusters = '1.5' is not an integer"},
           {"sigma_d", "", "sigma_d = '' is not a number"},
           {"sigma_d", "nan", ""}}) {
    Options o;
    try {
      o.Set(name, value);
      o.Validate();  // "nan" parses; Validate rejects it
      ADD_FAILURE() << name << "=" << value;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::kBadInput);
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// The shipped model on images the training never saw (this generator is not synth2d).
class UnseenImagesTest : public ::testing::TestWithParam<Background> {};

TEST_P(UnseenImagesTest, GlassPatchIsHighlightedAndOutscoresAnOpaquePatch) {
  const Background family = GetParam();
  int glass_hits = 0, opaque_hits = 0, trials = 0;
  double glass_ratio = 0.0, opaque_ratio = 0.0;
  for (std::uint64_t seed = 100; seed < 104; ++seed) {
    // glass fills region (1, 1); an opaque box fills region (1, 3)
    const cv::Rect glass(160, 160, 160, 160);
    const cv::Rect opaque(480, 160, 160, 160);
    const auto scene = MakeScene(640, 480, family, seed, &glass, &opaque);
    const Detection detection = MakeCrba().Detect(scene.bgr, seed);
    glass_hits += detection.At(1, 1).highlighted;
    opaque_hits += detection.At(1, 3).highlighted;
    glass_ratio += detection.At(1, 1).ratio;
    opaque_ratio += detection.At(1, 3).ratio;
    ++trials;
  }
  std::cout << "glass " << glass_hits << "/" << trials << " (mean ratio " << glass_ratio / trials << "), opaque "
            << opaque_hits << "/" << trials << " (mean ratio " << opaque_ratio / trials << ")\n";
  EXPECT_GE(glass_hits, trials - 1);
  // a flat opaque box lowers Michelson contrast too, so it is not always clear (see the
  // detector's known weaknesses); but it must score well below the glass
  EXPECT_LT(opaque_hits, glass_hits);
  EXPECT_LT(opaque_ratio, glass_ratio - 0.15 * trials);
}

TEST_P(UnseenImagesTest, GlassFreeImageHighlightsAlmostNothing) {
  int highlighted = 0;
  for (std::uint64_t seed = 200; seed < 204; ++seed) {
    const auto scene = MakeScene(320, 240, GetParam(), seed, nullptr, nullptr);
    highlighted += MakeCrba().Detect(scene.bgr, seed).HighlightedCount();
  }
  EXPECT_LE(highlighted, 8);  // of 48 regions
}

INSTANTIATE_TEST_SUITE_P(Families, UnseenImagesTest,
                         ::testing::Values(Background::kTiles, Background::kStripes, Background::kBlobs,
                                           Background::kBricks));

// A photograph no generator of ours made. The spectacles are its only glass; regions (0, 1),
// (0, 2), (1, 1) and (1, 2) hold them (tests/data/photos/README.md).
cv::Mat GraceHopper() {
  cv::Mat bgr =
      cv::imread(GLASSBOT_SOURCE_DIR "/tests/data/photos/grace_hopper.jpg", cv::IMREAD_COLOR);
  EXPECT_FALSE(bgr.empty());
  return bgr;
}
bool HoldsSpectacles(const Region& r) { return r.row <= 1 && (r.col == 1 || r.col == 2); }

TEST(DetectorTest, RunsOnAPhotographAndRepeatsItself) {
  const cv::Mat photo = GraceHopper();
  ASSERT_FALSE(photo.empty());
  const Detection a = MakeCrba().Detect(photo, 7);
  const Detection b = MakeCrba().Detect(photo, 7);
  ASSERT_EQ(a.regions.size(), 12u);
  EXPECT_EQ(a.regions.back().x + a.regions.back().w, photo.cols);  // in the photo's own pixels
  EXPECT_EQ(a.regions.back().y + a.regions.back().h, photo.rows);
  for (size_t r = 0; r < a.regions.size(); ++r)
    EXPECT_EQ(a.regions[r].ratio, b.regions[r].ratio) << r;
}

// Known failure, kept as the target: the shipped model highlights 10 regions, 6 of the 8
// without glass (results/quality.md, "Photographs"). The highlight cue does it: with the
// highlight map off (--option highlight_min_intensity=255 --option highlight_min_excess=255) no
// region is. The flag's white stars and the cap's insignia are small, bright, unsaturated spots
// the map takes for specular highlights, and a highlight's reward reaches tens of pixels around
// it; in the renders and synth2d images the model learnt from, most such spots lie on glass.
TEST(DetectorTest, DISABLED_RegionsOfAPhotographWithoutGlassStayClear) {
  const cv::Mat photo = GraceHopper();
  ASSERT_FALSE(photo.empty());
  int false_regions = 0;
  for (const Region& r : MakeCrba().Detect(photo, 1).regions)
    false_regions += r.highlighted && !HoldsSpectacles(r);
  EXPECT_LE(false_regions, 1);  // of 8
}

TEST(DetectorTest, FastAndNativeAgreeOnMostRegions) {
  int agree = 0, total = 0;
  for (std::uint64_t seed = 300; seed < 304; ++seed) {
    const cv::Rect glass(100 + 40 * static_cast<int>(seed % 3), 140, 220, 200);
    const auto scene = MakeScene(640, 480, static_cast<Background>(seed % 4), seed, &glass, nullptr);
    const Detection fast = MakeCrba(Mode::kFast).Detect(scene.bgr, seed);
    const Detection native = MakeCrba(Mode::kNative).Detect(scene.bgr, seed);
    for (size_t r = 0; r < fast.regions.size(); ++r) {
      agree += fast.regions[r].highlighted == native.regions[r].highlighted;
      ++total;
    }
  }
  EXPECT_GE(agree, total * 3 / 4);
}

TEST(DetectFromMaskTest, UsesTheDetectorsNodesAndThreshold) {
  cv::Mat mask = cv::Mat::zeros(480, 640, CV_8U);
  mask(cv::Rect(0, 0, 160, 160)).setTo(255);   // all of region (0, 0)
  mask(cv::Rect(160, 0, 40, 160)).setTo(255);  // a sliver of (0, 1): 2 of 8 columns
  const Options options;
  const Detection truth = DetectFromMask(mask, options);
  EXPECT_DOUBLE_EQ(truth.At(0, 0).ratio, 1.0);
  EXPECT_TRUE(truth.At(0, 0).highlighted);
  EXPECT_DOUBLE_EQ(truth.At(0, 1).ratio, 0.25);
  EXPECT_FALSE(truth.At(0, 1).highlighted);  // must exceed 0.25
  EXPECT_EQ(truth.HighlightedCount(), 1);
  const Detection detected = MakeCrba().Detect(cv::Mat(480, 640, CV_8UC3, cv::Scalar(9, 9, 9)), 1);
  ASSERT_EQ(truth.nodes.size(), detected.nodes.size());
  for (size_t n = 0; n < truth.nodes.size(); ++n) {
    EXPECT_EQ(truth.nodes[n].x, detected.nodes[n].x);
    EXPECT_EQ(truth.nodes[n].y, detected.nodes[n].y);
  }
  EXPECT_THROW(DetectFromMask(cv::Mat(), options), Error);
  EXPECT_THROW(DetectFromMask(cv::Mat(4, 4, CV_8UC3), options), Error);
}

TEST(OverlayTest, ShadesHighlightedRegionsOnly) {
  const cv::Mat image(240, 320, CV_8UC3, cv::Scalar(100, 100, 100));
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8U);
  mask(cv::Rect(0, 0, 80, 80)).setTo(255);
  const cv::Mat overlay = DrawOverlay(image, DetectFromMask(mask, Options{}));
  ASSERT_EQ(overlay.size(), image.size());
  EXPECT_NE(overlay.at<cv::Vec3b>(60, 40), image.at<cv::Vec3b>(60, 40));
  EXPECT_EQ(overlay.at<cv::Vec3b>(200, 200), image.at<cv::Vec3b>(200, 200));
  EXPECT_THROW(DrawOverlay(cv::Mat(10, 10, CV_8UC3), DetectFromMask(mask, Options{})), Error);
}

}  // namespace
}  // namespace glassbot::detector
