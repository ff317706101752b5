// 2-D synthetic glass data: determinism, the cues glass leaves on the pixels, masks that match
// the glass patches and never the opaque ones, options and the data-set files.
#include "glassbot/scenes/synth2d.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "glassbot/error.hpp"

namespace glassbot::scenes {
namespace {

bool Identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

TEST(Synth2dTest, SameSeedAndIndexGiveTheSameSample) {
  Synth2dOptions o;
  for (int index : {0, 5, 17}) {
    Synth2dSample a = GenerateSynth2d(o, 42, index);
    Synth2dSample b = GenerateSynth2d(o, 42, index);
    EXPECT_TRUE(Identical(a.bgr, b.bgr)) << index;
    EXPECT_TRUE(Identical(a.mask, b.mask)) << index;
    EXPECT_EQ(Synth2dMetaJson(a), Synth2dMetaJson(b));
  }
  // other index or other seed: another picture
  EXPECT_FALSE(Identical(GenerateSynth2d(o, 42, 0).bgr, GenerateSynth2d(o, 42, 1).bgr));
  EXPECT_FALSE(Identical(GenerateSynth2d(o, 42, 0).bgr, GenerateSynth2d(o, 43, 0).bgr));
}

TEST(Synth2dTest, SampleHasTheRequestedSizeAndTypes) {
  Synth2dOptions o;
  o.width = 200;
  o.height = 150;
  Synth2dSample s = GenerateSynth2d(o, 1, 3);
  EXPECT_EQ(s.bgr.size(), cv::Size(200, 150));
  EXPECT_EQ(s.bgr.type(), CV_8UC3);
  EXPECT_EQ(s.mask.size(), cv::Size(200, 150));
  EXPECT_EQ(s.mask.type(), CV_8UC1);
  EXPECT_TRUE(s.bgr_glass_free.empty());  // only on request
}

// saturation of HSV (0..255) and local Michelson contrast of the intensity in a 7x7 window
cv::Mat Saturation(const cv::Mat& bgr) {
  cv::Mat hsv, ch[3];
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::split(hsv, ch);
  cv::Mat s;
  ch[1].convertTo(s, CV_32F);
  return s;
}
cv::Mat Michelson(const cv::Mat& bgr) {
  cv::Mat gray, lo, hi;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  gray.convertTo(gray, CV_32F);
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, {7, 7});
  cv::erode(gray, lo, k);
  cv::dilate(gray, hi, k);
  return (hi - lo) / (hi + lo + 1.0);
}
cv::Mat CrCb(const cv::Mat& bgr) {
  cv::Mat ycc;
  cv::cvtColor(bgr, ycc, cv::COLOR_BGR2YCrCb);
  ycc.convertTo(ycc, CV_32FC3);
  return ycc;
}

TEST(Synth2dTest, GlassLowersSaturationAndContrastAndShiftsChroma) {
  Synth2dOptions o;
  o.p_no_glass = 0;
  o.p_highlight = 0;  // highlights raise local contrast on purpose; measured separately
  o.keep_glass_free = true;
  double sat_glass = 0, sat_free = 0, mc_glass = 0, mc_free = 0, chroma_shift = 0;
  double pixels = 0;
  int images_with_glass = 0;
  for (int i = 0; i < 16; ++i) {
    Synth2dSample s = GenerateSynth2d(o, 9, i);
    ASSERT_FALSE(s.bgr_glass_free.empty());
    cv::Mat inner;
    cv::erode(s.mask, inner, cv::getStructuringElement(cv::MORPH_RECT, {9, 9}));
    const double n = cv::countNonZero(inner);
    if (n == 0) continue;
    ++images_with_glass;
    pixels += n;
    cv::Mat m;
    inner.convertTo(m, CV_32F, 1.0 / 255.0);
    sat_glass += cv::sum(Saturation(s.bgr).mul(m))[0];
    sat_free += cv::sum(Saturation(s.bgr_glass_free).mul(m))[0];
    mc_glass += cv::sum(Michelson(s.bgr).mul(m))[0];
    mc_free += cv::sum(Michelson(s.bgr_glass_free).mul(m))[0];
    cv::Mat d;
    cv::absdiff(CrCb(s.bgr), CrCb(s.bgr_glass_free), d);
    const cv::Scalar sum = cv::mean(d, inner);
    chroma_shift += (sum[1] + sum[2]) * n;
  }
  ASSERT_GE(images_with_glass, 12);
  sat_glass /= pixels;
  sat_free /= pixels;
  mc_glass /= pixels;
  mc_free /= pixels;
  chroma_shift /= pixels;
  EXPECT_LT(sat_glass, 0.95 * sat_free) << sat_glass << " vs " << sat_free;
  EXPECT_LT(mc_glass, 0.9 * mc_free) << mc_glass << " vs " << mc_free;
  EXPECT_GT(chroma_shift, 1.0);  // mean |dCr| + |dCb| in 8-bit levels
  // ...but it stays subtle: glass is not a flat cartoon fill
  EXPECT_GT(mc_glass, 0.3 * mc_free);
}

TEST(Synth2dTest, HighlightsAreNearWhiteAndOnGlass) {
  Synth2dOptions o;
  o.p_no_glass = 0;
  o.p_highlight = 1;
  o.max_opaque = 0;
  o.keep_glass_free = true;
  o.p_jpeg = 0;
  int brightened = 0, total = 0;
  for (int i = 0; i < 8; ++i) {
    Synth2dSample s = GenerateSynth2d(o, 21, i);
    // pixels that became much brighter and nearly white: highlight pixels
    cv::Mat gray, gray_free, sat;
    cv::cvtColor(s.bgr, gray, cv::COLOR_BGR2GRAY);
    cv::cvtColor(s.bgr_glass_free, gray_free, cv::COLOR_BGR2GRAY);
    cv::Mat lit = (gray > 215) & (gray_free < 200) & (Saturation(s.bgr) < 60);
    total += cv::countNonZero(lit);
    brightened += cv::countNonZero(lit & s.mask);
  }
  ASSERT_GT(total, 0);
  EXPECT_GT(brightened, 0.9 * total);  // highlights sit on the glass
}

TEST(Synth2dTest, GlintsAreSmallBrightSpotsThatChangeNothingElse) {
  Synth2dOptions with, without;
  with.p_glints = 1;
  without.p_glints = 0;
  with.p_jpeg = without.p_jpeg = 0;  // JPEG blocks would spread a change
  for (int i = 0; i < 6; ++i) {
    const Synth2dSample a = GenerateSynth2d(with, 5, i);
    const Synth2dSample b = GenerateSynth2d(without, 5, i);
    EXPECT_GE(a.glints, 1);
    EXPECT_LE(a.glints, with.max_glints);
    EXPECT_EQ(b.glints, 0);
    // the same scene and the same glass: glints are background, never in the mask
    EXPECT_TRUE(Identical(a.mask, b.mask)) << i;
    EXPECT_EQ(a.patches.size(), b.patches.size());
    cv::Mat gray_a, gray_b;
    cv::cvtColor(a.bgr, gray_a, cv::COLOR_BGR2GRAY);
    cv::cvtColor(b.bgr, gray_b, cv::COLOR_BGR2GRAY);
    const cv::Mat brighter = (gray_a - gray_b) > 2;  // 8-bit differences saturate at 0
    const cv::Mat darker = (gray_b - gray_a) > 2;
    EXPECT_GT(cv::countNonZero(brighter), 0) << i;
    EXPECT_LT(cv::countNonZero(brighter), 0.03 * a.bgr.total()) << i;  // small spots
    EXPECT_EQ(cv::countNonZero(darker), 0) << i;                     // that only brighten
  }
}

TEST(Synth2dTest, GlassChangesOnlyPixelsOfItsPatches) {
  Synth2dOptions o;
  o.p_no_glass = 0;
  o.p_jpeg = 0;  // JPEG blocks would carry a change a few pixels further
  o.keep_glass_free = true;
  for (int i = 0; i < 6; ++i) {
    Synth2dSample s = GenerateSynth2d(o, 3, i);
    // the glass patches' boxes, grown by the camera blur
    cv::Mat near = cv::Mat::zeros(s.mask.size(), CV_8U), diff;
    for (const Synth2dPatch& p : s.patches)
      if (p.glass) near(p.bbox).setTo(255);
    cv::dilate(near, near, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
    EXPECT_EQ(cv::countNonZero(s.mask & ~near), 0);
    cv::absdiff(s.bgr, s.bgr_glass_free, diff);
    cv::cvtColor(diff, diff, cv::COLOR_BGR2GRAY);
    diff.setTo(0, near);
    EXPECT_EQ(cv::countNonZero(diff), 0) << "sample " << i;
  }
}

TEST(Synth2dTest, MaskIsTheUnionOfVisibleGlassPatches) {
  Synth2dOptions o;
  for (int i = 0; i < 12; ++i) {
    Synth2dSample s = GenerateSynth2d(o, 5, i);
    cv::Mat in_boxes = cv::Mat::zeros(s.mask.size(), CV_8U);
    int glass_px = 0;
    for (const Synth2dPatch& p : s.patches) {
      if (!p.glass) continue;
      in_boxes(p.bbox).setTo(255);
      glass_px += p.visible_px;
      if (p.visible_px > 0) {
        EXPECT_GT(cv::countNonZero(s.mask(p.bbox)), 0);
      }
      EXPECT_GE(p.strength, o.strength_min);
      EXPECT_LE(p.strength, o.strength_max);
    }
    cv::Mat outside = s.mask & ~in_boxes;
    EXPECT_EQ(cv::countNonZero(outside), 0) << "sample " << i;
    EXPECT_EQ(cv::countNonZero(s.mask), glass_px) << "sample " << i;
    // 0/255 only, and exactly the glass label
    EXPECT_EQ(cv::countNonZero((s.mask != 0) & (s.mask != 255)), 0);
    EXPECT_TRUE(Identical(s.mask, s.labels == 2));
  }
}

TEST(Synth2dTest, OpaquePatchesAreNeverInTheMask) {
  Synth2dOptions o;
  o.max_opaque = 4;
  int opaque_px = 0;
  for (int i = 0; i < 12; ++i) {
    Synth2dSample s = GenerateSynth2d(o, 8, i);
    cv::Mat opaque = s.labels == 1;
    opaque_px += cv::countNonZero(opaque);
    EXPECT_EQ(cv::countNonZero(opaque & s.mask), 0);
    int listed = 0;
    for (const Synth2dPatch& p : s.patches)
      if (!p.glass && p.kind != "shadow") listed += p.visible_px;
    EXPECT_EQ(listed, cv::countNonZero(opaque)) << "sample " << i;
  }
  EXPECT_GT(opaque_px, 0);  // the negatives are really there
}

TEST(Synth2dTest, SomeImagesHaveNoGlass) {
  Synth2dOptions o;
  o.p_no_glass = 1.0;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(cv::countNonZero(GenerateSynth2d(o, 2, i).mask), 0);
  o.p_no_glass = 0.0;
  for (int i = 0; i < 4; ++i) EXPECT_GT(cv::countNonZero(GenerateSynth2d(o, 2, i).mask), 0);
}

TEST(Synth2dTest, FamiliesRestrictTheSurfaces) {
  Synth2dOptions o;
  o.families = {TextureKind::kWood, TextureKind::kBrick};
  for (int i = 0; i < 8; ++i) {
    for (TextureKind k : GenerateSynth2d(o, 4, i).surfaces)
      EXPECT_TRUE(k == TextureKind::kWood || k == TextureKind::kBrick) << ToString(k);
  }
}

TEST(Synth2dTest, ParseTextureFamilies) {
  EXPECT_EQ(ParseTextureFamilies("tiles,wood"),
            (std::vector<TextureKind>{TextureKind::kTiles, TextureKind::kWood}));
  EXPECT_THROW(ParseTextureFamilies("tiles,marble"), Error);
  EXPECT_THROW(ParseTextureFamilies("tiles,,wood"), Error);
  EXPECT_THROW(ParseTextureFamilies("image"), Error);
  EXPECT_THROW(ParseTextureFamilies(""), Error);
}

TEST(Synth2dTest, ValidateNamesTheField) {
  auto message = [](const Synth2dOptions& o) {
    try {
      o.Validate();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Synth2dOptions o;
  EXPECT_EQ(message(o), "");
  o.width = 10;
  EXPECT_NE(message(o).find("width"), std::string::npos);
  o = {};
  o.strength_min = 0.8;
  o.strength_max = 0.5;
  EXPECT_NE(message(o).find("strength_max"), std::string::npos);
  o = {};
  o.families.clear();
  EXPECT_NE(message(o).find("families"), std::string::npos);
  o = {};
  o.p_jpeg = std::nan("");
  EXPECT_NE(message(o).find("p_jpeg"), std::string::npos);
  o = {};
  o.max_glints = 0;
  EXPECT_NE(message(o).find("max_glints"), std::string::npos);
  o = {};
  o.weight_pane = o.weight_bottle = o.weight_ellipse = o.weight_spill = 0;
  EXPECT_NE(message(o).find("weight"), std::string::npos);
}

TEST(Synth2dTest, WritesImagesMasksAndMeta) {
  const auto dir = std::filesystem::temp_directory_path() / "glassbot_synth2d_test";
  std::filesystem::remove_all(dir);
  Synth2dOptions o;
  o.width = 96;
  o.height = 64;
  WriteSynth2dDataset(dir.string(), 3, 7, o);
  for (const char* name : {"00000.png", "00001.png", "00002.png"}) {
    cv::Mat img = cv::imread((dir / "images" / name).string(), cv::IMREAD_UNCHANGED);
    cv::Mat mask = cv::imread((dir / "masks" / name).string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(img.empty()) << name;
    ASSERT_FALSE(mask.empty()) << name;
    EXPECT_EQ(img.type(), CV_8UC3);
    EXPECT_EQ(mask.type(), CV_8UC1);
    EXPECT_EQ(mask.size(), img.size());
  }
  // the files are exactly the samples
  EXPECT_TRUE(Identical(cv::imread((dir / "masks" / "00001.png").string(), cv::IMREAD_UNCHANGED),
                        GenerateSynth2d(o, 7, 1).mask));
  std::ifstream meta(dir / "meta.jsonl");
  std::string line;
  int lines = 0;
  while (std::getline(meta, line)) {
    EXPECT_NE(line.find("\"index\":" + std::to_string(lines)), std::string::npos) << line;
    EXPECT_NE(line.find("\"patches\""), std::string::npos);
    ++lines;
  }
  EXPECT_EQ(lines, 3);
  EXPECT_THROW(WriteSynth2dDataset(dir.string(), 0, 7, o), Error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace glassbot::scenes
