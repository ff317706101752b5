// The robot camera's view at a pose in scene-file units (see robot_view.hpp).
#include "glassbot/render/robot_view.hpp"

#include <cmath>
#include <sstream>

#include "glassbot/angles.hpp"
#include "glassbot/error.hpp"

namespace glassbot::render {

scenes::Pose2 PoseFromDegrees(double x, double y, double yaw_deg) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw_deg)) {
    std::ostringstream text;
    text << "pose (" << x << ", " << y << ", " << yaw_deg
         << "): x, y (m) and yaw (degrees) must be finite";
    throw Error(text.str());
  }
  return {x, y, yaw_deg * kDegToRad};
}

void CheckImageSize(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw Error("size " + std::to_string(width) + "x" + std::to_string(height) +
                ": width and height must be whole pixels in [1, " +
                std::to_string(kMaxImageSide) + "]");
}

RobotView ViewFromRobot(const scenes::Scene& scene, const scenes::Pose2& pose, int width,
                        int height) {
  CheckImageSize(width, height);
  RobotView view;
  view.pose = pose;
  view.camera = CameraModel::FromFov(width, height, scene.robot.camera.hfov_deg);
  view.X_WC = scenes::Scene::RobotPose(pose) * scene.robot.camera.X_RC();
  return view;
}

}  // namespace glassbot::render
