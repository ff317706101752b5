// A planar world for driving the planner without a simulator (as nav2's controller plugins are
// tested on fake costmaps): opaque walls a fake laser sees, glass panes standing on the floor and
// spills lying on it that a fake camera sees as a per-pixel glass probability (the ground truth
// a perfect detector would give), and a kinematic unicycle.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "glassbot/controller/controller.hpp"
#include "glassbot/controller/observation.hpp"
#include "glassbot/controller/planner.hpp"
#include "glassbot/detector/detection.hpp"

namespace glassbot::controller::testing {

struct Segment {
  Eigen::Vector2d a, b;  // m, world frame
};
struct Pane {
  Segment foot;         // where it stands
  double height = 1.3;  // m
};
struct Spill {
  Eigen::Vector2d centre;
  double radius_x = 0.5, radius_y = 0.3;  // m, axis-aligned ellipse on the floor
};

struct World {
  std::vector<Segment> walls;  // opaque, from the floor to above the camera
  std::vector<Pane> panes;
  std::vector<Spill> spills;
};

// The shipped robot's camera: hfov 60 deg, 0.10 m ahead of the origin, 0.35 m up, pitched down
// 15 deg (scenes::CameraSpec's defaults, with its X_RC and render::CameraModel::FromFov).
inline CameraGeometry Camera(int width = 320, int height = 240, double pitch_deg = 15.0) {
  CameraGeometry camera;
  camera.width = width;
  camera.height = height;
  camera.fx = camera.fy = 0.5 * width / std::tan(30.0 * std::numbers::pi / 180.0);
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  Eigen::Matrix3d R_level;
  R_level.col(0) = -Eigen::Vector3d::UnitY();
  R_level.col(1) = -Eigen::Vector3d::UnitZ();
  R_level.col(2) = Eigen::Vector3d::UnitX();
  camera.X_RC.linear() =
      Eigen::AngleAxisd(pitch_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY())
          .toRotationMatrix() *
      R_level;
  camera.X_RC.translation() = Eigen::Vector3d(0.10, 0.0, 0.35);
  return camera;
}

// The shipped laser: 0.12 m ahead of the origin, 4 m range; `fov_deg` wide with `rays` rays.
inline LaserGeometry Laser() {
  LaserGeometry laser;
  laser.p_RL = {0.12, 0.0};
  laser.max_range_m = 4.0;
  return laser;
}

inline Eigen::Isometry3d RobotPose(const Pose& X_WR) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(X_WR.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(X_WR.x, X_WR.y, 0.0);
  return X;
}

// Distance along the ray o + t d (planar) to segment s; infinity when it misses.
inline double RayHit(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Segment& s) {
  const Eigen::Vector2d e = s.b - s.a;
  const double denom = d.x() * e.y() - d.y() * e.x();
  if (std::abs(denom) < 1e-12) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d w = s.a - o;
  const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
  const double u = (w.x() * d.y() - w.y() * d.x()) / denom;
  if (t < 0 || u < 0 || u > 1) return std::numeric_limits<double>::infinity();
  return t;
}

// The laser's scan at robot pose X_WR: `rays` rays over `fov_deg`, left to right.
inline RangeScan Scan(const World& world, const Pose& X_WR, const LaserGeometry& laser,
                      int rays = 29, double fov_deg = 80.0) {
  RangeScan scan;
  const double fov = fov_deg * std::numbers::pi / 180.0;
  const double c = std::cos(X_WR.yaw), s = std::sin(X_WR.yaw);
  const Eigen::Vector2d o(X_WR.x + c * laser.p_RL.x() - s * laser.p_RL.y(),
                          X_WR.y + s * laser.p_RL.x() + c * laser.p_RL.y());
  for (int i = 0; i < rays; ++i) {
    const double bearing = fov_deg >= 360.0 ? fov * i / rays : fov / 2 - fov * i / (rays - 1);
    const Eigen::Vector2d d(std::cos(X_WR.yaw + bearing), std::sin(X_WR.yaw + bearing));
    double range = laser.max_range_m;
    for (const Segment& wall : world.walls) range = std::min(range, RayHit(o, d, wall));
    scan.bearing_rad.push_back(bearing);
    scan.range_m.push_back(range);
  }
  return scan;
}

// What a perfect glass detector reports at robot pose X_WR: probability 1 where the first
// surface a pixel's ray meets is a pane or a spill, 0 elsewhere (walls and the floor).
inline detector::Detection View(const World& world, const Pose& X_WR,
                                const CameraGeometry& camera) {
  detector::Detection detection;
  detection.width = camera.width;
  detection.height = camera.height;
  detection.probability.width = camera.width;
  detection.probability.height = camera.height;
  detection.probability.values.assign(static_cast<std::size_t>(camera.width) * camera.height, 0.0f);
  const Eigen::Isometry3d X_WC = RobotPose(X_WR) * camera.X_RC;
  const Eigen::Vector3d o = X_WC.translation();
  for (int v = 0; v < camera.height; ++v)
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d d = X_WC.linear() * Eigen::Vector3d((u - camera.cx) / camera.fx,
                                                                (v - camera.cy) / camera.fy, 1.0);
      const Eigen::Vector2d d2 = d.head<2>();
      const double planar = d2.norm();
      if (planar < 1e-12) continue;
      // distances along the ray's planar direction (the ray's length per planar metre)
      double nearest =
          d.z() < 0 ? -o.z() / d.z() * planar : std::numeric_limits<double>::infinity();
      bool glass = false;
      if (d.z() < 0) {
        const Eigen::Vector3d floor = o + (-o.z() / d.z()) * d;
        for (const Spill& spill : world.spills) {
          const double x = (floor.x() - spill.centre.x()) / spill.radius_x;
          const double y = (floor.y() - spill.centre.y()) / spill.radius_y;
          glass |= x * x + y * y <= 1.0;
        }
      }
      const Eigen::Vector2d dir = d2 / planar;
      for (const Segment& wall : world.walls) {
        const double t = RayHit(o.head<2>(), dir, wall);
        if (t < nearest) {
          nearest = t;
          glass = false;
        }
      }
      for (const Pane& pane : world.panes) {
        const double t = RayHit(o.head<2>(), dir, pane.foot);
        const double z = o.z() + d.z() / planar * t;
        if (t < nearest && z >= 0 && z <= pane.height) {
          nearest = t;
          glass = true;
        }
      }
      if (glass)
        detection.probability.values[static_cast<std::size_t>(v) * camera.width + u] = 1.0f;
    }
  return detection;
}

// Smallest distance from the robot's footprint rectangle (front, rear, half width) at X_WR to
// any wall, pane or spill edge (0 when they overlap): what a collision check in physics would see.
inline double TrueClearance(const World& world, const Pose& X_WR, const PlannerOptions& o) {
  const double c = std::cos(X_WR.yaw), s = std::sin(X_WR.yaw);
  auto to_world = [&](double x, double y) {
    return Eigen::Vector2d(X_WR.x + c * x - s * y, X_WR.y + s * x + c * y);
  };
  const double w = o.footprint_half_width_m;
  const Eigen::Vector2d corners[4] = {
      to_world(o.footprint_front_m, w), to_world(-o.footprint_rear_m, w),
      to_world(-o.footprint_rear_m, -w), to_world(o.footprint_front_m, -w)};
  auto point_segment = [](const Eigen::Vector2d& p, const Segment& seg) {
    const Eigen::Vector2d e = seg.b - seg.a;
    const double t = std::clamp((p - seg.a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    return (seg.a + t * e - p).norm();
  };
  auto inside = [&](const Eigen::Vector2d& p) {
    // the rectangle in the robot frame
    const Eigen::Vector2d q(c * (p.x() - X_WR.x) + s * (p.y() - X_WR.y),
                            -s * (p.x() - X_WR.x) + c * (p.y() - X_WR.y));
    return q.x() <= o.footprint_front_m && q.x() >= -o.footprint_rear_m && std::abs(q.y()) <= w;
  };
  auto segment_distance = [&](const Segment& seg) {
    if (inside(seg.a) || inside(seg.b)) return 0.0;
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
      const Segment edge{corners[k], corners[(k + 1) % 4]};
      // crossing edges
      const Eigen::Vector2d d = seg.b - seg.a;
      const double t = RayHit(seg.a, d.normalized(), edge);
      if (t <= d.norm()) return 0.0;
      best = std::min({best, point_segment(corners[k], seg), point_segment(seg.a, edge),
                       point_segment(seg.b, edge)});
    }
    return best;
  };
  double clearance = std::numeric_limits<double>::infinity();
  for (const Segment& wall : world.walls) clearance = std::min(clearance, segment_distance(wall));
  for (const Pane& pane : world.panes) clearance = std::min(clearance, segment_distance(pane.foot));
  for (const Spill& spill : world.spills) {
    // the ellipse's outline as a polygon
    constexpr int kSides = 48;
    for (int k = 0; k < kSides; ++k) {
      const double a0 = 2 * std::numbers::pi * k / kSides,
                   a1 = 2 * std::numbers::pi * (k + 1) / kSides;
      const Segment edge{spill.centre + Eigen::Vector2d(spill.radius_x * std::cos(a0),
                                                        spill.radius_y * std::sin(a0)),
                         spill.centre + Eigen::Vector2d(spill.radius_x * std::cos(a1),
                                                        spill.radius_y * std::sin(a1))};
      clearance = std::min(clearance, segment_distance(edge));
    }
    // the robot wholly inside the spill
    const double x = (X_WR.x - spill.centre.x()) / spill.radius_x,
                 y = (X_WR.y - spill.centre.y()) / spill.radius_y;
    if (x * x + y * y <= 1.0) clearance = 0.0;
  }
  return clearance;
}

// A kinematic unicycle: holds (v, omega) for dt, integrated exactly.
inline Pose Drive(const Pose& X_WR, const Command& command, double dt) {
  Pose next = X_WR;
  next.yaw = X_WR.yaw + command.omega * dt;
  if (std::abs(command.omega) < 1e-9) {
    next.x += command.v * dt * std::cos(X_WR.yaw);
    next.y += command.v * dt * std::sin(X_WR.yaw);
  } else {
    next.x += command.v / command.omega * (std::sin(next.yaw) - std::sin(X_WR.yaw));
    next.y -= command.v / command.omega * (std::cos(next.yaw) - std::cos(X_WR.yaw));
  }
  return next;
}

// One closed-loop run of the planner in `world` at 10 Hz: odometry is the true pose.
struct Run {
  bool reached = false;
  double time_s = 0.0;
  double min_clearance_m = std::numeric_limits<double>::infinity();
  std::vector<Pose> poses;
  std::vector<Command> commands;
  std::vector<PlannerMode> modes;
};

struct RunSetup {
  Pose start;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double goal_radius = 0.3;  // m: the episode's end, as the simulator's goal radius
  double time_limit_s = 60.0;
  double period_s = 0.1;
  bool camera = true;
  bool laser = true;
  int camera_width = 160, camera_height = 120;
  int laser_rays = 29;
  double laser_fov_deg = 80.0;
};

inline Run Drive(const World& world, Planner& planner, const RunSetup& setup) {
  Run run;
  Pose pose = setup.start;
  const CameraGeometry camera = Camera(setup.camera_width, setup.camera_height);
  const LaserGeometry laser = Laser();
  for (double t = 0; t < setup.time_limit_s; t += setup.period_s) {
    const detector::Detection detection =
        setup.camera ? View(world, pose, camera) : detector::Detection{};
    const RangeScan scan = Scan(world, pose, laser, setup.laser_rays, setup.laser_fov_deg);
    Observation obs;
    obs.t = t;
    obs.odometry = pose;
    obs.goal = setup.goal;
    obs.detection = setup.camera ? &detection : nullptr;
    obs.camera = camera;
    obs.scan = setup.laser ? &scan : nullptr;
    obs.laser = laser;
    const Command command = planner.Step(obs);
    run.commands.push_back(command);
    run.modes.push_back(planner.mode());
    // integrate in small steps so that a collision between frames is seen
    constexpr int kSubsteps = 5;
    for (int k = 0; k < kSubsteps; ++k) {
      pose = Drive(pose, command, setup.period_s / kSubsteps);
      run.min_clearance_m =
          std::min(run.min_clearance_m, TrueClearance(world, pose, planner.options()));
    }
    run.poses.push_back(pose);
    run.time_s = t + setup.period_s;
    if ((Eigen::Vector2d(pose.x, pose.y) - setup.goal).norm() <= setup.goal_radius) {
      run.reached = true;
      break;
    }
  }
  return run;
}

}  // namespace glassbot::controller::testing
