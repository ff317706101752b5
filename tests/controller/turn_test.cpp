// Every branch of the turn-maneuver state machine (Algorithm 1), driven with hand-made region
// grids.
#include "glassbot/controller/turn.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "glassbot/error.hpp"

namespace glassbot::controller {
namespace {

using detector::Detection;

// A rows x cols detection with the listed (row, col) regions highlighted.
Detection Grid(std::initializer_list<std::pair<int, int>> highlighted, int rows = 3, int cols = 4) {
  Detection d;
  d.rows = rows;
  d.cols = cols;
  d.width = 320;
  d.height = 240;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      detector::Region region;
      region.row = r;
      region.col = c;
      d.regions.push_back(region);
    }
  for (auto [r, c] : highlighted) {
    d.regions[r * cols + c].highlighted = true;
    d.regions[r * cols + c].ratio = 0.5;
  }
  return d;
}

const Eigen::Vector2d kGoal(5.0, 0.0);
const Pose kStart{0.0, 0.0, 0.0};

TEST(TurnTest, EnumsRoundTripAndRejectUnknownNames) {
  for (TurnState s : {TurnState::kCruise, TurnState::kSlow, TurnState::kTurnLeft, TurnState::kTurnRight,
                  TurnState::kDriveOn, TurnState::kReturnToGoal})
    EXPECT_EQ(TurnStateFromString(ToString(s)), s);
  try {
    TurnStateFromString("spin");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'spin'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("turn_left"), std::string::npos);
  }
}

TEST(TurnTest, InvalidOptionsNameTheField) {
  TurnOptions o;
  o.slow_speed = 2.0 * o.cruise_speed;
  try {
    TurnController c(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("slow_speed"), std::string::npos) << e.what();
  }
  o = TurnOptions{};
  o.clear_frames = 0;
  EXPECT_THROW(TurnController{o}, Error);
  o = TurnOptions{};
  o.turn_rate = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(TurnController{o}, Error);
}

// The parsing behind Set is the detector's (glassbot/named_fields.hpp, tested there); this is
// the controller's table of names.
TEST(TurnTest, EveryOptionIsSetByNameAndAnUnknownNameListsThem) {
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  const auto sum = [](const TurnOptions& o) {
    return o.cruise_speed + o.slow_speed + o.turn_speed + o.turn_rate + o.clear_frames + o.drive_on_m +
           o.heading_gain + o.max_goal_rate + o.heading_tolerance + o.range_turn_m;
  };
  EXPECT_EQ(TurnOptions::FieldNames().size(), 10u);
  for (const std::string& name : TurnOptions::FieldNames()) {
    TurnOptions o;
    o.Set(name, "7");
    EXPECT_NE(sum(o), sum(TurnOptions{})) << name << " set nothing";
  }
  TurnOptions o;
  o.Set("clear_frames", "4");
  EXPECT_EQ(o.clear_frames, 4);
  EXPECT_THAT([] { TurnOptions{}.Set("drive_on", "1"); },
              ThrowsMessage<Error>(HasSubstr("controller option 'drive_on' is unknown (known: cruise_speed, ")));
  EXPECT_THAT([] { TurnOptions{}.Set("clear_frames", "2.5"); },
              ThrowsMessage<Error>(HasSubstr("controller option clear_frames = '2.5' is not an integer")));
}

TEST(TurnTest, CountsTopRowAndBottomHalves) {
  RegionCounts c = CountRegions(Grid({{0, 1}, {0, 2}, {2, 0}, {2, 1}, {2, 3}, {1, 1}}));
  EXPECT_EQ(c.top, 2);
  EXPECT_EQ(c.bottom_left, 2);
  EXPECT_EQ(c.bottom_right, 1);
  EXPECT_EQ(c.total, 6);
  // odd grid: the middle column is straight ahead and counts on both sides
  RegionCounts odd = CountRegions(Grid({{2, 1}}, 3, 3));
  EXPECT_EQ(odd.bottom_left, 1);
  EXPECT_EQ(odd.bottom_right, 1);
}

TEST(TurnTest, CruisesTowardsTheGoalWhenNothingIsSeen) {
  TurnController c;
  Detection empty = Grid({});
  Command cmd = c.Step(&empty, nullptr, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kCruise);
  EXPECT_DOUBLE_EQ(cmd.v, c.options().cruise_speed);
  EXPECT_DOUBLE_EQ(cmd.omega, 0.0);
  // goal on the left: steers left, speed limited
  cmd = c.Step(&empty, nullptr, kStart, Eigen::Vector2d(1.0, 1.0));
  EXPECT_GT(cmd.omega, 0.0);
  EXPECT_LE(cmd.omega, c.options().max_goal_rate);
  // goal behind: turns on the spot instead of driving away
  cmd = c.Step(&empty, nullptr, kStart, Eigen::Vector2d(-3.0, -0.1));
  EXPECT_DOUBLE_EQ(cmd.v, 0.0);
  EXPECT_LT(cmd.omega, 0.0);
}

TEST(TurnTest, BlindNeverLeavesCruise) {
  TurnController c;
  for (int i = 0; i < 5; ++i) {
    Command cmd = c.Step(nullptr, nullptr, kStart, kGoal);
    EXPECT_EQ(c.state(), TurnState::kCruise);
    EXPECT_DOUBLE_EQ(cmd.v, c.options().cruise_speed);
  }
}

TEST(TurnTest, TopRowSlowsDownAndClearingResumesCruise) {
  TurnController c;
  Detection top = Grid({{0, 2}});
  Command cmd = c.Step(&top, nullptr, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kSlow);
  EXPECT_DOUBLE_EQ(cmd.v, c.options().slow_speed);
  Detection middle_only = Grid({{1, 2}});  // the middle row neither slows nor turns
  cmd = c.Step(&middle_only, nullptr, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kCruise);
  EXPECT_DOUBLE_EQ(cmd.v, c.options().cruise_speed);
}

TEST(TurnTest, BottomLeftAtLeastRightTurnsRight) {
  TurnController c;
  Detection tie = Grid({{2, 1}, {2, 2}});
  Command cmd = c.Step(&tie, nullptr, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kTurnRight);
  EXPECT_DOUBLE_EQ(cmd.omega, -c.options().turn_rate);
  EXPECT_DOUBLE_EQ(cmd.v, c.options().turn_speed);
}

TEST(TurnTest, BottomRightHeavierTurnsLeftEvenFromSlow) {
  TurnController c;
  Detection top = Grid({{0, 0}});
  c.Step(&top, nullptr, kStart, kGoal);
  ASSERT_EQ(c.state(), TurnState::kSlow);
  Detection right = Grid({{0, 0}, {2, 2}, {2, 3}});
  Command cmd = c.Step(&right, nullptr, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kTurnLeft);
  EXPECT_DOUBLE_EQ(cmd.omega, c.options().turn_rate);
}

TEST(TurnTest, TurnIsCommittedUntilTheBottomRowStaysClear) {
  TurnOptions o;
  o.clear_frames = 3;
  TurnController c(o);
  Detection right = Grid({{2, 3}});
  Detection left = Grid({{2, 0}, {2, 1}});
  Detection clear = Grid({});
  c.Step(&right, nullptr, kStart, kGoal);
  ASSERT_EQ(c.state(), TurnState::kTurnLeft);
  // the glass now shows on the left: no flip-flop, keep turning left
  Command cmd = c.Step(&left, nullptr, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kTurnLeft);
  EXPECT_GT(cmd.omega, 0.0);
  // two clear frames, then a sighting: the clear count starts again
  c.Step(&clear, nullptr, kStart, kGoal);
  c.Step(&clear, nullptr, kStart, kGoal);
  c.Step(&right, nullptr, kStart, kGoal);
  c.Step(&clear, nullptr, kStart, kGoal);
  c.Step(&clear, nullptr, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kTurnLeft);
  cmd = c.Step(&clear, nullptr, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kDriveOn);
  EXPECT_DOUBLE_EQ(cmd.omega, 0.0);
  EXPECT_DOUBLE_EQ(cmd.v, o.cruise_speed);
}

// Brings a controller to kDriveOn at `pose` after a right turn.
TurnController AfterTurn(const Pose& pose) {
  TurnOptions o;
  o.clear_frames = 1;
  o.drive_on_m = 0.5;
  TurnController c(o);
  Detection bottom = Grid({{2, 0}});
  Detection clear = Grid({});
  c.Step(&bottom, nullptr, pose, kGoal);
  c.Step(&clear, nullptr, pose, kGoal);
  GLASSBOT_CHECK(c.state() == TurnState::kDriveOn);
  return c;
}

TEST(TurnTest, DriveOnGoesStraightForItsDistanceThenReturnsToGoal) {
  const Pose turned{0.0, 0.0, -1.0};  // heading away from the goal after a right turn
  TurnController c = AfterTurn(turned);
  Detection clear = Grid({});
  Command cmd = c.Step(&clear, nullptr, Pose{0.3 * std::cos(-1.0), 0.3 * std::sin(-1.0), -1.0}, kGoal);
  EXPECT_EQ(c.state(), TurnState::kDriveOn);
  EXPECT_DOUBLE_EQ(cmd.omega, 0.0);
  const Pose further{0.6 * std::cos(-1.0), 0.6 * std::sin(-1.0), -1.0};
  cmd = c.Step(&clear, nullptr, further, kGoal);
  EXPECT_EQ(c.state(), TurnState::kReturnToGoal);
  EXPECT_GT(cmd.omega, 0.0);  // the goal is to the left now
  // still far off the goal heading: stays in kReturnToGoal
  cmd = c.Step(&clear, nullptr, further, kGoal);
  EXPECT_EQ(c.state(), TurnState::kReturnToGoal);
  // heading onto the goal: cruise again
  const Eigen::Vector2d to_goal = kGoal - Eigen::Vector2d(further.x, further.y);
  const Pose aligned{further.x, further.y, std::atan2(to_goal.y(), to_goal.x()) + 0.05};
  c.Step(&clear, nullptr, aligned, kGoal);
  EXPECT_EQ(c.state(), TurnState::kCruise);
}

TEST(TurnTest, TopRowCapsTheSpeedWhileDrivingOn) {
  TurnController c = AfterTurn(kStart);
  Detection top = Grid({{0, 1}});
  Command cmd = c.Step(&top, nullptr, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kDriveOn);
  EXPECT_DOUBLE_EQ(cmd.v, c.options().slow_speed);
}

TEST(TurnTest, ReturnToGoalEndsInSlowWhenTopIsHighlighted) {
  TurnOptions o;
  o.clear_frames = 1;
  o.drive_on_m = 0.0;
  TurnController c(o);
  Detection bottom = Grid({{2, 3}});
  Detection clear = Grid({});
  Detection top = Grid({{0, 0}});
  c.Step(&bottom, nullptr, kStart, kGoal);
  c.Step(&clear, nullptr, kStart, kGoal);
  ASSERT_EQ(c.state(), TurnState::kDriveOn);
  c.Step(&clear, nullptr, kStart, kGoal);
  ASSERT_EQ(c.state(), TurnState::kReturnToGoal);
  c.Step(&top, nullptr, kStart, kGoal);  // aligned with the goal already
  EXPECT_EQ(c.state(), TurnState::kSlow);
}

TEST(TurnTest, NewSightingAfterATurnDecidesAfresh) {
  TurnController c = AfterTurn(kStart);  // turned right before
  Detection right = Grid({{2, 3}});
  c.Step(&right, nullptr, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kTurnLeft);  // paper Fig. 9: left, then right between two panes
}

// Three rays (left, ahead, right) of a range sensor with the given readings (m).
RangeScan Scan(double left, double ahead, double right) { return {{0.5, 0.0, -0.5}, {left, ahead, right}}; }

TEST(TurnTest, CountRangesMarksTheHalvesWithASurfaceWithinReach) {
  const RegionCounts left = CountRanges(Scan(0.2, 2.0, 2.0), 0.35);
  EXPECT_EQ(left.bottom_left, 1);
  EXPECT_EQ(left.bottom_right, 0);
  const RegionCounts ahead = CountRanges(Scan(2.0, 0.3, 2.0), 0.35);
  EXPECT_EQ(ahead.bottom_left + ahead.bottom_right, 2);  // straight ahead is both halves
  const RegionCounts far = CountRanges(Scan(0.4, 0.4, 0.4), 0.35);
  EXPECT_EQ(far.bottom_left + far.bottom_right + far.top, 0);
}

TEST(TurnTest, ANearWallTurnsAwayAsGlassDoesEvenWithoutACamera) {
  TurnController c;
  const Detection empty = Grid({});
  RangeScan wall_left = Scan(0.2, 2.0, 2.0);
  c.Step(&empty, &wall_left, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kTurnRight);
  // the wall blocks its whole half: it outweighs one highlighted region on the other side
  c.Reset();
  const Detection glass_right = Grid({{2, 3}});
  c.Step(&glass_right, &wall_left, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kTurnRight);
  // the turn lasts until the scan is clear too, for clear_frames frames
  const RangeScan clear = Scan(2.0, 2.0, 2.0);
  c.Step(&empty, &wall_left, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kTurnRight);
  for (int i = 0; i < c.options().clear_frames; ++i) c.Step(&empty, &clear, kStart, kGoal);
  EXPECT_EQ(c.state(), TurnState::kDriveOn);
  // blind (no camera) with a range sensor: the laser alone still turns it
  TurnController blind;
  RangeScan wall_right = Scan(2.0, 2.0, 0.2);
  const Command cmd = blind.Step(nullptr, &wall_right, kStart, kGoal);
  EXPECT_EQ(blind.state(), TurnState::kTurnLeft);
  EXPECT_DOUBLE_EQ(cmd.omega, blind.options().turn_rate);
  // range_turn_m = 0 ignores the sensor
  TurnOptions o;
  o.range_turn_m = 0.0;
  TurnController deaf(o);
  deaf.Step(nullptr, &wall_right, kStart, kGoal);
  EXPECT_EQ(deaf.state(), TurnState::kCruise);
}

TEST(TurnTest, ResetReturnsToCruise) {
  TurnController c;
  Detection bottom = Grid({{2, 0}});
  c.Step(&bottom, nullptr, kStart, kGoal);
  ASSERT_EQ(c.state(), TurnState::kTurnRight);
  c.Reset();
  EXPECT_EQ(c.state(), TurnState::kCruise);
}

}  // namespace
}  // namespace glassbot::controller
