// The `turn` controller: Algorithm 1 of the paper with its closed-loop turn maneuver, a small
// state machine that turns the 3x4 region grid of a Detection (and, on a robot that has one, a
// laser scan, which sees the opaque surfaces the camera's detector ignores), the odometry pose
// and the goal into a command.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "glassbot/controller/controller.hpp"
#include "glassbot/controller/observation.hpp"
#include "glassbot/detector/detection.hpp"

namespace glassbot::controller {

// The maneuver's states (see TurnController::Step for the transitions).
enum class TurnState {
  kCruise,        // nothing seen: cruise speed, steering towards the goal
  kSlow,          // top row highlighted (N_topR > 0): glass ahead at a distance, slow down
  kTurnLeft,      // bottom row highlighted, more on the right: turn left until clear
  kTurnRight,     // bottom row highlighted, left >= right: turn right until clear
  kDriveOn,       // bottom row clear for clear_frames: drive straight past the obstacle
  kReturnToGoal,  // steer back to the goal heading, then cruise
};
std::string ToString(TurnState state);
TurnState TurnStateFromString(const std::string& text);  // throws Error naming the value

struct TurnOptions {
  double cruise_speed = 0.5;      // m/s, > 0: forward speed with nothing in view
  double slow_speed = 0.25;       // m/s, (0, cruise_speed]: speed while the top row is highlighted
  double turn_speed = 0.0;        // m/s, [0, slow_speed]: forward speed while turning (0 = in place)
  double turn_rate = 1.0;         // rad/s, > 0: yaw rate of the turn maneuver
  int clear_frames = 3;           // >= 1: bottom-row-clear frames that end a turn (more = wider berth)
  double drive_on_m = 0.6;        // m, >= 0: straight run after a turn before steering back
  double heading_gain = 1.5;      // 1/s, > 0: yaw rate per radian of heading error towards the goal
  double max_goal_rate = 0.8;     // rad/s, > 0: yaw-rate limit when steering to the goal
  double heading_tolerance = 0.15;  // rad, > 0: heading error at which kReturnToGoal becomes kCruise
  double range_turn_m = 0.35;     // m, >= 0: a range-sensor reading below this blocks its half of
                                  // the bottom row, as highlighted regions would (0 = ignore it)

  void Validate() const;  // throws Error naming the field and the bound it breaks

  // Sets the field called `name` (as spelled above, e.g. "drive_on_m") from `value`; throws
  // Error naming both when the name is unknown or the value is not a number of the field's type.
  // The result is not validated (call Validate once all overrides are in).
  void Set(const std::string& name, const std::string& value);
  // The names Set accepts, in declaration order.
  static std::vector<std::string> FieldNames();
};

// The per-frame inputs the maneuver reads from a Detection (paper sec. IV).
struct RegionCounts {
  int top = 0;           // N_topR: highlighted regions in the top row
  int bottom_left = 0;   // N_bottomR^left: highlighted in the left half of the bottom row
  int bottom_right = 0;  // N_bottomR^right: highlighted in the right half of the bottom row
  int total = 0;         // highlighted regions anywhere
};
// With an odd column count the middle column counts for both halves.
RegionCounts CountRegions(const detector::Detection& detection);
// The same halves from a range scan: 1 where an opaque surface is nearer than `turn_m` on the
// left (bearing > 0) or the right (< 0; a ray straight ahead is both). Step counts such a half as
// wholly highlighted, so Algorithm 1 turns away from walls as from glass.
RegionCounts CountRanges(const RangeScan& scan, double turn_m);

class TurnController final : public Controller {
 public:
  explicit TurnController(TurnOptions options = {});  // throws Error if options are invalid

  // The frame's detection, scan, odometry and goal (the camera and laser geometry are not read).
  Command Step(const Observation& observation) override;
  std::string StateName() const override { return ToString(state_); }
  const std::string& name() const override { return name_; }

  // One camera frame. `detection` is null when there is no camera, `range` when the
  // robot has no range sensor; the bottom row counts both (CountRanges). The command holds
  // until the next frame. Transitions:
  //   any but a turn, bottom row highlighted -> kTurnRight if left >= right, else kTurnLeft
  //   kTurn*: bottom row clear for clear_frames consecutive frames -> kDriveOn (else keep turning
  //           in the committed direction, whatever the halves say)
  //   kDriveOn: drove drive_on_m (odometry) -> kReturnToGoal
  //   kReturnToGoal: |heading error| < heading_tolerance -> kCruise / kSlow
  //   kCruise <-> kSlow: top row highlighted or not (the slow-down also caps kDriveOn/kReturn)
  Command Step(const detector::Detection* detection, const RangeScan* range, const Pose& odometry,
               const Eigen::Vector2d& goal);

  TurnState state() const { return state_; }
  const TurnOptions& options() const { return options_; }
  void Reset();

 private:
  Command SteerToGoal(const Pose& odometry, const Eigen::Vector2d& goal, double speed) const;

  std::string name_ = "turn";
  TurnOptions options_;
  TurnState state_ = TurnState::kCruise;
  int clear_count_ = 0;                           // consecutive bottom-clear frames in a turn
  Eigen::Vector2d drive_on_start_ = Eigen::Vector2d::Zero();  // where kDriveOn began
};

}  // namespace glassbot::controller
