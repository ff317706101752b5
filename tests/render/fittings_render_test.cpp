// What holds the glass stays out of the glass mask: a frame around a pane leaves the mask seen
// head-on exactly as it was, and bars across the glass take away exactly the pixels they cover.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <string>

#include "glassbot/render/ground_truth.hpp"
#include "glassbot/render/renderer.hpp"
#include "glassbot/scenes/loader.hpp"
#include "test_scenes.hpp"

namespace glassbot::render {
namespace {

using testing::CameraLookingAlongX;

// A pane 1.2 x 1.5 m, 10 cm above the floor, 2 m ahead of a striped wall at x = 4, with
// `fittings` (keys of the pane, four spaces in).
scenes::Scene PaneScene(const std::string& fittings) {
  std::string text = R"(materials:
  - {name: floor, color: [0.55, 0.5, 0.45]}
  - {name: wall, texture: {kind: stripes, scale: 0.4, color_a: [0.8, 0.2, 0.1], color_b: [0.1, 0.3, 0.8]}}
  - {name: metal, color: [0.6, 0.6, 0.62], specular: 0.6, shininess: 60}
  - {name: glass, type: glass, opacity: 0.15}
floor: {material: floor, size: [10, 10], center: [2, 0]}
walls:
  - {from: [4, -5], to: [4, 5], material: wall, height: 3}
objects:
  - name: pane
    shape: pane
    width: 1.2
    height: 1.5
    thickness: 0.012
    pose: {xyz: [2, 0, 0.85]}
    material: glass
)";
  text += fittings;
  text += R"(lights:
  - {type: directional, direction: [0.3, 0.4, -1.0], intensity: 0.7}
  - {type: point, position: [1.0, 0.5, 2.5], intensity: 0.6}
)";
  return scenes::ParseScene(text, "pane.yaml");
}

// cameras whose position lies within the pane's outline, in front of it: one straight on, one
// off its axis, raised and turned a little
std::vector<Eigen::Isometry3d> HeadOnCameras() {
  Eigen::Isometry3d straight = CameraLookingAlongX(0.8);
  Eigen::Isometry3d off = CameraLookingAlongX(1.2);
  off.translation().y() = 0.35;
  off.linear() = Eigen::AngleAxisd(-0.12, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                 off.linear();
  return {straight, off};
}

struct Views {
  cv::Mat mask;      // the glass
  cv::Mat fittings;  // pixels showing a part of the pane's fittings
};

Views Render(const scenes::Scene& scene, const Eigen::Isometry3d& X_WC) {
  Renderer renderer(scene);
  const Frame& frame = renderer.Render(CameraModel::FromFov(320, 240, 60.0), X_WC);
  Views views;
  views.mask = TransparentMask(frame.labels);
  views.fittings = cv::Mat::zeros(frame.instance.size(), CV_8UC1);
  for (int y = 0; y < frame.instance.rows; ++y)
    for (int x = 0; x < frame.instance.cols; ++x) {
      const int id = frame.instance.at<std::uint16_t>(y, x);
      if (id > 0 && scene.objects[id - 1].fitted_to == "pane") views.fittings.at<std::uint8_t>(y, x) = 255;
    }
  return views;
}

TEST(FittingsRenderTest, AFrameAroundAPaneChangesNothingOfItsMaskSeenHeadOn) {
  const scenes::Scene bare = PaneScene("");
  const scenes::Scene framed =
      PaneScene("    frame: {face_width: 0.06, depth: 0.1, material: metal}\n");
  for (const Eigen::Isometry3d& X_WC : HeadOnCameras()) {
    const Views a = Render(bare, X_WC), b = Render(framed, X_WC);
    ASSERT_GT(cv::countNonZero(a.mask), 5000);
    // the frame is in the picture, all round the glass
    EXPECT_GT(cv::countNonZero(b.fittings), 500);
    EXPECT_EQ(cv::countNonZero(a.mask != b.mask), 0) << "glass pixels the frame changed";
  }
}

TEST(FittingsRenderTest, MullionsAndTransomsRemoveExactlyTheirOwnPixelsFromTheMask) {
  const scenes::Scene bare = PaneScene("");
  const scenes::Scene barred = PaneScene(
      "    mullions: {count: 2, face_width: 0.05, depth: 0.05, material: metal}\n"
      "    transoms: {count: 1, face_width: 0.04, depth: 0.04, material: metal}\n");
  for (const Eigen::Isometry3d& X_WC : HeadOnCameras()) {
    const Views a = Render(bare, X_WC), b = Render(barred, X_WC);
    cv::Mat expected;
    cv::bitwise_and(a.mask, ~b.fittings, expected);
    // the bars cover a good share of the glass, and the mask lost those pixels and no others
    EXPECT_GT(cv::countNonZero(a.mask & b.fittings), cv::countNonZero(a.mask) / 20);
    EXPECT_EQ(cv::countNonZero(b.mask != expected), 0) << "mask pixels other than the bars' changed";
  }
}

}  // namespace
}  // namespace glassbot::render
