// The local planner: glass the camera sees, projected onto the floor, and the laser's hits in a
// rolling occupancy grid (occupancy_grid.hpp); a navigation function toward the goal on it; the
// dynamic window approach choosing an arc within the robot's speed and acceleration limits; a
// recovery (back off, rotate, re-plan) when no arc is safe or the robot makes no progress.
// Options + state + a pure Step(observation) -> command: a test drives it without a simulator.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "glassbot/controller/controller.hpp"
#include "glassbot/controller/observation.hpp"
#include "glassbot/controller/occupancy_grid.hpp"
#include "glassbot/controller/planner_options.hpp"

namespace glassbot::controller {

enum class PlannerMode {
  kPlan,     // the dynamic window: the best safe arc toward the goal
  kBackOff,  // recovery, first: reverse straight for backoff_m while that is safe
  kRotate,   // recovery, then: rotate in place to face the path (or by recovery_turn_rad)
  kGoal,     // within goal_tolerance_m of the goal: stopped
};
std::string ToString(PlannerMode mode);
PlannerMode PlannerModeFromString(const std::string& text);  // throws Error naming the value

// The `planner` controller.
class Planner final : public Controller {
 public:
  explicit Planner(PlannerOptions options = {});  // throws Error if options are invalid
  ~Planner() override;
  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;

  // One frame: integrates the observation's laser scan and camera detection into the grid (in
  // the odometry frame at observation.odometry), re-plans, and returns the command to hold
  // until the next frame. Deterministic: the same observations from Reset give the same
  // commands. Throws Error when the observation's camera or laser geometry is invalid.
  Command Step(const Observation& observation) override;
  std::string StateName() const override { return ToString(mode()); }
  const std::string& name() const override;
  void Reset();  // forgets the grid, the velocities and the recovery state

  // Read-only state for the video and the tests (as of the last Step).
  const PlannerOptions& options() const;
  const OccupancyGrid& grid() const;
  PlannerMode mode() const;
  const std::vector<Pose>& arc() const;  // the chosen arc's poses (odometry frame); empty if none
  const std::vector<Eigen::Vector2d>& path() const;  // navigation path from the robot (odometry)
  int recoveries() const;                            // recoveries started since Reset
  // Clearance of the footprint at `pose` (m, negative = overlapping an obstacle cell) on the
  // last Step's grid, with the footprint's circles.
  double Clearance(const Pose& pose) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glassbot::controller
