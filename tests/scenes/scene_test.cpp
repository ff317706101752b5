#include "glassbot/scenes/scene.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace glassbot::scenes {
namespace {

TEST(PoseTest, YawTurnsForwardIntoLeft) {
  Pose pose;
  pose.yaw = std::numbers::pi / 2;
  Eigen::Vector3d p_W = pose.ToIsometry() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(p_W.y(), 1.0, 1e-12);
  EXPECT_NEAR(p_W.x(), 0.0, 1e-12);
}

TEST(CameraMountTest, PitchedCameraLooksForwardAndDown) {
  CameraSpec spec;
  spec.mount_pitch_deg = 30.0;
  const Eigen::Isometry3d X_RC = spec.X_RC();
  const Eigen::Vector3d forward_R = X_RC.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_GT(forward_R.x(), 0.8);
  EXPECT_NEAR(forward_R.z(), -0.5, 1e-12);  // sin(30 deg) downwards
  const Eigen::Vector3d right_R = X_RC.linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(right_R.y(), -1.0, 1e-12);    // image right is the robot's right (-y)
  EXPECT_NEAR(X_RC.translation().z(), spec.mount_height, 1e-12);
}

TEST(EnumTest, NamesRoundTrip) {
  for (Shape s : {Shape::kMesh, Shape::kBox, Shape::kCylinder, Shape::kSphere, Shape::kPlane,
                  Shape::kPane})
    EXPECT_EQ(ShapeFromString(ToString(s)), s);
  EXPECT_THROW(PhysicsFromString("solid"), std::exception);
}

}  // namespace
}  // namespace glassbot::scenes
