// `glassbot render` as a user runs it: the files it writes, their formats, and bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../scenes/temp_dir.hpp"
#include "cli_runner.hpp"

namespace glassbot {
namespace {

using testing::RunGlassbot;

TEST(RenderCliTest, WritesTheImageTheGroundTruthAndTheMeta) {
  const scenes::testing::TempDir temp;
  const auto dir = temp.path() / "out";
  const auto r = RunGlassbot("render tests/data/render/pane_room.yaml --pose 0,0,0 --size 200x150 --out " +
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat rgb = cv::imread((dir / "rgb.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat mask = cv::imread((dir / "mask.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat labels = cv::imread((dir / "labels.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat depth = cv::imread((dir / "depth.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat behind = cv::imread((dir / "depth_opaque.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(rgb.type(), CV_8UC3);
  EXPECT_EQ(rgb.size(), cv::Size(200, 150));
  ASSERT_EQ(mask.type(), CV_8UC1);
  EXPECT_EQ(labels.type(), CV_8UC3);
  ASSERT_EQ(depth.type(), CV_16UC1);
  ASSERT_EQ(behind.type(), CV_16UC1);
  // the pane ahead (its lower part is in view; the camera looks down 15 degrees): 255 in the
  // mask, under 2 m to the glass, the far wall (5.9 m) behind it
  const int glass = cv::countNonZero(mask == 255);
  EXPECT_GT(glass, 2000);
  EXPECT_EQ(glass + cv::countNonZero(mask == 0), mask.rows * mask.cols);
  const cv::Point centre(100, 33);
  ASSERT_EQ(mask.at<std::uint8_t>(centre), 255);
  EXPECT_LT(depth.at<std::uint16_t>(centre), 2000);
  EXPECT_GT(behind.at<std::uint16_t>(centre), 5000);

  std::ifstream in(dir / "meta.json");
  const nlohmann::json meta = nlohmann::json::parse(in);
  EXPECT_EQ(meta["size"][0], 200);
  EXPECT_GT(meta["intrinsics"]["fx"].get<double>(), 0.0);
  EXPECT_NE(meta["depth"].get<std::string>().find("optical axis"), std::string::npos);
  EXPECT_GT(meta["timing_ms"]["total"].get<double>(), 0.0);
}

TEST(RenderCliTest, BadInputExitsWithTwoAndOneClearLineAndWritesNothing) {
  const scenes::testing::TempDir temp;
  const auto dir = temp.path() / "out";
  for (const std::string& args :
       {std::string("render no/such/scene.yaml"),
        std::string("render tests/data/render/pane_room.yaml --pose 1,2"),
        std::string("render tests/data/render/pane_room.yaml --size 0x10"),
        std::string("render tests/data/render/pane_room.yaml --size big"),
        std::string("render tests/data/render/pane_room.yaml --sensor dslr")}) {
    const auto r = RunGlassbot(args + " --out " + dir.string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir)) << args;
  }
  const auto pose = RunGlassbot("render tests/data/render/pane_room.yaml --pose 1,2 --out " +
                                dir.string());
  EXPECT_NE(pose.output.find("--pose"), std::string::npos) << pose.output;
}

}  // namespace
}  // namespace glassbot
