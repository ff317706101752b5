// `glassbot detect`, `train` and `eval` as a user meets them: outputs, exit codes, messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../detector/synthetic_images.hpp"
#include "cli_runner.hpp"

namespace glassbot {
namespace {

namespace fs = std::filesystem;
using testing::RunGlassbot;

class DetectCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("glassbot_detect_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const cv::Rect glass(100, 80, 120, 100);
    image_ = (dir_ / "scene.png").string();
    cv::imwrite(image_, detector::testing::MakeScene(320, 240, detector::testing::Background::kTiles, 4,
                                                     &glass, nullptr).bgr);
    out_ = (dir_ / "out").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  bool OutEmpty() const { return !fs::exists(out_) || fs::is_empty(out_); }

  fs::path dir_;
  std::string image_, out_;
};

TEST_F(DetectCliTest, WritesJsonAndOverlayPerImage) {
  const auto r = RunGlassbot("detect " + image_ + " --out " + out_ + " --seed 3 --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(fs::path(out_) / "scene.json");
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["image"], image_);
  EXPECT_EQ(json["width"], 320);
  EXPECT_EQ(json["height"], 240);
  EXPECT_EQ(json["mode"], "fast");
  EXPECT_EQ(json["detector"], "crba");
  EXPECT_TRUE(json["model"]["model"].get<std::string>().ends_with("detector/models/default.json"));
  EXPECT_EQ(json["model"]["hash"].get<std::string>().size(), 16u);
  EXPECT_EQ(json["seed"], 3);
  for (const char* key : {"features", "clustering", "rewards", "total"}) EXPECT_TRUE(json["timing_ms"].contains(key));
  ASSERT_EQ(json["regions"].size(), 12u);
  for (const auto& region : json["regions"]) {
    for (const char* key : {"row", "col", "x", "y", "w", "h", "ratio", "highlighted"}) {
      EXPECT_TRUE(region.contains(key)) << key;
    }
  }
  const cv::Mat overlay = cv::imread((fs::path(out_) / "scene_overlay.png").string());
  EXPECT_EQ(overlay.size(), cv::Size(320, 240));

  // the same seed repeats the regions exactly, in either mode
  const auto again = RunGlassbot("detect " + image_ + " --out " + out_ + "2 --seed 3");
  ASSERT_EQ(again.exit_code, 0);
  std::ifstream in2(fs::path(out_ + "2") / "scene.json");
  EXPECT_EQ(nlohmann::json::parse(in2)["regions"], json["regions"]);
  EXPECT_EQ(RunGlassbot("detect " + image_ + " --out " + out_ + " --mode native").exit_code, 0);
}

TEST_F(DetectCliTest, BadInputExitsTwoWithOneLineAndNoOutput) {
  const std::string text = (dir_ / "notes.png").string();
  std::ofstream(text) << "not an image";
  const std::string bad_model = (dir_ / "model.json").string();
  std::ofstream(bad_model) << "{\"format\": \"glassbot-reward-model\", \"version\": 99}";
  const std::pair<std::string, std::string> cases[] = {
      {"detect " + (dir_ / "missing.png").string(), "missing.png: no such image file"},
      {"detect " + text, "notes.png: not an image glassbot reads (PNG, JPEG, BMP or PNM)"},
      {"detect " + image_ + " --mode quick", "'quick' is not one of fast, native"},
      {"detect " + image_ + " --threads 0", "--threads: 0"},
      {"detect " + image_ + " --seed minus", "--seed"},
      {"detect " + image_ + " --option sigma_d", "'sigma_d' is not NAME=VALUE"},
      {"detect " + image_ + " --option sigma_d=-1", "sigma_d = -1 violates > 0"},
      {"detect " + image_ + " --model " + bad_model, "'version' value 99"},
      {"detect " + image_ + " --model /nonexistent.json", "/nonexistent.json"},
      {"detect " + image_ + " " + text, "notes.png"},  // one bad image of two: nothing written
      {"detect", "images is required"},
      {"detect " + image_ + " --detector yolo", "detector: 'yolo' is not one of crba, net, onnx:FILE, truth, none"},
      {"detect " + image_ + " --detector oracle", "'oracle' is now called truth"},
      {"detect " + image_ + " --detector truth", "--detector truth: reads the ground-truth mask"},
      {"detect " + image_ + " --detector none --model " + bad_model,
       "--model: is the reward model of crba"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = RunGlassbot(args + " --out " + out_);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    EXPECT_TRUE(OutEmpty()) << args;
  }
}

TEST_F(DetectCliTest, HelpDescribesEveryFlagWithItsDefault) {
  const auto r = RunGlassbot("detect --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* flag : {"--detector", "crba, net, onnx:FILE, truth, none", "--model", "--mode", "--seed",
                           "--out", "--threads", "out/detect", "default.json"}) {
    EXPECT_NE(r.output.find(flag), std::string::npos) << flag << "\n" << r.output;
  }
}

TEST_F(DetectCliTest, EvalAndTrainRejectAMissingDataSet) {
  const auto eval = RunGlassbot("eval " + (dir_ / "nothing").string());
  EXPECT_EQ(eval.exit_code, 2) << eval.output;
  EXPECT_NE(eval.output.find("no images/ directory"), std::string::npos) << eval.output;
  const auto train = RunGlassbot("train " + (dir_ / "nothing").string() + " --out " + (dir_ / "m.json").string());
  EXPECT_EQ(train.exit_code, 2) << train.output;
  EXPECT_FALSE(fs::exists(dir_ / "m.json"));
  // a flag of the other strong classifier is refused, not ignored
  const auto signed_boosted = RunGlassbot("train " + (dir_ / "nothing").string() + " --out " +
                                          (dir_ / "m.json").string() + " --ensemble boosted --signed-weights");
  EXPECT_EQ(signed_boosted.exit_code, 2) << signed_boosted.output;
  EXPECT_NE(signed_boosted.output.find("--signed-weights applies to --ensemble logistic only"), std::string::npos)
      << signed_boosted.output;
}

}  // namespace
}  // namespace glassbot
