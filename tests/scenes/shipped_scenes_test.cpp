// The shipped scenes load, and each stages the case it is named for: glass in view of the start
// camera, blocking the straight path, with the layout the closed-loop tests rely on.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "glassbot/scenes/loader.hpp"
#include "glassbot/scenes/mesh_io.hpp"
#include "glassbot/scenes/primitives.hpp"
#include "mesh_checks.hpp"

namespace glassbot::scenes {
namespace {

const char* const kScenes[] = {"corridor_pane", "two_panes_gap", "glass_door",
                               "bottles",       "water_spill",   "opaque_control"};

// half the width the robot sweeps (track + wheels), m
constexpr double kRobotHalfWidth = 0.17;

Scene Load(const std::string& name) { return LoadScene("scenes/" + name + ".yaml"); }

Eigen::AlignedBox3d WorldBounds(const Object& o) {
  Eigen::AlignedBox3d box;
  const Eigen::Isometry3d X_WO = o.pose.ToIsometry();
  for (const auto& p : o.mesh->positions) box.extend(X_WO * p.cast<double>());
  return box;
}

// obstacles whose footprint the robot sweeps when driving straight from start to goal
std::vector<std::string> OnStraightPath(const Scene& scene) {
  const Eigen::Vector2d a(scene.robot.start.x, scene.robot.start.y);
  const Eigen::Vector2d b = scene.goal.position;
  std::vector<std::string> hit;
  for (const Object& o : scene.objects) {
    if (o.role != Role::kObstacle) continue;
    const Eigen::AlignedBox3d box = WorldBounds(o);
    for (double t = 0.0; t <= 1.0; t += 0.005) {
      const Eigen::Vector2d p = a + t * (b - a);
      if (p.x() + kRobotHalfWidth > box.min().x() && p.x() - kRobotHalfWidth < box.max().x() &&
          p.y() + kRobotHalfWidth > box.min().y() && p.y() - kRobotHalfWidth < box.max().y()) {
        hit.push_back(o.name);
        break;
      }
    }
  }
  return hit;
}

// fraction of an object's vertices that the start camera images (pinhole, OpenCV frame)
double FractionInStartView(const Scene& scene, const Object& o) {
  const CameraSpec& c = scene.robot.camera;
  const Eigen::Isometry3d X_WC = Scene::RobotPose(scene.robot.start) * c.X_RC();
  const double f = c.width / 2.0 / std::tan(c.hfov_deg * M_PI / 360.0);
  const Eigen::Isometry3d X_CO = X_WC.inverse() * o.pose.ToIsometry();
  int inside = 0;
  for (const auto& p : o.mesh->positions) {
    const Eigen::Vector3d p_C = X_CO * p.cast<double>();
    if (p_C.z() <= 0.05) continue;
    const double u = f * p_C.x() / p_C.z() + c.width / 2.0;
    const double v = f * p_C.y() / p_C.z() + c.height / 2.0;
    inside += u >= 0 && u < c.width && v >= 0 && v < c.height;
  }
  return double(inside) / o.mesh->positions.size();
}

class ShippedSceneTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedSceneTest, LoadsWithTheRobotDefaultsAndEveryMesh) {
  const Scene scene = Load(GetParam());
  EXPECT_EQ(scene.name, GetParam());
  EXPECT_FALSE(scene.description.empty());
  EXPECT_EQ(scene.robot.camera.width, 320);
  EXPECT_EQ(scene.robot.camera.height, 240);
  EXPECT_DOUBLE_EQ(scene.robot.camera.hfov_deg, 60.0);
  EXPECT_DOUBLE_EQ(scene.robot.camera.mount_height, 0.35);
  EXPECT_DOUBLE_EQ(scene.robot.camera.rate_hz, 10.0);
  // every robot carries a laser, as a real one would: the walls and opaque obstacles are its,
  // the glass the camera's
  EXPECT_TRUE(scene.robot.range_sensor.enabled);
  EXPECT_GE(scene.lights.size(), 2u);
  for (const Object& o : scene.objects) {
    ASSERT_TRUE(o.mesh) << o.name;
    EXPECT_FALSE(o.mesh->indices.empty()) << o.name;
  }
}

TEST_P(ShippedSceneTest, ObstaclesBlockTheStraightPathAndStandWellAhead) {
  const Scene scene = Load(GetParam());
  EXPECT_THAT(OnStraightPath(scene), ::testing::Not(::testing::IsEmpty()));
  const Eigen::Vector2d start(scene.robot.start.x, scene.robot.start.y);
  for (const Object& o : scene.objects) {
    if (o.role != Role::kObstacle) continue;
    const Eigen::AlignedBox3d box = WorldBounds(o);
    // the robot starts 3-4 m before the obstacles, the goal lies beyond them
    EXPECT_GT(box.min().x() - start.x(), 2.8) << o.name;
    EXPECT_LT(box.max().x() + 0.5, scene.goal.position.x()) << o.name;
    EXPECT_GE(box.min().z(), -1e-6) << o.name << " sinks into the floor";
  }
}

TEST_P(ShippedSceneTest, TransparentObstaclesAreInViewFromTheStart) {
  const Scene scene = Load(GetParam());
  int transparent = 0;
  for (const Object& o : scene.objects) {
    if (o.role != Role::kObstacle || !scene.IsTransparent(o)) continue;
    ++transparent;
    EXPECT_GT(FractionInStartView(scene, o), 0.2) << o.name;
  }
  if (std::string(GetParam()) == "opaque_control")
    EXPECT_EQ(transparent, 0);
  else
    EXPECT_GT(transparent, 0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedSceneTest, ::testing::ValuesIn(kScenes));

TEST(ShippedScenesTest, CorridorPaneLeavesRoomOnOneSide) {
  const Scene scene = Load("corridor_pane");
  EXPECT_THAT(OnStraightPath(scene), ::testing::ElementsAre("glass_pane"));
  const Object* pane = nullptr;
  for (const Object& o : scene.objects)
    if (o.name == "glass_pane") pane = &o;
  ASSERT_NE(pane, nullptr);
  EXPECT_EQ(pane->shape, Shape::kPane);
  const Eigen::AlignedBox3d box = WorldBounds(*pane);
  EXPECT_GE(box.sizes().y(), 1.0);  // blocks a 0.3 m robot
  EXPECT_GE(box.sizes().z(), 1.0);
  // the left (+y) passage between the pane and the wall's inner face (y = 1.25)
  EXPECT_GT(1.25 - box.max().y(), 3 * kRobotHalfWidth * 1.5);
}

TEST(ShippedScenesTest, OpaqueControlHasTheLayoutOfTwoPanesGap) {
  const Scene glass = Load("two_panes_gap");
  const Scene control = Load("opaque_control");
  ASSERT_EQ(glass.objects.size(), control.objects.size());
  for (std::size_t i = 0; i < glass.objects.size(); ++i) {
    const Object &g = glass.objects[i], &c = control.objects[i];
    EXPECT_EQ(g.name, c.name);
    EXPECT_TRUE(g.pose.ToIsometry().isApprox(c.pose.ToIsometry())) << g.name;
    EXPECT_TRUE(g.size.isApprox(c.size)) << g.name;
    EXPECT_FALSE(control.IsTransparent(c)) << c.name;
  }
  EXPECT_EQ(glass.lights.size(), control.lights.size());
  EXPECT_TRUE(glass.goal.position.isApprox(control.goal.position));
}

TEST(ShippedScenesTest, TwoPanesGapHasAPassableGapAndBlockedSides) {
  const Scene scene = Load("two_panes_gap");
  EXPECT_THAT(OnStraightPath(scene), ::testing::ElementsAre("obstacle_right"));
  Eigen::AlignedBox3d left, right;
  for (const Object& o : scene.objects) {
    if (o.name == "obstacle_left") left = WorldBounds(o);
    if (o.name == "obstacle_right") right = WorldBounds(o);
  }
  const double gap = left.min().y() - right.max().y();
  EXPECT_GT(gap, 4 * kRobotHalfWidth);
  // beside each panel (walls' inner faces at y = -1.25 and 2.25) the robot does not fit
  EXPECT_LT(right.min().y() - (-1.25), 2 * kRobotHalfWidth);
  EXPECT_LT(2.25 - left.max().y(), 2 * kRobotHalfWidth);
}

TEST(ShippedScenesTest, WaterSpillIsAHazardFilmNotASolid) {
  const Scene scene = Load("water_spill");
  int hazards = 0;
  for (const Object& o : scene.objects) {
    if (o.role != Role::kObstacle) continue;
    EXPECT_EQ(o.physics, Physics::kHazard) << o.name;
    EXPECT_TRUE(scene.IsTransparent(o));
    EXPECT_LT(WorldBounds(o).sizes().z(), 0.01) << o.name;  // a film
    ++hazards;
  }
  EXPECT_GE(hazards, 1);
}

// the generated fittings of `glass` in `scene`, by name
std::vector<std::string> FittingsOf(const Scene& scene, const std::string& glass) {
  std::vector<std::string> names;
  for (const Object& o : scene.objects)
    if (o.fitted_to == glass) names.push_back(o.name);
  return names;
}

TEST(ShippedScenesTest, GlassDoorHasAFrameAndAnOpenWayRound) {
  const Scene scene = Load("glass_door");
  EXPECT_THAT(OnStraightPath(scene), ::testing::Contains("glass_door"));
  EXPECT_THAT(FittingsOf(scene, "glass_door"),
              ::testing::ElementsAre("glass_door/frame_head", "glass_door/frame_jamb_left",
                                     "glass_door/frame_jamb_right", "glass_door/handle_front",
                                     "glass_door/handle_back", "glass_door/handle_post_top",
                                     "glass_door/handle_post_bottom"));
  for (const Object& o : scene.objects) {
    if (o.fitted_to.empty()) continue;
    EXPECT_FALSE(scene.IsTransparent(o)) << o.name;
    // the frame fills the partition's gap (y in [-0.71, 0.31]) from the floor to the lintel
    // (2.16 m), so the opening at the left wall stays 0.75 m wide
    const Eigen::AlignedBox3d box = WorldBounds(o);
    EXPECT_GE(box.min().y(), -0.71 - 1e-6) << o.name;
    EXPECT_LE(box.max().y(), 0.31 + 1e-6) << o.name;
    EXPECT_LE(box.max().z(), 2.16 + 1e-6) << o.name;
    if (o.name.find("jamb") != std::string::npos) {
      EXPECT_NEAR(box.min().z(), 0.0, 1e-6) << o.name;
    }
  }
}

// Partitions stand in their channels and free-standing panels on their feet, none of which
// narrows a way past the glass.
TEST(ShippedScenesTest, PanesStandInChannelsOrOnFeetThatLeaveThePassagesFree) {
  const Scene corridor = Load("corridor_pane");
  EXPECT_THAT(FittingsOf(corridor, "glass_pane"),
              ::testing::ElementsAre("glass_pane/floor_channel"));
  for (const char* name : {"two_panes_gap", "opaque_control"}) {
    const Scene scene = Load(name);
    for (const char* panel : {"obstacle_left", "obstacle_right"})
      EXPECT_THAT(FittingsOf(scene, panel),
                  ::testing::ElementsAre(std::string(panel) + "/clamp_bottom_0",
                                         std::string(panel) + "/clamp_bottom_1"))
          << name;
  }
  for (const char* name : {"corridor_pane", "two_panes_gap", "opaque_control"}) {
    const Scene scene = Load(name);
    for (const Object& o : scene.objects) {
      if (o.fitted_to.empty()) continue;
      const Object* glass = nullptr;
      for (const Object& g : scene.objects)
        if (g.name == o.fitted_to) glass = &g;
      ASSERT_NE(glass, nullptr) << o.name;
      const Eigen::AlignedBox3d box = WorldBounds(o), pane = WorldBounds(*glass);
      EXPECT_GE(box.min().y(), pane.min().y() - 1e-6) << name << " " << o.name;
      EXPECT_LE(box.max().y(), pane.max().y() + 1e-6) << name << " " << o.name;
      EXPECT_GE(box.min().z(), -1e-6) << name << " " << o.name;
      // below the laser scanner (0.15 m), which therefore still sees through the installation
      EXPECT_LT(box.max().z(), scene.robot.range_sensor.mount_height) << name << " " << o.name;
    }
  }
}

TEST(ShippedScenesTest, BottlesAndVasesAreDynamicLathedMeshes) {
  const Scene scene = Load("bottles");
  int vessels = 0;
  for (const Object& o : scene.objects) {
    if (o.role != Role::kObstacle) continue;
    EXPECT_EQ(o.shape, Shape::kMesh) << o.name;
    EXPECT_EQ(o.physics, Physics::kDynamic) << o.name;
    EXPECT_GT(o.mass_kg, 0.0);
    EXPECT_TRUE(scene.IsTransparent(o)) << o.name;
    ++vessels;
  }
  EXPECT_GE(vessels, 5);
}

TEST(ShippedMeshesTest, AreClosedAndOutwardWound) {
  for (const char* file : {"bottle.obj", "vase.obj", "vase_cylinder.obj", "puddle.obj"}) {
    SCOPED_TRACE(file);
    const Mesh mesh = LoadMesh(std::string("scenes/meshes/") + file);
    EXPECT_TRUE(testing::WellFormed(mesh));
    EXPECT_TRUE(testing::ClosedAndOriented(mesh));
    EXPECT_TRUE(testing::WindingMatchesNormals(mesh));
    EXPECT_GT(testing::SignedVolume(mesh), 0.0);
    EXPECT_GE(Bounds(mesh).min().z(), -1e-6f);  // stands on z = 0
  }
}

}  // namespace
}  // namespace glassbot::scenes
