// `glassbot eval` extensions as a user sees them: fast and native side by side, the per-family
// breakdown from meta.jsonl, the precision-recall plot and the JSON; bad flags exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_runner.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(EvalCliTest, BothModesSideBySideWithFamiliesPlotAndJson) {
  const fs::path dir =
      fs::temp_directory_path() / ("glassbot_eval_cli_" + std::to_string(getpid()));
  fs::remove_all(dir);
  ASSERT_EQ(
      RunGlassbot("synth2d --out " + (dir / "set").string() + " --count 4 --seed 3").exit_code, 0);
  const std::string png = (dir / "pr.png").string(), json = (dir / "e.json").string();
  const CliResult r = RunGlassbot("eval " + (dir / "set").string() + " --mode both --pr-curve " +
                                  png + " --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("mode fast:"));
  EXPECT_THAT(r.output, HasSubstr("mode native:"));
  EXPECT_THAT(r.output, HasSubstr("pixel IoU of the highlighted regions"));
  EXPECT_THAT(r.output, HasSubstr("by family (native):"));
  const cv::Mat plot = cv::imread(png);
  EXPECT_EQ(plot.size(), cv::Size(640, 480));
  const nlohmann::json j = nlohmann::json::parse(ReadFile(json));
  EXPECT_EQ(j["images"], 4);
  for (const char* mode : {"fast", "native"}) {
    EXPECT_TRUE(j[mode]["nodes"].contains("f1")) << mode;
    EXPECT_GT(j[mode]["time_ms"]["mean"].get<double>(), 0.0) << mode;
    EXPECT_EQ(j[mode]["pr_curve"]["nodes"].size(), 50u) << mode;
    EXPECT_EQ(j[mode]["group_key"], "family") << mode;
    int grouped = 0;
    for (const auto& [name, g] : j[mode]["groups"].items()) grouped += g["images"].get<int>();
    EXPECT_EQ(grouped, 4) << mode;
  }
  // bad flags: one line, exit 2, no plot written
  fs::remove(png);
  const CliResult bad_mode = RunGlassbot("eval " + (dir / "set").string() + " --mode slow");
  EXPECT_EQ(bad_mode.exit_code, 2);
  EXPECT_THAT(bad_mode.output, HasSubstr("--mode: 'slow' is not one of fast, native, both"));
  const CliResult bad_plot =
      RunGlassbot("eval " + (dir / "set").string() + " --pr-curve " + (dir / "pr.txt").string());
  EXPECT_EQ(bad_plot.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "pr.txt"));
  fs::remove_all(dir);
}

// Any detector is scored alike: the ground truth scores 1 everywhere, with its probability map
// (and its feet); a detector without modes refuses --mode both.
TEST(EvalCliTest, TheGroundTruthDetectorScoresOneAndNoneScoresZero) {
  const fs::path dir =
      fs::temp_directory_path() / ("glassbot_eval_cli_truth_" + std::to_string(getpid()));
  fs::remove_all(dir);
  ASSERT_EQ(
      RunGlassbot("synth2d --out " + (dir / "set").string() + " --count 4 --seed 3").exit_code, 0);
  const std::string json = (dir / "t.json").string();
  const CliResult truth =
      RunGlassbot("eval " + (dir / "set").string() + " --detector truth --json " + json);
  ASSERT_EQ(truth.exit_code, 0) << truth.output;
  EXPECT_THAT(truth.output, HasSubstr("detector truth"));
  EXPECT_THAT(truth.output, HasSubstr("pixel IoU of the probability map (>= 0.5) 1.000"));
  EXPECT_THAT(truth.output, Not(HasSubstr("highlight map (cue 1)")));
  const nlohmann::json j = nlohmann::json::parse(ReadFile(json));
  EXPECT_EQ(j["detector"], "truth");
  EXPECT_EQ(j["regions"]["f1"], 1.0);
  EXPECT_EQ(j["regions"]["mcc"], 1.0);
  EXPECT_EQ(j["nodes"]["f1"], 1.0);
  EXPECT_EQ(j["probability_pixel_iou"], 1.0);
  // the feet the planner would read: every column's, and none of them wrong
  EXPECT_GT(j["feet"]["columns"], 0);
  EXPECT_EQ(j["feet"]["false_share"], 0.0);
  EXPECT_EQ(j["feet"]["lost_share"], 0.0);
  EXPECT_FALSE(j.contains("mode"));

  const CliResult none =
      RunGlassbot("eval " + (dir / "set").string() + " --detector none --json " + json);
  ASSERT_EQ(none.exit_code, 0) << none.output;
  const nlohmann::json n = nlohmann::json::parse(ReadFile(json));
  EXPECT_EQ(n["regions"]["tp"], 0);
  EXPECT_EQ(n["regions"]["fp"], 0);
  EXPECT_TRUE(n["probability_pixel_iou"].is_null());
  EXPECT_EQ(n["feet"]["false_share"], 0.0);  // sees nothing: every foot lost, none false
  EXPECT_GT(n["feet"]["lost_share"], 0.0);
  // and where: at the objects' ends as inside them, none in the open
  EXPECT_EQ(n["feet"]["end_lost_share"], 1.0);
  EXPECT_EQ(n["feet"]["inside_lost_share"], 1.0);
  EXPECT_EQ(n["feet"]["open_share"], 0.0);
  EXPECT_THAT(none.output, HasSubstr("lost in 100.0 % of the glass columns at an object's ends"));

  const CliResult both =
      RunGlassbot("eval " + (dir / "set").string() + " --detector truth --mode both");
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_THAT(both.output, HasSubstr("--detector truth has no modes"));
  const CliResult unknown = RunGlassbot("eval " + (dir / "set").string() + " --detector crbaa");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.output, HasSubstr("'crbaa' is not one of crba, net, onnx:FILE, truth, none"));
  const CliResult model =
      RunGlassbot("eval " + (dir / "set").string() + " --detector none --model x.json");
  EXPECT_EQ(model.exit_code, 2);
  EXPECT_THAT(model.output, HasSubstr("--model: is the reward model of crba"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace glassbot::testing
