// The Bullet robot as a user of the simulator sees it: it drives and turns as commanded, its
// odometry follows, and every contact with an obstacle or a hazard is reported by name.
#include "glassbot/sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "glassbot/error.hpp"
#include "glassbot/scenes/loader.hpp"
#include "test_scenes.hpp"

namespace glassbot::sim {
namespace {

using testing::AddBox;
using testing::EmptyScene;

void Drive(World& world, double v, double omega, double seconds) {
  world.SetCommand(v, omega);
  world.Advance(seconds);
}

TEST(WorldTest, StraightDriveCoversVTimesTWithinFivePercent) {
  scenes::Scene scene = EmptyScene();
  World world(scene);
  const double v = 0.4, t = 5.0;
  Drive(world, v, 0.0, t);
  const State& s = world.state();
  EXPECT_NEAR(s.pose.x, v * t, 0.05 * v * t);
  EXPECT_NEAR(s.pose.y, 0.0, 0.05);
  EXPECT_NEAR(s.pose.yaw, 0.0, 0.05);
  EXPECT_NEAR(s.v, v, 0.05 * v);
  // odometry follows the truth on a flat floor without noise
  EXPECT_NEAR(s.odometry.x, s.pose.x, 0.02 * v * t);
  EXPECT_TRUE(s.collisions.empty());
  EXPECT_EQ(s.anomalies.Total(), 0);
}

TEST(WorldTest, InPlaceTurnTurnsOmegaTimesTWithinFivePercent) {
  scenes::Scene scene = EmptyScene();
  World world(scene);
  const double omega = 0.8, t = 2.0;  // 1.6 rad, below pi so the yaw does not wrap
  Drive(world, 0.0, omega, t);
  const State& s = world.state();
  EXPECT_NEAR(s.pose.yaw, omega * t, 0.05 * omega * t);
  EXPECT_NEAR(std::hypot(s.pose.x, s.pose.y), 0.0, 0.05);
  EXPECT_NEAR(s.odometry.yaw, s.pose.yaw, 0.05);
  EXPECT_NEAR(s.omega, omega, 0.05 * omega);
}

TEST(WorldTest, RightTurnIsNegativeAndStartPoseIsHonoured) {
  scenes::Scene scene = EmptyScene();
  scene.robot.start = {1.0, 2.0, std::numbers::pi / 2};
  World world(scene);
  EXPECT_NEAR(world.state().pose.x, 1.0, 1e-3);
  EXPECT_NEAR(world.state().pose.y, 2.0, 1e-3);
  Drive(world, 0.3, 0.0, 2.0);  // heading +y
  EXPECT_NEAR(world.state().pose.y, 2.6, 0.03);
  Drive(world, 0.0, 0.0, 0.5);  // stop first: the motors ramp
  Drive(world, 0.0, -0.5, 1.0);
  EXPECT_NEAR(world.state().pose.yaw, std::numbers::pi / 2 - 0.5, 0.05);
}

TEST(WorldTest, CollisionWithABoxIsReportedWithItsName) {
  scenes::Scene scene = EmptyScene();
  AddBox(scene, "crate", 1.5, 0.0, {0.4, 1.0, 0.5});
  World world(scene);
  Drive(world, 0.4, 0.0, 5.0);
  const State& s = world.state();
  ASSERT_FALSE(s.collisions.empty());
  const CollisionEvent& e = s.collisions.front();
  EXPECT_EQ(e.obstacle, "crate");
  EXPECT_FALSE(e.hazard);
  EXPECT_GT(e.impulse, 0.0);
  // the front of the chassis meets the box face at x = 1.3
  EXPECT_NEAR(e.point.x(), 1.3, 0.05);
  EXPECT_GT(e.t, 2.0);
  EXPECT_LT(e.t, 3.5);
  EXPECT_LT(s.pose.x, 1.3);  // it stopped at the box, did not pass through
  EXPECT_NEAR(world.Clearance(1), 0.0, 0.02);
  // the floor is never a collision
  for (const CollisionEvent& c : s.collisions) EXPECT_NE(c.obstacle, "floor");
  EXPECT_FALSE(world.IsCollider(0));
}

// The fittings the loader makes around a pane are solids: driven into the jamb of a door frame
// (the glass beside it), into the mullion of a glazed screen, the robot hits that very bar.
TEST(WorldTest, ARobotDrivenIntoAFrameBarHitsThatBar) {
  const auto scene_with = [](const std::string& pane) {
    return scenes::ParseScene(R"(materials:
  - {name: grey}
  - {name: glass, type: glass}
floor: {material: grey, size: [20, 20]}
objects:
)" + pane, "frame.yaml");
  };
  // the right jamb spans y in [-0.15, 0.15] in front of the robot, the glass lies left of it
  const scenes::Scene door = scene_with(R"(  - name: door
    shape: pane
    width: 0.9
    height: 2.0
    pose: {xyz: [1.5, 0.6, 1.02]}
    material: glass
    frame: {face_width: 0.3, depth: 0.1, sides: [head, jambs], to_floor: true, material: grey}
)");
  // a screen across the path with one mullion in its middle, 44 mm proud of the glass
  const scenes::Scene screen = scene_with(R"(  - name: screen
    shape: pane
    width: 1.6
    height: 1.0
    pose: {xyz: [1.5, 0.0, 0.5]}
    material: glass
    mullions: {count: 1, face_width: 0.05, depth: 0.1, material: grey}
)");
  for (const auto& [scene, bar] : {std::pair{&door, "door/frame_jamb_right"},
                                   std::pair{&screen, "screen/mullion_0"}}) {
    World world(*scene);
    Drive(world, 0.4, 0.0, 5.0);
    const State& s = world.state();
    ASSERT_FALSE(s.collisions.empty()) << bar;
    EXPECT_EQ(s.collisions.front().obstacle, bar);
    // the chassis front (0.126 m ahead of the axle) met the bar's face at x = 1.45
    EXPECT_NEAR(s.collisions.front().point.x(), 1.45, 0.05) << bar;
    EXPECT_LT(s.pose.x, 1.45) << bar << ": it went through";
  }
}

TEST(WorldTest, ClearanceToABoxIsTheGapBetweenFootprints) {
  scenes::Scene scene = EmptyScene();
  AddBox(scene, "crate", 2.0, 0.0, {0.4, 1.0, 0.5});
  World world(scene);
  // chassis front at x = 0.36 * (0.5 - 0.15) = 0.126, box face at 1.8
  EXPECT_NEAR(world.Clearance(1), 1.8 - 0.126, 0.01);
  EXPECT_TRUE(std::isinf(world.Clearance(0)));
}

TEST(WorldTest, TheRangeSensorSeesOpaqueSurfacesAndLooksThroughGlass) {
  scenes::Scene scene = EmptyScene();
  scenes::Material glass;
  glass.name = "glass";
  glass.transparent = true;
  scene.materials.push_back(glass);
  AddBox(scene, "pane", 1.0, 0.0, {0.02, 1.0, 1.0});  // across the path, 1 m ahead
  scene.objects.back().material = 1;
  AddBox(scene, "wall", 2.5, 0.0, {0.2, 8.0, 1.0});   // opaque, face at x = 2.4
  AddBox(scene, "post", 0.1, 1.0, {0.2, 0.2, 1.0});   // opaque, left of the sensor, face at y = 0.9
  EXPECT_EQ(World(scene).RangeScan(), std::vector<double>(29, 4.0));  // no sensor: nothing answers

  scene.robot.range_sensor.enabled = true;
  scene.robot.range_sensor.rays = 5;
  scene.robot.range_sensor.fov_deg = 180.0;  // left, front-left, ahead, front-right, right
  const std::vector<double> ranges = World(scene).RangeScan();
  ASSERT_EQ(ranges.size(), 5u);
  const double mount_x = scene.robot.range_sensor.mount_x;
  EXPECT_NEAR(ranges[2], 2.4 - mount_x, 0.01);                    // through the pane to the wall
  EXPECT_NEAR(ranges[0], 0.9, 0.01);                              // the post
  EXPECT_NEAR(ranges[1], (2.4 - mount_x) * std::sqrt(2.0), 0.02);  // the wall, diagonally
  EXPECT_DOUBLE_EQ(ranges[4], 4.0);                               // nothing on the right
}

TEST(WorldTest, EnteringAHazardIsReportedButDoesNotStopTheRobot) {
  scenes::Scene scene = EmptyScene();
  AddBox(scene, "spill", 1.0, 0.0, {0.6, 0.6, 0.002}, scenes::Physics::kHazard);
  World world(scene);
  Drive(world, 0.4, 0.0, 5.0);
  const State& s = world.state();
  ASSERT_EQ(s.collisions.size(), 1u);
  EXPECT_EQ(s.collisions[0].obstacle, "spill");
  EXPECT_TRUE(s.collisions[0].hazard);
  EXPECT_GT(s.pose.x, 1.8);  // drove right through it
}

TEST(WorldTest, PushingADynamicBoxReportsItAndMovesIt) {
  scenes::Scene scene = EmptyScene();
  AddBox(scene, "carton", 1.0, 0.0, {0.3, 0.3, 0.3}, scenes::Physics::kDynamic);
  World world(scene);
  Drive(world, 0.4, 0.0, 4.0);
  const State& s = world.state();
  ASSERT_FALSE(s.collisions.empty());
  EXPECT_EQ(s.collisions[0].obstacle, "carton");
  EXPECT_GT(s.X_WO[1].translation().x(), 1.2);
  EXPECT_EQ(s.anomalies.Total(), 0);
}

TEST(WorldTest, SameSeedSameRunAndNoiseChangesOdometryOnly) {
  scenes::Scene scene = EmptyScene();
  WorldOptions noisy;
  noisy.odometry_noise = 0.05;
  World a(scene, noisy, 7), b(scene, noisy, 7), c(scene, noisy, 8);
  for (World* w : {&a, &b, &c}) Drive(*w, 0.3, 0.4, 3.0);
  EXPECT_EQ(a.state().odometry.x, b.state().odometry.x);
  EXPECT_EQ(a.state().pose.x, b.state().pose.x);
  EXPECT_NE(a.state().odometry.x, c.state().odometry.x);
  EXPECT_EQ(a.state().pose.x, c.state().pose.x);  // the truth does not depend on the noise
}

TEST(WorldTest, BadOptionsAndScenesThrowNamingTheProblem) {
  scenes::Scene scene = EmptyScene();
  WorldOptions o;
  o.step_hz = 10;
  try {
    World w(scene, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("step_hz"), std::string::npos);
  }
  scene.robot.wheel_radius = -1;
  EXPECT_THROW(World{scene}, Error);
  scene = EmptyScene();
  AddBox(scene, "heavy", 1.0, 0.0, {0.3, 0.3, 0.3}, scenes::Physics::kDynamic);
  scene.objects.back().mass_kg = 0;
  try {
    World w(scene);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("heavy"), std::string::npos);
  }
}

// What the world refuses to start in, as its message says it: the robot inside an obstacle or
// off the floor, the goal inside an obstacle; a spill under the robot is fine.
std::string PlacementError(const scenes::Scene& scene) {
  try {
    World world(scene);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::kBadInput);
    return e.what();
  }
  return "";
}

TEST(WorldTest, ARobotInsideAnObstacleOrOffTheFloorOrAGoalInsideOneIsRefusedNamingKeyAndValue) {
  scenes::Scene scene = EmptyScene();
  AddBox(scene, "crate", 0.1, 0.2, {0.4, 0.4, 0.5});
  EXPECT_EQ(PlacementError(scene),
            "test: robot.start: {x: 0, y: 0, yaw: 0} puts the robot inside 'crate' (their "
            "footprints overlap); move the start or the object");
  scene = EmptyScene();
  AddBox(scene, "wall", 5.0, 0.0, {0.2, 4.0, 2.0});
  EXPECT_EQ(PlacementError(scene), "test: goal.position: [5, 0] is inside 'wall': no robot can reach it");
  scene = EmptyScene();
  scene.robot.start = {9.95, 0.0, 0.0};  // the floor ends at x = 10
  EXPECT_EQ(PlacementError(scene), "test: robot.start: {x: 9.95, y: 0, yaw: 0} puts the robot (partly) off the floor");
  // a goal beyond the floor is only far: the physics floor is an endless plane
  scene = EmptyScene();
  scene.goal.position = {12.0, 1.0};
  EXPECT_EQ(PlacementError(scene), "");
  // a box overhead (above the chassis) and a spill underneath are no obstacle to the start
  scene = EmptyScene();
  AddBox(scene, "spill", 0.0, 0.0, {1.0, 1.0, 0.005}, scenes::Physics::kHazard);
  scene.objects.back().pose.xyz.z() = 0.0025;
  AddBox(scene, "shelf", 0.0, 0.0, {1.0, 1.0, 0.1});
  scene.objects.back().pose.xyz.z() = 1.5;
  EXPECT_EQ(PlacementError(scene), "");
}

TEST(WorldTest, OdometryFollowsTheTruthAroundASquare) {
  scenes::Scene scene = EmptyScene();
  World world(scene);
  for (int side = 0; side < 4; ++side) {
    Drive(world, 0.5, 0.0, 2.0);
    Drive(world, 0.0, 1.0, std::numbers::pi / 2);
  }
  Drive(world, 0.0, 0.0, 0.5);
  const State& s = world.state();
  // 8 m and four quarter turns: dead reckoning drifts a little (wheel slip), not more
  EXPECT_NEAR(s.odometry.x, s.pose.x, 0.05);
  EXPECT_NEAR(s.odometry.y, s.pose.y, 0.05);
  EXPECT_NEAR(std::remainder(s.odometry.yaw - s.pose.yaw, 2 * std::numbers::pi), 0.0, 0.05);
}

}  // namespace
}  // namespace glassbot::sim
