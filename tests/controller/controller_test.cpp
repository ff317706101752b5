// The controllers by name: each name makes its controller, the old names that were detectors
// say what to write, bad options are refused.
#include "glassbot/controller/controller.hpp"

#include <gtest/gtest.h>

#include <string>

#include "glassbot/controller/planner.hpp"
#include "glassbot/controller/turn.hpp"
#include "glassbot/error.hpp"

namespace glassbot::controller {
namespace {

TEST(ControllerTest, NamesMakeTheirControllers) {
  const TurnOptions turn;
  const PlannerOptions planner;
  for (const std::string name : {"turn", "planner"}) {
    const auto made = MakeController(name, turn, planner);
    EXPECT_EQ(made->name(), name);
  }
  EXPECT_NE(dynamic_cast<Planner*>(MakeController("planner", turn, planner).get()), nullptr);
  EXPECT_EQ(MakeController("turn", turn, planner)->StateName(), "cruise");
  EXPECT_EQ(MakeController("planner", turn, planner)->StateName(), "plan");
  EXPECT_EQ(ControllerChoices(), "turn, planner");
}

TEST(ControllerTest, BadNamesAndOptionsAreRefused) {
  const TurnOptions turn;
  const PlannerOptions planner;
  try {
    MakeController("oracle", turn, planner);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("truth"), std::string::npos) << e.what();
  }
  try {
    CheckControllerName("dwa");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'dwa'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("planner"), std::string::npos) << e.what();
  }
  PlannerOptions bad = planner;
  bad.max_speed = 0;
  EXPECT_THROW(MakeController("planner", turn, bad), Error);
  EXPECT_NO_THROW(MakeController("turn", turn, bad));  // the other controller's are not read
  TurnOptions bad_turn = turn;
  bad_turn.turn_rate = -1;
  EXPECT_THROW(MakeController("turn", bad_turn, planner), Error);
}

// The turn maneuver behind the interface reads the observation's detection, scan, odometry
// and goal, as its own Step does.
TEST(ControllerTest, TurnThroughTheInterfaceIsTheTurnManeuver) {
  detector::Detection detection;
  detection.rows = 3;
  detection.cols = 4;
  detection.width = 320;
  detection.height = 240;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      detector::Region region;
      region.row = r;
      region.col = c;
      region.highlighted = r == 2 && c == 0;
      detection.regions.push_back(region);
    }
  Observation obs;
  obs.detection = &detection;
  obs.goal = {5.0, 0.0};
  TurnController through, direct;
  const Command a = through.Step(obs);
  const Command b = direct.Step(&detection, nullptr, obs.odometry, obs.goal);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(through.StateName(), "turn_right");
}

}  // namespace
}  // namespace glassbot::controller
