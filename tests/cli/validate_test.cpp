// scripts/validate: the shipped sweeps' validation placements (another sampling seed), run with
// the detectors and controllers asked for and tallied; and the loop frames scripts/train-net's
// --loop-val-dir reads, made from them, the same each time.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <vector>

#include "cli_runner.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kValidate = "/usr/bin/python3 " + std::string(GLASSBOT_SOURCE_DIR) +
                              "/scripts/validate --glassbot " + GLASSBOT_CLI;

fs::path ScratchDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(ValidateTest, RunsTheValidationPlacementsAndTalliesTheirOutcomes) {
  const fs::path dir = ScratchDir("glassbot_validate");
  const CliResult r = RunShell(kValidate + " --sweep two_panes_gap --samples 2 --detector truth " +
                               "--controller planner --planner-option unknown_cost=3 --out " +
                               dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("| two_panes_gap | truth | planner | 2 |"));

  // the shipped file's placements drawn with the validation seed (9; the shipped sweep's is 2),
  // the option in every episode
  const std::string copy = ReadFile(dir / "two_panes_gap.yaml");
  EXPECT_THAT(copy, HasSubstr("samples: 2"));
  EXPECT_THAT(copy, HasSubstr("seed: 9"));
  EXPECT_THAT(copy, HasSubstr("unknown_cost: 3"));
  std::istringstream lines(ReadFile(dir / "two_panes_gap" / "episodes.jsonl"));
  int episodes = 0;
  for (std::string line; std::getline(lines, line); ++episodes) {
    const nlohmann::json e = nlohmann::json::parse(line);
    EXPECT_EQ(e["detector"], "truth");
    EXPECT_EQ(e["controller"], "planner");
    EXPECT_EQ(e["seed"].get<long>() / 1000000, 9);
  }
  EXPECT_EQ(episodes, 2);
  fs::remove_all(dir);
}

TEST(ValidateTest, LoopFramesAreEveryNthFrameWithItsMaskAndRepeat) {
  const fs::path dir = ScratchDir("glassbot_validate_loop");
  const std::string make = kValidate + " --sweep corridor_pane --samples 1 --max-time 1 --every 5 " +
                           "--loop-frames ";
  const CliResult r = RunShell(make + (dir / "a").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("loop frames of 1 validation episodes"));
  const std::vector<std::string> images = Names(dir / "a" / "images");
  // 1 s at 10 Hz: frames 0 and 5 kept
  EXPECT_EQ(images, (std::vector<std::string>{"corridor_pane_0_000000.png",
                                              "corridor_pane_0_000005.png"}));
  EXPECT_EQ(Names(dir / "a" / "masks"), images);
  // the pane stands 1-3 m ahead: the first frame's mask holds glass
  const cv::Mat mask = cv::imread((dir / "a" / "masks" / images[0]).string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(mask.empty());
  EXPECT_GT(cv::countNonZero(mask), 0);

  ASSERT_EQ(RunShell(make + (dir / "b").string()).exit_code, 0);
  for (const std::string& name : images)
    for (const char* kind : {"images", "masks"})
      EXPECT_EQ(ReadFile(dir / "a" / kind / name), ReadFile(dir / "b" / kind / name)) << name;
  fs::remove_all(dir);
}

TEST(ValidateTest, BadFlagsAndBadOptionsExitTwoNamingThem) {
  const fs::path dir = ScratchDir("glassbot_validate_bad");
  for (const auto& [args, says] :
       {std::pair<std::string, std::string>{" --samples 0", "--samples: must be > 0"},
        {" --planner-option unknown_cost", "'unknown_cost' is not NAME=VALUE"},
        {" --sweep corridor", "--sweep: invalid choice: 'corridor'"},
        {" --samples 1 --sweep two_panes_gap --detector truth --controller planner "
         "--planner-option nois=1",
         "episode.planner.nois: unknown key 'nois'"}}) {
    const CliResult r = RunShell(kValidate + args + " --out " + dir.string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(says)) << args;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace glassbot::testing
