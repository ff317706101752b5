// What a controller is given each camera frame (the detection, the camera model it was taken
// with, odometry, the laser scan with its mount, the goal and the time) and what it returns.
// Plain types: whoever runs the controller (the simulator, a test, a robot) fills them; the
// controller sees nothing else.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "glassbot/detector/detection.hpp"

namespace glassbot::controller {

// Velocity command of the differential drive: forward speed (m/s) and yaw rate (rad/s, + = left).
struct Command {
  double v = 0.0;
  double omega = 0.0;
};

// A planar pose: x, y (m), yaw (rad); the robot in the odometry frame, for instance.
struct Pose {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

// One reading of a planar range sensor (a laser scanner), robot frame: range_m[i] along
// bearing_rad[i] (+ = left). It answers from opaque surfaces (walls, boxes) and not from glass.
struct RangeScan {
  std::vector<double> bearing_rad;
  std::vector<double> range_m;
};

// A pinhole camera on the robot: intrinsics in the OpenCV convention (x right, y down, z forward,
// pixel centres at integer coordinates, no distortion) and its mount X_RC, the camera C in the
// robot frame R (x forward, y left, z up, origin on the floor between the wheels). The simulator
// fills it from the scene (render::CameraModel::FromSpec, scenes::CameraSpec::X_RC()).
struct CameraGeometry {
  int width = 0, height = 0;              // pixels, > 0
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels; fx, fy > 0
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();

  // Throws Error naming the field when a size or focal length is not positive, a value is not
  // finite, or the camera sits at or below the floor (z of X_RC <= 0: no floor to project on).
  void Validate() const;
};

// Where a planar laser scanner sits on the robot: its rays start at p_RL (robot frame, m) and
// their bearings are those of the RangeScan (robot frame, + = left). A reading of max_range_m
// (or more) means nothing answered along that ray.
struct LaserGeometry {
  Eigen::Vector2d p_RL = Eigen::Vector2d::Zero();  // m
  double max_range_m = 4.0;                        // m, > 0

  void Validate() const;  // throws Error naming the field when max_range_m is not positive
};

// One camera frame's worth of input. The pointers are borrowed for the call only; a null
// detection means no camera (or no detector) this frame, a null scan a robot without a laser.
struct Observation {
  double t = 0.0;                                  // s, the frame's capture time
  Pose odometry;                                   // X_OR: the robot in the odometry frame O
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  // m, odometry frame (as a localised robot
                                                   // knows it: the simulator transforms the
                                                   // scene's goal with the true pose)
  const detector::Detection* detection = nullptr;
  CameraGeometry camera;  // read when detection is set
  const RangeScan* scan = nullptr;
  LaserGeometry laser;  // read when scan is set
};

}  // namespace glassbot::controller
