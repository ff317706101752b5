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

TEST(EnumTest, NamesRoundTrip) {
  for (Shape s : {Shape::kMesh, Shape::kBox, Shape::kCylinder, Shape::kSphere, Shape::kPlane,
                  Shape::kPane})
    EXPECT_EQ(ShapeFromString(ToString(s)), s);
  EXPECT_THROW(PhysicsFromString("solid"), std::exception);
}

}  // namespace
}  // namespace glassbot::scenes
