#include "glassbot/detector/training.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "glassbot/detector/baselines.hpp"
#include "glassbot/detector/dataset.hpp"
#include "glassbot/detector/evaluation.hpp"
#include "glassbot/error.hpp"
#include "glassbot/scenes/synth2d.hpp"
#include "synthetic_images.hpp"

namespace glassbot::detector {
namespace {

namespace fs = std::filesystem;

// The margins by which the trained detector beats the saturation baseline on unseen images.
constexpr double kNodeMargin = 0.04;
constexpr double kRegionMargin = 0.05;

// A small data set on disk: glass and opaque patches at seeded places over the four families.
fs::path WriteDataset(const std::string& name, int count, std::uint64_t seed) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "images");
  fs::create_directories(dir / "masks");
  for (int i = 0; i < count; ++i) {
    const cv::Rect glass(40 + 20 * (i % 5), 60 + 10 * (i % 3), 110, 100);
    const cv::Rect opaque(200, 30 + 10 * (i % 4), 70, 60);
    const auto scene = testing::MakeScene(320, 240, static_cast<testing::Background>(i % 4), seed + i,
                                          &glass, &opaque);
    const std::string stem = "img" + std::to_string(i);
    cv::imwrite((dir / "images" / (stem + ".png")).string(), scene.bgr);
    cv::imwrite((dir / "masks" / (stem + ".png")).string(), scene.mask);
  }
  return dir;
}

TEST(TrainingTest, LearnsTablesAndAnEnsembleThatFindsGlass) {
  const fs::path train = WriteDataset("glassbot_train_test", 12, 1);
  TrainOptions options;
  options.max_validation_images = 4;
  TrainReport report;
  const RewardModel model = Train({train.string()}, options, 7, &report);
  EXPECT_EQ(report.train_images + report.validation_images, 12);
  EXPECT_GT(report.train_connections, 10000);
  for (double v : model.cr.values) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
  // the strong classifier is at least as good as chance on its own validation data
  EXPECT_GT(report.validation_node_f1, 0.3);
  // reloads, and is deterministic for a seed
  EXPECT_NO_THROW(RewardModel::Parse(model.ToJson(), "trained"));
  EXPECT_EQ(Train({train.string()}, options, 7).ToJson(), model.ToJson());

  const fs::path test = WriteDataset("glassbot_eval_test", 4, 1000);
  const EvalResult result = Evaluate(test.string(), model, Options{}, 1);
  EXPECT_EQ(result.images, 4);
  EXPECT_EQ(result.regions.true_positives + result.regions.false_positives + result.regions.false_negatives +
                result.regions.true_negatives,
            48);
  EXPECT_GT(result.regions.Recall(), 0.5);

  // the boosted strong classifier from the same data: stumps, a threshold, and it finds glass
  options.ensemble = Ensemble::Kind::kBoosted;
  options.boosting_rounds = 20;
  const RewardModel boosted = Train({train.string()}, options, 7);
  EXPECT_EQ(boosted.ensemble.kind, Ensemble::Kind::kBoosted);
  EXPECT_FALSE(boosted.ensemble.stumps.empty());
  EXPECT_GT(Evaluate(test.string(), boosted, Options{}, 1).regions.Recall(), 0.5);
  fs::remove_all(train);
  fs::remove_all(test);
}

TEST(DatasetTest, BadDataSetsNameThePath) {
  const fs::path dir = fs::temp_directory_path() / "glassbot_bad_dataset";
  fs::remove_all(dir);
  try {
    ListDataset(dir.string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no images/"), std::string::npos);
  }
  fs::create_directories(dir / "images");
  EXPECT_THROW(ListDataset(dir.string()), Error);  // empty
  cv::imwrite((dir / "images" / "a.png").string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(1, 2, 3)));
  try {
    ListDataset(dir.string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("a.png: mask missing"), std::string::npos) << e.what();
  }
  fs::create_directories(dir / "masks");
  cv::imwrite((dir / "masks" / "a.png").string(), cv::Mat(4, 4, CV_8U, cv::Scalar(0)));
  const auto items = ListDataset(dir.string());
  cv::Mat bgr, mask;
  EXPECT_THROW(ReadItem(items[0], bgr, mask), Error);  // sizes differ
  fs::remove_all(dir);
}

TEST(ScoresTest, PrecisionRecallF1) {
  Scores s;
  for (int i = 0; i < 3; ++i) s.Add(true, true);
  s.Add(true, false);
  s.Add(false, true);
  s.Add(false, false);
  EXPECT_DOUBLE_EQ(s.Precision(), 0.75);
  EXPECT_DOUBLE_EQ(s.Recall(), 0.75);
  EXPECT_DOUBLE_EQ(s.F1(), 0.75);
  EXPECT_DOUBLE_EQ(Scores{}.F1(), 0.0);
}

// Trained on a small generated set and scored on a disjoint one (other seeds and texture
// families), the detector must beat both trivial baselines: "no glass anywhere" (F1 0) and the
// per-pixel saturation threshold fitted on the same training set, by the margins below.
TEST(TrainingTest, BeatsTheTrivialBaselinesOnADisjointSet) {
  const fs::path train = fs::temp_directory_path() / "glassbot_baseline_train";
  const fs::path test = fs::temp_directory_path() / "glassbot_baseline_test";
  scenes::Synth2dOptions families;
  families.families = {scenes::TextureKind::kTiles, scenes::TextureKind::kWood, scenes::TextureKind::kCarpet,
                       scenes::TextureKind::kBrick};
  fs::remove_all(train);
  fs::remove_all(test);
  scenes::WriteSynth2dDataset(train.string(), 24, 1, families);
  families.families = {scenes::TextureKind::kStripes, scenes::TextureKind::kPoster};
  scenes::WriteSynth2dDataset(test.string(), 16, 2, families);

  TrainOptions options;
  const RewardModel model = Train({train.string()}, options, 1);
  const EvalResult detector = Evaluate(test.string(), model, Options{}, 1);
  const SaturationBaseline fitted = FitSaturationBaseline({train.string()}, Options{});
  const EvalResult saturation = EvaluateSaturationBaseline(test.string(), fitted, Options{});
  const EvalResult nothing = EvaluateAllBackground(test.string(), Options{});
  std::cout << "node F1: detector " << detector.nodes.F1() << ", saturation < " << fitted.threshold
            << " " << saturation.nodes.F1() << "; region F1: detector " << detector.regions.F1()
            << ", saturation " << saturation.regions.F1() << "\n";
  EXPECT_EQ(nothing.nodes.F1(), 0.0);
  EXPECT_GT(nothing.nodes.false_negatives, 0);  // the test set does hold glass
  EXPECT_GE(detector.nodes.F1(), saturation.nodes.F1() + kNodeMargin);
  EXPECT_GE(detector.regions.F1(), saturation.regions.F1() + kRegionMargin);
}

}  // namespace
}  // namespace glassbot::detector
