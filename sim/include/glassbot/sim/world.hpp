// The Bullet world built from a scenes::Scene: static and dynamic obstacles, hazard trigger
// volumes, the floor, and the differential-drive robot. Bullet stays behind a pimpl.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::sim {

struct WorldOptions {
  double step_hz = 240.0;           // fixed physics rate (Hz), [60, 2000]: higher = stiffer, slower
  int solver_iterations = 10;       // sequential-impulse iterations, [1, 200]
  double floor_friction = 0.9;      // Coulomb friction of the floor, [0, 2]
  double wheel_friction = 1.0;      // of the wheel tyres, [0, 2]: traction of the drive
  double caster_friction = 0.02;    // of the caster balls, [0, 2]: low so they slide and roll
  double obstacle_friction = 0.5;   // of every obstacle, [0, 2]
  double max_wheel_accel = 40.0;    // rad/s^2, > 0: motor speed ramp; too high makes the wheels slip
  double odometry_noise = 0.0;      // relative std of each wheel-angle increment, [0, 0.5]
  double world_radius_m = 100.0;    // a body farther than this from the origin has left the world, > 0
  double min_impulse = 0.0;         // N s, >= 0: contacts below this total impulse are no collision

  void Validate() const;  // throws Error naming the field and the bound it breaks
};

// A contact of the robot with an obstacle (never the floor), or the robot entering a hazard.
struct CollisionEvent {
  double t = 0.0;                   // s, when the contact began
  int object = -1;                  // index into Scene::objects
  std::string obstacle;             // that object's name
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world contact point at the start (m)
  double impulse = 0.0;             // N s, the peak per-step normal impulse while it lasted (0 for hazards)
  bool hazard = false;              // a trigger volume (e.g. a water spill), not a solid
};

// Non-fatal trouble during a run; a healthy run has all zero.
struct Anomalies {
  int left_world = 0;  // bodies that went beyond world_radius_m (counted once each)
  int nan_state = 0;   // steps after which the robot state was not finite
  int Total() const { return left_world + nan_state; }
};

// What changes while the world runs (the Scene is the model and never changes).
struct State {
  double t = 0.0;                   // s
  scenes::Pose2 pose;               // true planar pose of the robot origin
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();  // true 3-D pose of the robot frame
  scenes::Pose2 odometry;           // dead reckoning from the wheel angles (starts at the start pose)
  double wheel_angle_left = 0.0, wheel_angle_right = 0.0;  // rad, integrated (unwrapped)
  double v = 0.0, omega = 0.0;      // measured forward speed (m/s) and yaw rate (rad/s)
  std::vector<Eigen::Isometry3d> X_WO;  // pose of every Scene::objects entry (dynamic ones move)
  std::vector<CollisionEvent> collisions;  // every event so far, in time order
  Anomalies anomalies;
};

class World {
 public:
  // Builds the world; the scene must outlive it. `seed` drives the odometry noise only.
  // Throws Error (kBadInput) for a scene the physics cannot build (an empty mesh, a dynamic
  // object without mass, bad robot dimensions).
  World(const scenes::Scene& scene, WorldOptions options = {}, std::uint64_t seed = 0);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Sets the wheel speed targets for a body-frame command (v m/s, omega rad/s, + = left); wheel
  // speeds are scaled down together when one exceeds the robot's max_wheel_speed. The motors
  // ramp towards the targets at max_wheel_accel, as a motor controller would.
  void SetCommand(double v, double omega);
  // Advances one fixed step (1 / step_hz), then updates odometry, contacts and anomalies.
  void Step();
  // Steps until the time has advanced by `seconds` (rounded to whole steps).
  void Advance(double seconds);

  const State& state() const;
  double dt() const;
  // Smallest horizontal distance (m) between the robot's chassis footprint and the object's
  // footprint (convex hull in the floor plane); 0 when they overlap; +inf for objects that
  // have no footprint near the robot's height (the floor, visual-only objects).
  double Clearance(int object) const;
  // The robot's footprint in the floor plane, robot frame (x forward, origin between the
  // wheels): the rectangle of the chassis and the wheels that Clearance measures from, as its
  // four corners counter-clockwise.
  std::vector<Eigen::Vector2d> RobotFootprint() const;
  // One reading of the scene's range sensor (RangeSensorSpec), m per ray, left to right: the
  // nearest opaque surface along each ray, or max_range_m. Glass does not answer, as it does not
  // answer a laser. All max_range_m when the robot has no range sensor.
  std::vector<double> RangeScan() const;
  // Whether the object takes part in collisions (obstacles, walls, hazards; not the floor).
  bool IsCollider(int object) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glassbot::sim
