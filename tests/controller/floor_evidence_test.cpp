// The camera's glass and the laser's readings as floor evidence: pixel rays onto the floor,
// the lowest glass pixel of each column from a probability map or from classified nodes.
#include "glassbot/controller/floor_evidence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fake_world.hpp"
#include "glassbot/error.hpp"

namespace glassbot::controller {
namespace {

using detector::GlassColumns;
using detector::LowestGlass;

// pixel of a point in the robot frame, by the pinhole model
Eigen::Vector2d Pixel(const CameraGeometry& camera, const Eigen::Vector3d& p_R) {
  const Eigen::Vector3d p_C = camera.X_RC.inverse() * p_R;
  return {camera.fx * p_C.x() / p_C.z() + camera.cx, camera.fy * p_C.y() / p_C.z() + camera.cy};
}

TEST(FloorEvidenceTest, FloorPointInvertsThePinholeProjection) {
  const CameraGeometry camera = testing::Camera();
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(2.5, 0.7, 0.0),
                                   Eigen::Vector3d(0.8, -0.3, 0.0)}) {
    const Eigen::Vector2d uv = Pixel(camera, p);
    ASSERT_GE(uv.x(), 0);
    ASSERT_LT(uv.x(), camera.width);
    const auto back = FloorPoint(camera, uv.x(), uv.y());
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR((*back - p).norm(), 0.0, 1e-9);
  }
}

TEST(FloorEvidenceTest, RaysAtOrAboveTheHorizonMeetNoFloor) {
  // pitched down 15 deg with a 46.8 deg vertical field of view: the top rows look above it
  const CameraGeometry camera = testing::Camera();
  EXPECT_FALSE(FloorPoint(camera, 160, 0).has_value());
  const double horizon = camera.cy - camera.fy * std::tan(15.0 * std::numbers::pi / 180.0);
  EXPECT_FALSE(FloorPoint(camera, 160, horizon - 0.01).has_value());
  EXPECT_TRUE(FloorPoint(camera, 160, horizon + 1.0).has_value());
}

TEST(FloorEvidenceTest, LowestGlassOfAMapHonoursTheThreshold) {
  detector::Detection d;
  d.width = 8;
  d.height = 6;
  d.probability.width = 8;
  d.probability.height = 6;
  d.probability.values.assign(48, 0.0f);
  auto set = [&](int x, int y, float p) { d.probability.values[y * 8 + x] = p; };
  set(2, 1, 1.0f);
  set(2, 3, 0.5f);   // exactly the threshold: glass
  set(5, 4, 0.49f);  // below it: not glass
  set(5, 2, 0.9f);
  const GlassColumns columns = LowestGlass(d, 0.5);
  ASSERT_EQ(columns.width, 8);
  EXPECT_EQ(columns.lowest_row[2], 3);
  EXPECT_EQ(columns.lowest_row[5], 2);
  EXPECT_EQ(columns.lowest_row[0], -1);
}

TEST(FloorEvidenceTest, NodesWithoutAMapCoverTheirLatticeBlock) {
  // the collective-reward detector's nodes on a 10 px lattice at (5 + 10 k, 5 + 10 l)
  detector::Detection d;
  d.width = 40;
  d.height = 30;
  for (int y = 5; y < 30; y += 10)
    for (int x = 5; x < 40; x += 10) {
      detector::Node node;
      node.x = x;
      node.y = y;
      node.transparent = (x == 15 && y <= 15) || (x == 35 && y == 5);
      d.nodes.push_back(node);
    }
  const GlassColumns columns = LowestGlass(d, 0.5);
  ASSERT_EQ(columns.width, 40);
  EXPECT_EQ(columns.height, 30);
  for (int x = 10; x < 20; ++x) EXPECT_EQ(columns.lowest_row[x], 19) << x;  // node (15, 15)'s block
  for (int x = 30; x < 40; ++x) EXPECT_EQ(columns.lowest_row[x], 9) << x;
  for (int x : {0, 9, 20, 29}) EXPECT_EQ(columns.lowest_row[x], -1) << x;
}

TEST(FloorEvidenceTest, ColumnsMarkTheGlassFootAndFreeTheFloorBelowIt) {
  const CameraGeometry camera = testing::Camera();
  PlannerOptions options;
  GlassColumns columns;
  columns.width = camera.width;
  columns.height = camera.height;
  columns.lowest_row.assign(camera.width, -1);
  for (int u = 96; u <= 104; ++u) columns.lowest_row[u] = 150;  // a pane's foot, 0.9 m ahead
  FloorEvidence evidence;
  AddCameraEvidence(columns, camera, options, evidence);

  // every glass column's foot is a hit: the glass pixel's lower edge on the floor
  ASSERT_EQ(evidence.hits.size(), 9u);
  for (int u = 96; u <= 104; ++u)
    EXPECT_NEAR((evidence.hits[u - 96] - FloorPoint(camera, u, 150.5)->head<2>()).norm(), 0.0,
                1e-9);
  // free floor from every third column (at 320 px, 3 columns span 5 cm at 3.5 m)
  ASSERT_EQ(evidence.free.size(), 107u);
  const Eigen::Vector2d c = camera.X_RC.translation().head<2>();
  for (int k = 0; k < 107; ++k) {
    const int u = 3 * k;
    const FloorSegment& s = evidence.free[k];
    // from the image's bottom edge ...
    EXPECT_NEAR((s.from - FloorPoint(camera, u, camera.height - 0.5)->head<2>()).norm(), 0, 1e-9);
    // ... to the range, or to the margin short of the glass foot
    if (u >= 96 && u <= 104)
      EXPECT_NEAR((s.to - FloorPoint(camera, u, 150.5)->head<2>()).norm(), options.free_margin_m,
                  1e-9);
    else
      EXPECT_NEAR((s.to - c).norm(), options.camera_max_range_m, 1e-9) << u;
  }
}

TEST(FloorEvidenceTest, GlassDownToTheBottomRowTellsNothing) {
  // its foot is nearer than the floor the camera sees; the bottom edge's floor point lies
  // behind the glass, and marking it would put an obstacle where there is none
  const CameraGeometry camera = testing::Camera();
  GlassColumns columns;
  columns.width = camera.width;
  columns.height = camera.height;
  columns.lowest_row.assign(camera.width, camera.height - 1);
  FloorEvidence evidence;
  AddCameraEvidence(columns, camera, PlannerOptions{}, evidence);
  EXPECT_TRUE(evidence.hits.empty());
  EXPECT_TRUE(evidence.free.empty());
}

TEST(FloorEvidenceTest, GlassBeyondTheRangeIsNoHitButLimitsTheFreeFloor) {
  const CameraGeometry camera = testing::Camera();
  PlannerOptions options;
  options.camera_max_range_m = 1.0;
  GlassColumns columns;
  columns.width = camera.width;
  columns.height = camera.height;
  columns.lowest_row.assign(camera.width, -1);
  columns.lowest_row[160] = 80;  // far up the image: its foot lies beyond 1 m
  FloorEvidence evidence;
  AddCameraEvidence(columns, camera, options, evidence);
  EXPECT_TRUE(evidence.hits.empty());
  const Eigen::Vector2d c = camera.X_RC.translation().head<2>();
  for (const FloorSegment& s : evidence.free) EXPECT_NEAR((s.to - c).norm(), 1.0, 1e-9);
}

TEST(FloorEvidenceTest, LaserReadingsShorterThanTheRangeAreHits) {
  RangeScan scan;
  scan.bearing_rad = {0.5, 0.0, -0.5};
  scan.range_m = {1.0, 4.0, 2.0};
  LaserGeometry laser = testing::Laser();
  FloorEvidence evidence;
  AddLaserEvidence(scan, laser, evidence);
  ASSERT_EQ(evidence.free.size(), 3u);
  ASSERT_EQ(evidence.hits.size(), 2u);
  EXPECT_NEAR(
      (evidence.hits[0] - (laser.p_RL + Eigen::Vector2d(std::cos(0.5), std::sin(0.5)))).norm(), 0,
      1e-12);
  EXPECT_NEAR((evidence.free[1].to - Eigen::Vector2d(4.12, 0.0)).norm(), 0, 1e-12);
  EXPECT_EQ(evidence.free[2].from, laser.p_RL);
}

TEST(FloorEvidenceTest, BadGeometryNamesTheField) {
  CameraGeometry camera = testing::Camera();
  camera.fx = 0;
  try {
    camera.Validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fx"), std::string::npos) << e.what();
  }
  camera = testing::Camera();
  camera.X_RC.translation().z() = 0.0;
  EXPECT_THROW(camera.Validate(), Error);
  LaserGeometry laser;
  laser.max_range_m = -1;
  try {
    laser.Validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("max_range_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace glassbot::controller
