// The pinhole model the renders are checked against: focal length from the field of view, the
// principal point, projection, and refusal of impossible cameras.
#include "glassbot/render/camera.hpp"

#include <gtest/gtest.h>

#include "glassbot/error.hpp"
#include "glassbot/scenes/scene.hpp"

namespace glassbot::render {
namespace {

TEST(CameraModelTest, NinetyDegreesPutsTheImageEdgeAtFortyFiveDegrees) {
  const CameraModel camera = CameraModel::FromFov(640, 480, 90.0);
  EXPECT_NEAR(camera.fx, 320.0, 1e-9);
  EXPECT_EQ(camera.fx, camera.fy);
  EXPECT_NEAR(camera.cx, 319.5, 1e-12);
  EXPECT_NEAR(camera.cy, 239.5, 1e-12);
  // a ray at 45 degrees to the right lands on the outer edge of the last pixel column
  EXPECT_NEAR(camera.Project({1.0, 0.0, 1.0}).x(), 639.5, 1e-9);
  EXPECT_NEAR(camera.Project({0.0, 0.0, 3.0}).y(), 239.5, 1e-12);
}

TEST(CameraModelTest, FromSpecUsesTheRobotCameraSizeAndFov) {
  scenes::CameraSpec spec;
  spec.width = 160;
  spec.height = 120;
  spec.hfov_deg = 60.0;
  const CameraModel camera = CameraModel::FromSpec(spec);
  EXPECT_EQ(camera.width, 160);
  EXPECT_EQ(camera.height, 120);
  EXPECT_NEAR(camera.fx, 80.0 / std::tan(M_PI / 6.0), 1e-9);
}

TEST(CameraModelTest, ImpossibleCamerasAreRefused) {
  EXPECT_THROW(CameraModel::FromFov(0, 240, 60.0), Error);
  EXPECT_THROW(CameraModel::FromFov(320, 240, 180.0), Error);
  CameraModel camera = CameraModel::FromFov(320, 240, 60.0);
  camera.fx = std::nan("");
  try {
    camera.Validate();
    FAIL() << "a NaN focal length was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fx"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace glassbot::render
