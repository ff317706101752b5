// The view of a scene's robot camera at a pose written as scene files and `glassbot render
// --pose` write it (x, y in metres, yaw in degrees): what the CLI and the Python module render.
#pragma once

#include <Eigen/Geometry>

#include "glassbot/render/camera.hpp"
#include "glassbot/scenes/scene.hpp"

namespace glassbot::render {

// Images are at most this many pixels wide or high (`--size`, Python's Renderer).
inline constexpr int kMaxImageSide = 8192;

struct RobotView {
  scenes::Pose2 pose;  // the robot's pose (m, m, rad)
  CameraModel camera;  // the robot's camera at the asked size
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  // that camera in the world
};

// The pose (x m, y m, yaw degrees) in the units of Pose2 (yaw in radians). Throws Error naming
// the values when one is not finite.
scenes::Pose2 PoseFromDegrees(double x, double y, double yaw_deg);

// Throws Error naming the size when width or height is outside [1, kMaxImageSide].
void CheckImageSize(int width, int height);

// The scene's robot camera at `pose`, with an image of width x height (checked as
// CheckImageSize); its field of view and its mount on the robot are the scene's.
RobotView ViewFromRobot(const scenes::Scene& scene, const scenes::Pose2& pose, int width,
                        int height);

}  // namespace glassbot::render
