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

}  // namespace
}  // namespace glassbot::testing
