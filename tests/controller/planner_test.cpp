// The local planner driven without a simulator: a fake camera and laser over a planar world and
// a kinematic unicycle (fake_world.hpp). Glass lands where it stands, stays when out of view,
// goes when seen gone; the robot gets around glass, walls and spills to the goal, and recovers
// when boxed in; bad options name their field.
#include "glassbot/controller/planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "fake_world.hpp"
#include "glassbot/error.hpp"

namespace glassbot::controller {
namespace {

using testing::Pane;
using testing::Segment;
using testing::Spill;

bool OccupiedAt(const Planner& planner, const Eigen::Vector2d& p) {
  const auto cell = planner.grid().CellOf(p);
  return cell && planner.grid().Occupied(cell->x(), cell->y());
}

// One observation of `world` from `pose` (odometry = the true pose).
struct Frame {
  detector::Detection detection;
  RangeScan scan;
  Observation obs;
  Frame(const testing::World& world, const Pose& pose, double t, bool laser = true) {
    obs.t = t;
    obs.odometry = pose;
    obs.goal = {10.0, 0.0};
    obs.camera = testing::Camera();
    obs.laser = testing::Laser();
    detection = testing::View(world, pose, obs.camera);
    scan = testing::Scan(world, pose, obs.laser);
    obs.detection = &detection;
    obs.scan = laser ? &scan : nullptr;
  }
};

TEST(PlannerTest, ModesRoundTripAndRejectUnknownNames) {
  for (PlannerMode m :
       {PlannerMode::kPlan, PlannerMode::kBackOff, PlannerMode::kRotate, PlannerMode::kGoal})
    EXPECT_EQ(PlannerModeFromString(ToString(m)), m);
  EXPECT_THROW(PlannerModeFromString("spin"), Error);
}

TEST(PlannerTest, AKnownFloorPointLandsInItsCell) {
  // a robot off the origin and turned; the glass's lowest pixel in column u0 has its lower edge
  // at row v0 + 0.5, whose ray meets the floor at p_W (computed here in the world frame)
  const Pose robot{1.0, -0.5, 30.0 * std::numbers::pi / 180.0};
  const CameraGeometry camera = testing::Camera();
  const int u0 = 200, v0 = 130;
  const Eigen::Isometry3d X_WC = testing::RobotPose(robot) * camera.X_RC;
  auto floor_at = [&](double u, double v) {
    const Eigen::Vector3d d_W = X_WC.linear() * Eigen::Vector3d((u - camera.cx) / camera.fx,
                                                                (v - camera.cy) / camera.fy, 1.0);
    return Eigen::Vector2d(
        (X_WC.translation() + (-X_WC.translation().z() / d_W.z()) * d_W).head<2>());
  };
  const Eigen::Vector2d p_W = floor_at(u0, v0 + 0.5);

  detector::Detection detection;
  detection.width = camera.width;
  detection.height = camera.height;
  detection.probability.width = camera.width;
  detection.probability.height = camera.height;
  detection.probability.values.assign(camera.width * camera.height, 0.0f);
  for (int v = 0; v <= v0; ++v) detection.probability.values[v * camera.width + u0] = 0.9f;

  Planner planner;
  Observation obs;
  obs.odometry = robot;
  obs.goal = {5.0, 0.0};
  obs.detection = &detection;
  obs.camera = camera;
  planner.Step(obs);

  ASSERT_TRUE(OccupiedAt(planner, p_W));
  // the only glass in view: no other cell is occupied, and the floor short of it is free
  const OccupancyGrid& grid = planner.grid();
  int occupied = 0;
  for (int j = 0; j < grid.cells(); ++j)
    for (int i = 0; i < grid.cells(); ++i) occupied += grid.Occupied(i, j);
  EXPECT_EQ(occupied, 1);
  // halfway between the floor at the image's bottom edge and the glass
  const auto cell = *grid.CellOf((floor_at(u0, camera.height - 0.5) + p_W) / 2);
  EXPECT_EQ(grid.State(cell.x(), cell.y()), CellState::kFree);
}

TEST(PlannerTest, APaneOutOfViewStaysInTheGrid) {
  testing::World world;
  world.panes.push_back({{{1.62, -0.5}, {1.62, 0.5}}, 1.3});
  Planner planner;
  Pose pose{0, 0, 0};
  for (int k = 0; k < 5; ++k) planner.Step(Frame(world, pose, 0.1 * k).obs);
  ASSERT_TRUE(OccupiedAt(planner, {1.62, 0.0}));
  ASSERT_TRUE(OccupiedAt(planner, {1.62, 0.4}));
  // turned away, the camera sees floor without glass elsewhere for many frames
  pose.yaw = 0.6 * std::numbers::pi;
  for (int k = 5; k < 40; ++k) planner.Step(Frame(world, pose, 0.1 * k).obs);
  EXPECT_TRUE(OccupiedAt(planner, {1.62, 0.0}));
  EXPECT_TRUE(OccupiedAt(planner, {1.62, 0.4}));
}

TEST(PlannerTest, RaysThroughAnObstacleThatWentClearIt) {
  // a box the laser saw, then taken away (a person who walked off): the rays that now pass
  // clear it; a few frames are not enough, a couple of dozen are
  testing::World with_box;
  with_box.walls.push_back({{1.52, -0.3}, {1.52, 0.3}});
  const testing::World empty;
  Planner planner;
  const Pose pose{0, 0, 0};
  double t = 0;
  for (int k = 0; k < 10; ++k, t += 0.1) planner.Step(Frame(with_box, pose, t).obs);
  ASSERT_TRUE(OccupiedAt(planner, {1.52, 0.0}));
  for (int k = 0; k < 3; ++k, t += 0.1) planner.Step(Frame(empty, pose, t).obs);
  EXPECT_TRUE(OccupiedAt(planner, {1.52, 0.0}));
  for (int k = 0; k < 20; ++k, t += 0.1) planner.Step(Frame(empty, pose, t).obs);
  EXPECT_FALSE(OccupiedAt(planner, {1.52, 0.0}));
}

TEST(PlannerTest, ViewsOfBareFloorClearAGlassFalseAlarm) {
  testing::World phantom;
  phantom.panes.push_back({{{1.22, -0.2}, {1.22, 0.2}}, 0.5});
  const testing::World empty;
  Planner planner;
  const Pose pose{0, 0, 0};
  planner.Step(Frame(phantom, pose, 0.0).obs);  // one frame's false detection
  ASSERT_TRUE(OccupiedAt(planner, {1.22, 0.0}));
  for (int k = 1; k < 5; ++k) planner.Step(Frame(empty, pose, 0.1 * k).obs);
  EXPECT_FALSE(OccupiedAt(planner, {1.22, 0.0}));
}

// a corridor 3.2 m wide; a 1.9 m glass wall from the right, then an opaque one from the left:
// the way is a slalom through 1.1 m openings, as in two_panes_gap
testing::World Slalom() {
  testing::World world;
  world.walls.push_back({{-1.0, 1.6}, {9.0, 1.6}});
  world.walls.push_back({{-1.0, -1.6}, {9.0, -1.6}});
  world.panes.push_back({{{2.5, -1.6}, {2.5, 0.5}}, 1.3});
  world.walls.push_back({{4.5, 1.6}, {4.5, -0.4}});
  return world;
}

TEST(PlannerTest, DrivesAroundAGlassWallAndAnOpaqueOneToTheGoal) {
  const testing::World world = Slalom();
  Planner planner;
  testing::RunSetup setup;
  setup.goal = {7.0, 0.0};
  const testing::Run run = testing::Drive(world, planner, setup);
  EXPECT_TRUE(run.reached) << "ended at " << run.poses.back().x << ", " << run.poses.back().y;
  EXPECT_GT(run.min_clearance_m, 0.0);
  EXPECT_LT(run.time_s, 40.0);

  // within the limits: speeds, and the window's acceleration between planned frames
  const PlannerOptions& o = planner.options();
  for (std::size_t k = 0; k < run.commands.size(); ++k) {
    EXPECT_LE(std::abs(run.commands[k].v), o.max_speed + 1e-12);
    EXPECT_LE(std::abs(run.commands[k].omega), o.max_yaw_rate + 1e-12);
    if (k > 0 && run.modes[k] == PlannerMode::kPlan && run.modes[k - 1] == PlannerMode::kPlan &&
        run.commands[k].v != 0) {
      EXPECT_LE(std::abs(run.commands[k].v - run.commands[k - 1].v), o.max_accel * 0.1 + 1e-9) << k;
      EXPECT_LE(std::abs(run.commands[k].omega - run.commands[k - 1].omega),
                o.max_yaw_accel * 0.1 + 1e-9)
          << k;
    }
  }
}

TEST(PlannerTest, WithWallsDearerThanGlassItStillDrivesTheSlalom) {
  // the laser's obstacles priced apart (their own distance field at each replan)
  PlannerOptions options;
  options.opaque_lethal_cost = 10 * options.lethal_cost;
  Planner planner(options);
  testing::RunSetup setup;
  setup.goal = {7.0, 0.0};
  const testing::Run run = testing::Drive(Slalom(), planner, setup);
  EXPECT_TRUE(run.reached) << "ended at " << run.poses.back().x << ", " << run.poses.back().y;
  EXPECT_GT(run.min_clearance_m, 0.0);
}

TEST(PlannerTest, WithoutTheCameraItDrivesIntoTheGlass) {
  // the laser sees through glass: the same robot without its camera runs into the pane
  testing::World world;
  world.panes.push_back({{{2.0, -1.0}, {2.0, 1.0}}, 1.3});
  Planner planner;
  testing::RunSetup setup;
  setup.goal = {4.0, 0.0};
  setup.camera = false;
  setup.time_limit_s = 10.0;
  EXPECT_EQ(testing::Drive(world, planner, setup).min_clearance_m, 0.0);
}

TEST(PlannerTest, GoesAroundASpillLikeAnyGlass) {
  testing::World world;
  world.walls.push_back({{-1.0, 1.3}, {9.0, 1.3}});
  world.walls.push_back({{-1.0, -1.3}, {9.0, -1.3}});
  world.spills.push_back({{2.5, -0.1}, 0.7, 0.6});
  Planner planner;
  testing::RunSetup setup;
  setup.goal = {5.0, 0.0};
  const testing::Run run = testing::Drive(world, planner, setup);
  EXPECT_TRUE(run.reached);
  EXPECT_GT(run.min_clearance_m, 0.0);
}

TEST(PlannerTest, RecoveryFiresWhenBoxedIn) {
  // walls on all four sides, a little farther than the footprint reaches; a laser all round
  testing::World world;
  const double f = 0.45, b = -0.55, w = 0.45;
  world.walls = {{{b, -w}, {f, -w}}, {{f, -w}, {f, w}}, {{f, w}, {b, w}}, {{b, w}, {b, -w}}};
  Planner planner;
  testing::RunSetup setup;
  setup.goal = {3.0, 0.0};
  setup.time_limit_s = 12.0;
  setup.laser_rays = 72;
  setup.laser_fov_deg = 360.0;
  const testing::Run run = testing::Drive(world, planner, setup);
  EXPECT_FALSE(run.reached);
  EXPECT_GE(planner.recoveries(), 1);
  bool backed_off = false, rotated = false;
  for (PlannerMode m : run.modes) {
    backed_off |= m == PlannerMode::kBackOff;
    rotated |= m == PlannerMode::kRotate;
  }
  EXPECT_TRUE(backed_off || rotated);
  EXPECT_GT(run.min_clearance_m, 0.0);
}

TEST(PlannerTest, RecoveryBacksOutOfADeadEndTooNarrowToTurnIn) {
  // the robot starts 1 m deep in an opaque dead end 0.6 m wide, facing its end, the goal
  // beyond it; it cannot turn there (its corners sweep a circle 0.62 m across), so it has to
  // back out (a laser all round, so that it knows the walls beside it)
  testing::World world;
  world.walls = {{{0.0, 0.3}, {1.6, 0.3}}, {{0.0, -0.3}, {1.6, -0.3}}, {{1.6, -0.3}, {1.6, 0.3}}};
  Planner planner;
  testing::RunSetup setup;
  setup.start = {1.0, 0.0, 0.0};
  setup.goal = {4.0, 0.0};
  setup.time_limit_s = 60.0;
  setup.camera = false;
  setup.laser_rays = 72;
  setup.laser_fov_deg = 360.0;
  const testing::Run run = testing::Drive(world, planner, setup);
  EXPECT_GE(planner.recoveries(), 1);
  EXPECT_TRUE(run.reached) << "ended at " << run.poses.back().x << ", " << run.poses.back().y;
  EXPECT_GT(run.min_clearance_m, 0.0);
  // out backwards: the robot left the dead end facing its end
  bool backed_out = false;
  for (std::size_t k = 0; k < run.poses.size(); ++k)
    backed_out |= run.modes[k] == PlannerMode::kBackOff && run.poses[k].x < 0.0;
  EXPECT_TRUE(backed_out);
}

TEST(PlannerTest, StopsAtTheGoalAndIsDeterministic) {
  testing::World world;
  world.panes.push_back({{{2.0, -0.8}, {2.0, 0.3}}, 1.3});
  testing::RunSetup setup;
  setup.goal = {4.0, 0.0};
  setup.goal_radius = 0.05;  // drive on to the planner's own tolerance
  setup.time_limit_s = 30.0;
  Planner first, second;
  const testing::Run a = testing::Drive(world, first, setup);
  const testing::Run b = testing::Drive(world, second, setup);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t k = 0; k < a.poses.size(); ++k) {
    EXPECT_EQ(a.commands[k].v, b.commands[k].v);
    EXPECT_EQ(a.commands[k].omega, b.commands[k].omega);
  }
  EXPECT_EQ(a.modes.back(), PlannerMode::kGoal);
  EXPECT_EQ(a.commands.back().v, 0.0);
  // the state the video draws: the path from the robot and, while driving, the chosen arc
  EXPECT_FALSE(first.path().empty());
  first.Reset();
  EXPECT_FALSE(OccupiedAt(first, {2.0, 0.0}));
}

TEST(PlannerTest, BadOptionsNameTheField) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"glass_probability", "1.5"},
      {"grid_resolution_m", "0"},
      {"grid_size_m", "0.2"},
      {"grid_recenter_m", "5"},
      {"log_odds_max", "0.5"},
      {"log_odds_min", "0"},
      {"occupied_log_odds", "9"},
      {"footprint_half_width_m", "0"},
      {"footprint_circles", "0"},
      {"max_speed", "-1"},
      {"max_yaw_accel", "nan"},
      {"speed_samples", "0"},
      {"horizon_s", "20"},
      {"rollout_dt_s", "2"},
      {"navfn_resolution_m", "0.01"},
      {"lethal_cost", "0.5"},
      {"blocked_frames", "0"},
      {"recovery_yaw_rate", "3"},
      {"recovery_turn_rad", "7"},
      {"heading_tolerance", "0"},
      {"camera_max_range_m", "0"},
      {"unknown_cost", "0.9"},
      {"tight_cost", "60"},
      {"opaque_lethal_cost", "40"},
  };
  for (const auto& [name, value] : bad) {
    PlannerOptions options;
    options.Set(name, value);
    try {
      options.Validate();
      ADD_FAILURE() << name << " = " << value << " passed";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
    EXPECT_THROW(Planner{options}, Error) << name;
  }
  PlannerOptions options;
  try {
    options.Set("max_sped", "1");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("max_speed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(options.Set("speed_samples", "2.5"), Error);
  EXPECT_EQ(PlannerOptions::FieldNames().size(), 48u);
  EXPECT_NO_THROW(PlannerOptions{}.Validate());
}

}  // namespace
}  // namespace glassbot::controller
