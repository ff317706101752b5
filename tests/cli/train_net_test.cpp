// scripts/train-net end to end, as CI can afford it: a handful of tiny renders, two epochs of a
// narrow network, the ONNX export loaded by `glassbot detect --detector onnx:FILE`, which prints
// and records the provenance the script wrote into the model; the epoch kept by the fewest false
// feet, every epoch exported beside it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_runner.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kTrainNet = "/usr/bin/python3 " + std::string(GLASSBOT_SOURCE_DIR) + "/scripts/train-net";

TEST(TrainNetTest, TwoEpochsOnTinyRendersExportAModelGlassbotRunsWithItsProvenance) {
  const fs::path dir = fs::temp_directory_path() / ("glassbot_train_net_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string spec = std::string(GLASSBOT_SOURCE_DIR) + "/scenes/datagen/train.yaml";
  for (const auto& [name, count, seed] : {std::tuple{"train", 6, 5}, std::tuple{"val", 2, 6}}) {
    const CliResult r = RunGlassbot("datagen " + spec + " --out " + (dir / name).string() +
                                    " --count " + std::to_string(count) + " --seed " +
                                    std::to_string(seed));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const std::string model = (dir / "tiny.onnx").string();
  const std::string train = kTrainNet + " --train-dir " + (dir / "train").string() + " --val-dir " +
                            (dir / "val").string() + " --epochs 2 --batch 3 --input 64x48 " +
                            "--width 4 --threads 1 --seed 3 --foot-weight 2 --no-eval " +
                            "--keep-by false-feet --loop-val-dir " + (dir / "val").string() +
                            " --checkpoints " + (dir / "epochs").string() +
                            " --out ";
  const CliResult trained = RunShell(train + model);
  ASSERT_EQ(trained.exit_code, 0) << trained.output;
  EXPECT_THAT(trained.output, HasSubstr("epoch   1  loss"));
  EXPECT_THAT(trained.output, HasSubstr("feet false"));
  EXPECT_THAT(trained.output, HasSubstr("calibrated false"));
  EXPECT_THAT(trained.output, HasSubstr("loop frames calibrated false"));
  EXPECT_TRUE(fs::exists(dir / "epochs" / "epoch_01.onnx"));
  EXPECT_TRUE(fs::exists(dir / "epochs" / "epoch_02.onnx"));
  EXPECT_THAT(trained.output, HasSubstr("wrote " + model));
  EXPECT_TRUE(fs::exists(dir / "tiny_reference_frame.png"));
  EXPECT_TRUE(fs::exists(dir / "tiny_reference_probability.png"));

  const std::string image = (dir / "val" / "images").string() + "/000000.png";
  const CliResult detected = RunGlassbot("detect " + image + " --detector onnx:" + model +
                                         " --out " + (dir / "detect").string());
  ASSERT_EQ(detected.exit_code, 0) << detected.output;
  EXPECT_THAT(detected.output, HasSubstr("input_size: 64x48"));
  const nlohmann::json json = nlohmann::json::parse(ReadFile(dir / "detect" / "000000.json"));
  EXPECT_EQ(json["detector"], "onnx:" + model);
  EXPECT_EQ(json["regions"].size(), 12u);
  EXPECT_EQ(json["model"]["seed"], "3");
  EXPECT_EQ(json["model"]["output"], "logits");
  EXPECT_THAT(json["model"]["command"].get<std::string>(), HasSubstr("scripts/train-net --train-dir"));
  EXPECT_THAT(json["model"]["data_spec"].get<std::string>(), HasSubstr((dir / "train").string()));
  EXPECT_THAT(json["model"]["training"].get<std::string>(), HasSubstr("kept (by false-feet)"));
  EXPECT_THAT(json["model"]["loop_validation"].get<std::string>(),
              HasSubstr((dir / "val").string() + ": columns with a false foot"));

  // an epoch's checkpoint is a model of its own, in the same slot
  const CliResult epoch = RunGlassbot("detect " + image + " --detector onnx:" +
                                      (dir / "epochs" / "epoch_01.onnx").string() + " --out " +
                                      (dir / "detect_epoch").string());
  ASSERT_EQ(epoch.exit_code, 0) << epoch.output;
  EXPECT_THAT(epoch.output, HasSubstr("epoch 1 of 2"));

  // the patchify stem trains, exports and runs in the same slot, and says so in its provenance
  const std::string patch = (dir / "patch.onnx").string();
  const CliResult patched = RunShell(kTrainNet + " --train-dir " + (dir / "train").string() +
                                     " --val-dir " + (dir / "val").string() +
                                     " --epochs 1 --batch 3 --input 64x48 --width 4 --threads 1" +
                                     " --no-eval --stem patch --out " + patch);
  ASSERT_EQ(patched.exit_code, 0) << patched.output;
  const CliResult patch_detected = RunGlassbot("detect " + image + " --detector onnx:" + patch +
                                               " --out " + (dir / "detect_patch").string());
  ASSERT_EQ(patch_detected.exit_code, 0) << patch_detected.output;
  EXPECT_THAT(patch_detected.output, HasSubstr("reduce 1 stem patch"));
  EXPECT_THAT(patch_detected.output, HasSubstr("16x12 out"));  // 1/4 of the input, as conv's

  // the fine head's logits at half the input's size, the feet's band in the loss, the feet's
  // equal error as the operating point
  const std::string fine = (dir / "fine.onnx").string();
  const CliResult fined = RunShell(
      kTrainNet + " --train-dir " + (dir / "train").string() + " --val-dir " +
      (dir / "val").string() + " --epochs 1 --batch 3 --input 64x48 --width 4 --threads 1" +
      " --no-eval --fine-head --foot-band-weight 3 --calibrate feet --out " + fine);
  ASSERT_EQ(fined.exit_code, 0) << fined.output;
  EXPECT_THAT(fined.output, Not(HasSubstr("loss nan")));
  const CliResult fine_detected = RunGlassbot("detect " + image + " --detector onnx:" + fine +
                                              " --out " + (dir / "detect_fine").string());
  ASSERT_EQ(fine_detected.exit_code, 0) << fine_detected.output;
  EXPECT_THAT(fine_detected.output, HasSubstr("stem conv fine head"));
  EXPECT_THAT(fine_detected.output, HasSubstr("32x24 out"));
  EXPECT_THAT(fine_detected.output, HasSubstr("calibrated by feet (0.5 was "));

  // the feet's equal error needs glass in the validation split: said before any training
  fs::create_directories(dir / "free" / "images");
  fs::create_directories(dir / "free" / "masks");
  fs::copy_file(dir / "val" / "images" / "000000.png", dir / "free" / "images" / "000000.png");
  const cv::Mat frame = cv::imread((dir / "free" / "images" / "000000.png").string());
  cv::imwrite((dir / "free" / "masks" / "000000.png").string(),
              cv::Mat(frame.size(), CV_8UC1, cv::Scalar(0)));
  const CliResult free = RunShell(
      kTrainNet + " --train-dir " + (dir / "train").string() + " --val-dir " +
      (dir / "free").string() + " --epochs 1 --batch 3 --input 64x48 --width 4 --threads 1" +
      " --no-eval --calibrate feet --out " + (dir / "bad.onnx").string());
  EXPECT_EQ(free.exit_code, 2) << free.output;
  EXPECT_THAT(free.output,
              HasSubstr("the validation split " + (dir / "free").string() + " holds no glass"));
  EXPECT_THAT(free.output, Not(HasSubstr("epoch   1")));

  // bad flags: argparse's one line and exit 2, nothing written
  for (const std::string& args :
       {std::string(" --input 64"), std::string(" --input 60x45"), std::string(" --epochs 0"),
        std::string(" --batch 9"), std::string(" --foot-weight 0"), std::string(" --keep-by iou"),
        std::string(" --stem fast"), std::string(" --foot-band-weight 0"),
        std::string(" --calibrate auc"), std::string(" --fine-head --stem patch"),
        std::string(" --fine-head --reduce 0")}) {
    const CliResult bad = RunShell(train + (dir / "bad.onnx").string() + args);
    EXPECT_EQ(bad.exit_code, 2) << args << "\n" << bad.output;
    EXPECT_FALSE(fs::exists(dir / "bad.onnx")) << args;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace glassbot::testing
