// Scene files rendered end to end: every shipped scene renders without GL errors into a frame
// that shows something, and golden images (tests/data/golden/) still match within a tolerance.
// GLASSBOT_UPDATE_GOLDEN=1 rewrites the golden images (look at them before committing).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "glassbot/render/ground_truth.hpp"
#include "glassbot/render/renderer.hpp"
#include "glassbot/scenes/loader.hpp"

namespace glassbot::render {
namespace {

const Frame& RenderStart(Renderer& renderer, const scenes::Scene& scene, int width, int height) {
  const CameraModel camera = CameraModel::FromFov(width, height, scene.robot.camera.hfov_deg);
  return renderer.Render(camera, scenes::Scene::RobotPose(scene.robot.start) *
                                     scene.robot.camera.X_RC());
}

TEST(ScenesRenderTest, EveryShippedSceneRendersSomethingWithoutGlErrors) {
  const char* kShipped[] = {"corridor_pane", "two_panes_gap", "glass_door",
                            "bottles",       "water_spill",   "opaque_control"};
  int found = 0;
  for (const char* name : kShipped) {
    const std::string path = std::string("scenes/") + name + ".yaml";
    if (!std::filesystem::exists(path)) continue;
    ++found;
    const scenes::Scene scene = scenes::LoadScene(path);
    Renderer renderer(scene);
    const Frame* frame = nullptr;
    ASSERT_NO_THROW(frame = &RenderStart(renderer, scene, 160, 120)) << name;
    cv::Scalar mean, stddev;
    cv::meanStdDev(frame->bgr, mean, stddev);
    EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 10.0) << name << ": a flat image";
    EXPECT_GT(cv::countNonZero(frame->depth), frame->depth.total() / 2) << name;
    const bool has_glass = std::any_of(scene.objects.begin(), scene.objects.end(),
                                       [&](const auto& o) { return scene.IsTransparent(o); });
    if (std::string(name) == "opaque_control") {
      EXPECT_EQ(cv::countNonZero(TransparentMask(frame->labels)), 0) << name;
    } else if (has_glass) {
      EXPECT_GT(cv::countNonZero(TransparentMask(frame->labels)), 0)
          << name << ": its glass is not in view from the start";
    }
  }
  EXPECT_EQ(found, 6) << "a shipped scene is missing from scenes/";
}

// Renders `scene_path` from the robot's start at 160x120 and compares with the golden PNG.
void ExpectMatchesGolden(const std::string& scene_path, const std::string& golden_name) {
  const scenes::Scene scene = scenes::LoadScene(scene_path);
  Renderer renderer(scene);
  const cv::Mat image = RenderStart(renderer, scene, 160, 120).bgr;
  const std::string golden_path = "tests/data/golden/" + golden_name + ".png";
  if (std::getenv("GLASSBOT_UPDATE_GOLDEN") != nullptr) {
    std::filesystem::create_directories("tests/data/golden");
    ASSERT_TRUE(cv::imwrite(golden_path, image));
  }
  const cv::Mat golden = cv::imread(golden_path, cv::IMREAD_COLOR);
  ASSERT_FALSE(golden.empty()) << golden_path << " is missing (GLASSBOT_UPDATE_GOLDEN=1 makes it)";
  ASSERT_EQ(golden.size(), image.size());
  // tolerant of rasteriser and libm differences between machines, not of a changed look
  cv::Mat diff, gray;
  cv::absdiff(image, golden, diff);
  cv::cvtColor(diff, gray, cv::COLOR_BGR2GRAY);
  EXPECT_LT(cv::mean(gray)[0], 2.0) << golden_name;
  EXPECT_LT(cv::countNonZero(gray > 24), static_cast<int>(gray.total() / 100)) << golden_name;
}

TEST(ScenesRenderTest, TwoPanesGapMatchesItsGoldenImage) {
  ExpectMatchesGolden("scenes/two_panes_gap.yaml", "two_panes_gap");
}

TEST(ScenesRenderTest, GlassDoorMatchesItsGoldenImage) {
  ExpectMatchesGolden("scenes/glass_door.yaml", "glass_door");
}

TEST(ScenesRenderTest, PaneRoomMatchesItsGoldenImage) {
  ExpectMatchesGolden("tests/data/render/pane_room.yaml", "pane_room");
}

}  // namespace
}  // namespace glassbot::render
