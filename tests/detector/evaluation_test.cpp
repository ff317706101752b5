// The evaluation figures on hand-made cases: pixel IoU, the highlighted-region map, the
// precision-recall sweep over the ensemble threshold, the per-row figures and the position
// guesses, the per-family breakdown from meta.jsonl, and the plot.
#include "glassbot/detector/evaluation.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "glassbot/detector/detector.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot::detector {
namespace {

namespace fs = std::filesystem;

// An empty data set directory (images/, masks/) of this process in the temporary directory.
fs::path EmptyDataset(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "images");
  fs::create_directories(dir / "masks");
  return dir;
}

TEST(EvaluationTest, PixelIoUCountsOverlapOverUnionAcrossImages) {
  cv::Mat predicted(10, 10, CV_8UC1, cv::Scalar(0)), mask = predicted.clone();
  predicted(cv::Rect(0, 0, 6, 10)) = 255;  // 60 px
  mask(cv::Rect(3, 0, 7, 10)) = 1;         // 70 px, any nonzero value counts; 30 px shared
  PixelOverlap o;
  o.Add(predicted, mask);
  EXPECT_EQ(o.intersection_px, 30);
  EXPECT_EQ(o.union_px, 100);
  EXPECT_DOUBLE_EQ(o.IoU(), 0.3);
  // a second image where both are empty adds nothing; one with a false alarm adds to the union
  o.Add(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)));
  EXPECT_DOUBLE_EQ(o.IoU(), 0.3);
  cv::Mat alarm(10, 10, CV_8UC1, cv::Scalar(0));
  alarm(cv::Rect(0, 0, 5, 4)) = 255;
  o.Add(alarm, cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)));
  EXPECT_DOUBLE_EQ(o.IoU(), 30.0 / 120.0);
  EXPECT_DOUBLE_EQ(PixelOverlap{}.IoU(), 1.0);  // nothing anywhere: a perfect match
}

TEST(EvaluationTest, FeetCountColumnsWhoseLowestGlassLiesBelowAboveOrNowhereNearTheTruth) {
  // a 100-row image, 10 columns; the true pane stands in columns 2-7 with its foot at row 60
  cv::Mat mask(100, 10, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(2, 20, 6, 41)) = 1;
  GlassColumns found{10, 100, std::vector<int>(10, -1)};
  found.lowest_row[2] = found.lowest_row[3] = 61;  // within 2 % (2 rows) of the true foot: right
  found.lowest_row[4] = 64;                        // below it: an obstacle in front: false
  found.lowest_row[5] = 49;                        // above it: lost; column 6 none: lost
  found.lowest_row[7] = 60;
  found.lowest_row[9] = 94;  // glass where there is none: false
  FootFigures feet;
  feet.Add(found, mask);
  EXPECT_EQ(feet.columns, 10);
  EXPECT_EQ(feet.false_feet, 2);
  EXPECT_EQ(feet.lost_feet, 2);
  EXPECT_DOUBLE_EQ(feet.FalseShare(), 0.2);
  // where: one false foot in the 4 columns without glass; of the pane's 6 columns, the 1 at
  // either end (5 % of 10 columns, rounded up) are its ends, and the lost feet lie inside
  EXPECT_EQ(feet.free_columns, 4);
  EXPECT_DOUBLE_EQ(feet.OpenShare(), 0.25);
  EXPECT_EQ(feet.end_columns, 2);
  EXPECT_DOUBLE_EQ(feet.EndLostShare(), 0.0);
  EXPECT_DOUBLE_EQ(feet.InsideLostShare(), 0.5);
  FootFigures blind;  // no foot anywhere: every glass column lost, at its ends as inside
  blind.Add(GlassColumns{10, 100, std::vector<int>(10, -1)}, mask);
  EXPECT_DOUBLE_EQ(blind.EndLostShare(), 1.0);
  EXPECT_DOUBLE_EQ(blind.InsideLostShare(), 1.0);
  EXPECT_DOUBLE_EQ(blind.OpenShare(), 0.0);
  // the ground truth's own detection has neither; shares add up over images
  Detection truth;
  truth.width = 10;
  truth.height = 100;
  truth.probability.width = 10;
  truth.probability.height = 100;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 10; ++x) truth.probability.values.push_back(mask.at<std::uint8_t>(y, x));
  feet.Add(LowestGlass(truth, 0.5), mask);
  EXPECT_EQ(feet.columns, 20);
  EXPECT_DOUBLE_EQ(feet.LostShare(), 0.1);
  EXPECT_DOUBLE_EQ(FootFigures{}.FalseShare(), 0.0);
  EXPECT_DOUBLE_EQ(FootFigures{}.EndLostShare(), 0.0);
  EXPECT_DOUBLE_EQ(feet.InsideLostShare(), 0.25);  // the second image's 4 inside lose none
  // columns of another size than the mask are a programming error
  EXPECT_THROW(feet.Add(GlassColumns{5, 100, std::vector<int>(5, -1)}, mask), std::exception);
}

// A 2x2 grid over a 20x20 image, four nodes per region.
Detection Grid() {
  Detection d;
  d.width = d.height = 20;
  d.rows = d.cols = 2;
  for (int r = 0; r < 4; ++r) {
    Region region;
    region.row = r / 2;
    region.col = r % 2;
    region.x = 10 * region.col;
    region.y = 10 * region.row;
    region.w = region.h = 10;
    region.interior_nodes = 4;
    d.regions.push_back(region);
    for (int k = 0; k < 4; ++k) {
      Node n;
      n.region = r;
      n.x = region.x + 2 + 5 * (k % 2);
      n.y = region.y + 2 + 5 * (k / 2);
      d.nodes.push_back(n);
    }
  }
  return d;
}

TEST(EvaluationTest, TheHighlightedMapIsTheUnionOfHighlightedRegions) {
  Detection d = Grid();
  d.regions[1].highlighted = d.regions[2].highlighted = true;
  const cv::Mat map = HighlightedMap(d);
  EXPECT_EQ(cv::countNonZero(map), 200);
  EXPECT_EQ(map.at<std::uint8_t>(5, 15), 255);  // region 1: top right
  EXPECT_EQ(map.at<std::uint8_t>(15, 5), 255);  // region 2: bottom left
  EXPECT_EQ(map.at<std::uint8_t>(5, 5), 0);
}

TEST(EvaluationTest, RegionsSplitByGridRowAndThePositionGuessesCountOnlyTheTruth) {
  // truth: glass in the top-left region and the bottom-right one; the detector highlights the
  // top row and the bottom-left region
  Detection truth = Grid(), predicted = Grid();
  truth.regions[0].highlighted = truth.regions[3].highlighted = true;
  predicted.regions[0].highlighted = predicted.regions[1].highlighted = true;
  predicted.regions[2].highlighted = true;
  GroupResult g;
  Accumulate(predicted, truth, cv::Mat(20, 20, CV_8UC1, cv::Scalar(0)), g);
  ASSERT_EQ(g.region_rows.size(), 2u);
  EXPECT_EQ(g.region_rows[0].true_positives, 1);   // region 0
  EXPECT_EQ(g.region_rows[0].false_positives, 1);  // region 1
  EXPECT_EQ(g.region_rows[1].false_positives, 1);  // region 2
  EXPECT_EQ(g.region_rows[1].false_negatives, 1);  // region 3
  // the rows add up to the whole
  EXPECT_EQ(g.region_rows[0].true_positives + g.region_rows[1].true_positives,
            g.regions.true_positives);
  // highlighting everything finds both glass regions among four; the top row alone finds one
  const Scores every = PositionGuess(g, -1);
  EXPECT_DOUBLE_EQ(every.Precision(), 0.5);
  EXPECT_DOUBLE_EQ(every.Recall(), 1.0);
  const Scores top = PositionGuess(g, 0);
  EXPECT_EQ(top.true_positives, 1);
  EXPECT_EQ(top.false_positives, 1);
  EXPECT_EQ(top.false_negatives, 1);
  EXPECT_EQ(top.true_negatives, 1);
  // the guesses do not depend on what the detector highlighted
  Accumulate(Grid(), truth, cv::Mat(20, 20, CV_8UC1, cv::Scalar(0)), g);
  EXPECT_DOUBLE_EQ(PositionGuess(g, -1).Precision(), 0.5);
  EXPECT_EQ(PositionGuess(g, 1).true_positives, 2);
}

TEST(EvaluationTest, ThePrecisionRecallSweepMatchesCountsByHand) {
  // truth: region 0 all glass, region 3 one glass node; others none
  Detection truth = Grid();
  for (int k = 0; k < 4; ++k) truth.nodes[k].transparent = true;
  truth.nodes[12].transparent = true;
  truth.regions[0].highlighted = true;  // 4/4 > 0.25; region 3: 1/4 is not > 0.25
  // scores: region 0 nodes 0.9, 0.8, 0.3, 0.2; false alarms 0.7 and 0.6 in region 1; the
  // rest 0.1
  Detection predicted = Grid();
  const double scores[16] = {0.9, 0.8, 0.3, 0.2, 0.7, 0.6, 0.1, 0.1,
                             0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1};
  for (int n = 0; n < 16; ++n) predicted.nodes[n].score = scores[n];
  std::vector<PrPoint> nodes, regions;
  PrecisionRecallCurves({predicted}, {truth}, 0.25, 4, nodes, regions);
  ASSERT_EQ(nodes.size(), 4u);  // thresholds 0.125, 0.375, 0.625, 0.875
  EXPECT_DOUBLE_EQ(nodes[1].threshold, 0.375);
  // t = 0.125: 0.9, 0.8, 0.3, 0.2 right, 0.7, 0.6 wrong; regions 0 (right) and 1 (wrong)
  EXPECT_DOUBLE_EQ(nodes[0].precision, 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(nodes[0].recall, 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(regions[0].precision, 0.5);
  EXPECT_DOUBLE_EQ(regions[0].recall, 1.0);
  // t = 0.375: 0.9, 0.8 right, 0.7, 0.6 wrong; region 1 still has 2/4 > 0.25
  EXPECT_DOUBLE_EQ(nodes[1].precision, 0.5);
  EXPECT_DOUBLE_EQ(nodes[1].recall, 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(regions[1].precision, 0.5);
  // t = 0.625: region 1 drops to 1/4, which is not above 0.25
  EXPECT_DOUBLE_EQ(nodes[2].precision, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(regions[2].precision, 1.0);
  EXPECT_DOUBLE_EQ(regions[2].recall, 1.0);
  // t = 0.875: only 0.9: region 0 at 1/4 is no longer highlighted
  EXPECT_DOUBLE_EQ(nodes[3].precision, 1.0);
  EXPECT_DOUBLE_EQ(nodes[3].recall, 1.0 / 5.0);
  EXPECT_DOUBLE_EQ(regions[3].recall, 0.0);
  // recall never rises as the threshold does
  for (size_t i = 1; i < nodes.size(); ++i) EXPECT_LE(nodes[i].recall, nodes[i - 1].recall);
}

TEST(EvaluationTest, BreaksTheFiguresDownByTheMetaFamilyAndTheyAddUp) {
  const fs::path dir = EmptyDataset("glassbot_eval_groups");
  // three images of different sizes: two "pane" (one a JPEG), one "none"
  const std::pair<std::string, cv::Size> images[] = {
      {"000000", {160, 120}}, {"000001", {200, 150}}, {"000002", {160, 120}}};
  for (const auto& [name, size] : images) {
    cv::Mat bgr(size, CV_8UC3);
    cv::randu(bgr, 40, 200);
    cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
    if (name != "000002") mask(cv::Rect(20, 20, 60, 60)) = 255;
    cv::imwrite((dir / "images" / (name + (name == "000001" ? ".jpg" : ".png"))).string(), bgr);
    cv::imwrite((dir / "masks" / (name + ".png")).string(), mask);
  }
  WriteFileAtomically(dir / "meta.jsonl",
                      "{\"name\":\"000000\",\"family\":\"pane\"}\n"
                      "{\"index\":1,\"family\":\"pane\"}\n"
                      "{\"name\":\"000002\",\"family\":\"none\"}\n");
  const RewardModel model = RewardModel::Load(DefaultModelPath());
  const EvalResult r = Evaluate(dir.string(), model, Options{}, 1);
  EXPECT_EQ(r.images, 3);
  EXPECT_EQ(r.group_key, "family");
  ASSERT_EQ(r.groups.size(), 2u);
  EXPECT_EQ(r.groups.at("pane").images, 2);
  EXPECT_EQ(r.groups.at("none").images, 1);
  const auto nodes = [](const GroupResult& g) {
    return g.nodes.true_positives + g.nodes.false_positives + g.nodes.false_negatives +
           g.nodes.true_negatives;
  };
  EXPECT_EQ(nodes(r), nodes(r.groups.at("pane")) + nodes(r.groups.at("none")));
  EXPECT_EQ(r.highlighted.union_px,
            r.groups.at("pane").highlighted.union_px + r.groups.at("none").highlighted.union_px);
  // the glass-free image has no true positive and no glass node
  EXPECT_EQ(r.groups.at("none").nodes.true_positives + r.groups.at("none").nodes.false_negatives,
            0);
  EXPECT_EQ(r.node_pr.size(), 50u);
  // the regions the mask itself highlights cover its square well
  EXPECT_GT(r.grid_oracle.IoU(), 0.2);
  // no breakdown when asked for none or when the field is absent
  EvalOptions none;
  none.group_key = "";
  EXPECT_TRUE(Evaluate(dir.string(), model, Options{}, 1, none).groups.empty());
  none.group_key = "texture";
  EXPECT_TRUE(Evaluate(dir.string(), model, Options{}, 1, none).groups.empty());
  // a broken meta line is an error naming the file and line
  WriteFileAtomically(dir / "meta.jsonl", "{\"name\":\"000000\",\"family\":\"pane\"}\n{oops\n");
  try {
    Evaluate(dir.string(), model, Options{}, 1);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("meta.jsonl:2"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(EvaluationTest, ScoresTheHighlightMapAgainstTheMasksAtTheAnalysisSize) {
  const fs::path dir = EmptyDataset("glassbot_eval_highlights");
  // grey images with a small bright spot: on the glass of a 320 px and of a 1280 px image
  // (analysed at 640), beside the glass of a third, in a glass-free fourth; a fifth has glass
  // and no spot
  struct Item {
    std::string name;
    cv::Size size;
    bool glass, spot_on_glass, spot;
  };
  const Item items[] = {{"a", {320, 240}, true, true, true},
                        {"b", {1280, 960}, true, true, true},
                        {"c", {320, 240}, true, false, true},
                        {"d", {320, 240}, false, false, true},
                        {"e", {320, 240}, true, false, false}};
  for (const Item& item : items) {
    cv::Mat bgr(item.size, CV_8UC3, cv::Scalar(110, 115, 112));
    cv::Mat mask(item.size, CV_8UC1, cv::Scalar(0));
    const double s = item.size.width / 320.0;
    const cv::Rect glass(cv::Point(40 * s, 40 * s), cv::Size(100 * s, 100 * s));
    if (item.glass) mask(glass) = 255;
    const cv::Point spot =
        item.spot_on_glass ? cv::Point(90 * s, 90 * s) : cv::Point(240 * s, 180 * s);
    if (item.spot)
      cv::circle(bgr, spot, static_cast<int>(3 * s), cv::Scalar(252, 252, 252), cv::FILLED);
    cv::imwrite((dir / "images" / (item.name + ".png")).string(), bgr);
    cv::imwrite((dir / "masks" / (item.name + ".png")).string(), mask);
  }
  const RewardModel model = RewardModel::Load(DefaultModelPath());
  const HighlightMapFigures h = Evaluate(dir.string(), model, Options{}, 1).highlight_map;
  EXPECT_EQ(h.glass_images, 4);
  EXPECT_EQ(h.glass_images_found, 2);  // a and b; c's spot is beside its glass, e has none
  EXPECT_EQ(h.free_images, 1);
  EXPECT_EQ(h.free_images_firing, 1);
  EXPECT_DOUBLE_EQ(h.FoundShare(), 0.5);
  EXPECT_DOUBLE_EQ(h.FiringShare(), 1.0);
  // two of the four spots lie on glass, all of about one size at the analysis resolution
  EXPECT_GT(h.OnGlassShare(), 0.3);
  EXPECT_LT(h.OnGlassShare(), 0.7);
  fs::remove_all(dir);
}

TEST(EvaluationTest, ThePlotDrawsEachCurveInItsColourAndRefusesTinySizes) {
  PrCurve curve{"nodes", {{0.25, 1.0, 0.0}, {0.5, 0.5, 0.5}, {0.75, 0.0, 1.0}}, 0.5};
  const cv::Mat plot = DrawPrCurves({curve}, 400, 300);
  ASSERT_EQ(plot.size(), cv::Size(400, 300));
  // the marked point (recall 0.5, precision 0.5) sits in the middle of the axes' area
  // (left 60, right 20, top 20, bottom 50)
  const cv::Vec3b dot = plot.at<cv::Vec3b>(20 + 115, 60 + 160);
  EXPECT_EQ(dot, cv::Vec3b(200, 80, 0));
  EXPECT_THROW(DrawPrCurves({curve}, 100, 100), Error);
  EvalOptions bad;
  bad.pr_steps = 1;
  EXPECT_THROW(bad.Validate(), Error);
}

}  // namespace
}  // namespace glassbot::detector
