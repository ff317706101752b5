// The turn-maneuver state machine of Algorithm 1 and the string forms of its enums.
#include "glassbot/controller/turn.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <utility>

#include "glassbot/enum_names.hpp"
#include "glassbot/error.hpp"
#include "angles.hpp"
#include "glassbot/named_fields.hpp"

namespace glassbot::controller {
namespace {

constexpr EnumNames<TurnState, 6> kStates{{
    {TurnState::kCruise, "cruise"},
    {TurnState::kSlow, "slow"},
    {TurnState::kTurnLeft, "turn_left"},
    {TurnState::kTurnRight, "turn_right"},
    {TurnState::kDriveOn, "drive_on"},
    {TurnState::kReturnToGoal, "return_to_goal"},
}};

using internal::WrapAngle;

#define GLASSBOT_FIELD(name) NamedField<TurnOptions>{#name, &TurnOptions::name}
constexpr std::array kTurnFields{
    GLASSBOT_FIELD(cruise_speed), GLASSBOT_FIELD(slow_speed),    GLASSBOT_FIELD(turn_speed),
    GLASSBOT_FIELD(turn_rate),    GLASSBOT_FIELD(clear_frames),  GLASSBOT_FIELD(drive_on_m),
    GLASSBOT_FIELD(heading_gain), GLASSBOT_FIELD(max_goal_rate), GLASSBOT_FIELD(heading_tolerance),
    GLASSBOT_FIELD(range_turn_m),
};
#undef GLASSBOT_FIELD

bool IsTurn(TurnState s) { return s == TurnState::kTurnLeft || s == TurnState::kTurnRight; }

}  // namespace

std::string ToString(TurnState state) { return EnumName(kStates, state); }
TurnState TurnStateFromString(const std::string& text) {
  return EnumFromName(kStates, text, "state");
}

void TurnOptions::Set(const std::string& name, const std::string& value) {
  SetNamedField(kTurnFields, "controller", *this, name, value);
}

std::vector<std::string> TurnOptions::FieldNames() { return NamedFieldNames(kTurnFields); }

void TurnOptions::Validate() const {
  const OptionCheck require{"controller"};
  require(std::isfinite(cruise_speed) && cruise_speed > 0, "cruise_speed", "> 0", cruise_speed);
  require(std::isfinite(slow_speed) && slow_speed > 0 && slow_speed <= cruise_speed, "slow_speed",
          "in (0, cruise_speed]", slow_speed);
  require(std::isfinite(turn_speed) && turn_speed >= 0 && turn_speed <= slow_speed, "turn_speed",
          "in [0, slow_speed]", turn_speed);
  require(std::isfinite(turn_rate) && turn_rate > 0, "turn_rate", "> 0", turn_rate);
  require(clear_frames >= 1, "clear_frames", ">= 1", clear_frames);
  require(std::isfinite(drive_on_m) && drive_on_m >= 0, "drive_on_m", ">= 0", drive_on_m);
  require(std::isfinite(heading_gain) && heading_gain > 0, "heading_gain", "> 0", heading_gain);
  require(std::isfinite(max_goal_rate) && max_goal_rate > 0, "max_goal_rate", "> 0", max_goal_rate);
  require(std::isfinite(heading_tolerance) && heading_tolerance > 0, "heading_tolerance", "> 0",
          heading_tolerance);
  require(std::isfinite(range_turn_m) && range_turn_m >= 0, "range_turn_m", ">= 0", range_turn_m);
}

RegionCounts CountRanges(const RangeScan& scan, double turn_m) {
  GLASSBOT_CHECK(scan.bearing_rad.size() == scan.range_m.size());
  RegionCounts counts;
  bool left = false, right = false;
  for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
    if (!(scan.range_m[i] < turn_m)) continue;
    left |= scan.bearing_rad[i] >= 0.0;
    right |= scan.bearing_rad[i] <= 0.0;
  }
  counts.bottom_left = left ? 1 : 0;
  counts.bottom_right = right ? 1 : 0;
  return counts;
}

RegionCounts CountRegions(const detector::Detection& detection) {
  RegionCounts counts;
  if (detection.rows <= 0 || detection.cols <= 0) return counts;
  GLASSBOT_CHECK_MSG(static_cast<int>(detection.regions.size()) == detection.rows * detection.cols,
                     detection.regions.size() << " regions for a " << detection.rows << "x"
                                              << detection.cols << " grid");
  const int bottom = detection.rows - 1;
  for (int col = 0; col < detection.cols; ++col) {
    if (detection.At(0, col).highlighted) ++counts.top;
    if (!detection.At(bottom, col).highlighted) continue;
    // the middle column of an odd grid is straight ahead: it belongs to both halves
    if (2 * col + 1 <= detection.cols) ++counts.bottom_left;
    if (2 * col + 1 >= detection.cols) ++counts.bottom_right;
  }
  counts.total = detection.HighlightedCount();
  return counts;
}

TurnController::TurnController(TurnOptions options) : options_(options) {
  options_.Validate();
}

void TurnController::Reset() {
  state_ = TurnState::kCruise;
  clear_count_ = 0;
  drive_on_start_.setZero();
}

Command TurnController::SteerToGoal(const Pose& odometry, const Eigen::Vector2d& goal,
                                double speed) const {
  const Eigen::Vector2d to_goal = goal - Eigen::Vector2d(odometry.x, odometry.y);
  const double error = WrapAngle(std::atan2(to_goal.y(), to_goal.x()) - odometry.yaw);
  Command command;
  // facing away from the goal: rotate first rather than drive a wide arc
  command.v = speed * std::max(0.0, std::cos(error));
  command.omega =
      std::clamp(options_.heading_gain * error, -options_.max_goal_rate, options_.max_goal_rate);
  return command;
}

Command TurnController::Step(const detector::Detection* detection, const RangeScan* range,
                         const Pose& odometry, const Eigen::Vector2d& goal) {
  RegionCounts counts = detection ? CountRegions(*detection) : RegionCounts{};
  if (range) {
    // a surface within reach blocks its whole half of the bottom row
    const int half = detection ? (detection->cols + 1) / 2 : 1;
    const RegionCounts near = CountRanges(*range, options_.range_turn_m);
    counts.bottom_left += half * near.bottom_left;
    counts.bottom_right += half * near.bottom_right;
  }
  const bool bottom = counts.bottom_left + counts.bottom_right > 0;
  const bool top = counts.top > 0;
  const Eigen::Vector2d position(odometry.x, odometry.y);

  // transitions
  if (IsTurn(state_)) {
    // committed: the direction never flips while turning, only a clear bottom row ends it
    clear_count_ = bottom ? 0 : clear_count_ + 1;
    if (clear_count_ >= options_.clear_frames) {
      state_ = TurnState::kDriveOn;
      drive_on_start_ = position;
    }
  } else if (bottom) {
    // Algorithm 1: N_bottom^left >= N_bottom^right turns right, else left
    state_ = counts.bottom_left >= counts.bottom_right ? TurnState::kTurnRight : TurnState::kTurnLeft;
    clear_count_ = 0;
  } else if (state_ == TurnState::kDriveOn) {
    if ((position - drive_on_start_).norm() >= options_.drive_on_m) state_ = TurnState::kReturnToGoal;
  } else if (state_ == TurnState::kReturnToGoal) {
    const Eigen::Vector2d to_goal = goal - position;
    const double error = WrapAngle(std::atan2(to_goal.y(), to_goal.x()) - odometry.yaw);
    if (std::abs(error) < options_.heading_tolerance) state_ = top ? TurnState::kSlow : TurnState::kCruise;
  } else {
    state_ = top ? TurnState::kSlow : TurnState::kCruise;
  }

  // outputs; N_topR > 0 reduces the speed in every driving state
  const double speed = top ? options_.slow_speed : options_.cruise_speed;
  switch (state_) {
    case TurnState::kTurnLeft:
      return {options_.turn_speed, options_.turn_rate};
    case TurnState::kTurnRight:
      return {options_.turn_speed, -options_.turn_rate};
    case TurnState::kDriveOn:
      return {speed, 0.0};
    case TurnState::kCruise:
    case TurnState::kSlow:
    case TurnState::kReturnToGoal:
      return SteerToGoal(odometry, goal, speed);
  }
  GLASSBOT_CHECK(false);
}

Command TurnController::Step(const Observation& observation) {
  return Step(observation.detection, observation.scan, observation.odometry, observation.goal);
}

}  // namespace glassbot::controller
