// The rolling log-odds grid: its costmap_2d geometry, hits and free segments, the bounds, the
// layers kept apart, and memory that survives the window's roll.
#include "glassbot/controller/occupancy_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace glassbot::controller {
namespace {

const Pose kOrigin{0.0, 0.0, 0.0};

FloorEvidence Hit(const Eigen::Vector2d& p) {
  FloorEvidence e;
  e.hits.push_back(p);
  return e;
}
FloorEvidence Free(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  FloorEvidence e;
  e.free.push_back({a, b});
  return e;
}
bool OccupiedAt(const OccupancyGrid& grid, const Eigen::Vector2d& p) {
  const auto cell = grid.CellOf(p);
  return cell && grid.Occupied(cell->x(), cell->y());
}

TEST(OccupancyGridTest, GeometryIsCellAlignedAndCentredOnTheRobot) {
  PlannerOptions options;  // 8 m at 0.05 m
  OccupancyGrid grid(options);
  grid.Follow({1.23, -0.51});
  EXPECT_EQ(grid.cells(), 160);
  EXPECT_DOUBLE_EQ(grid.resolution(), 0.05);
  // the origin is a whole number of cells, the robot in the middle
  EXPECT_NEAR(std::remainder(grid.origin_x(), 0.05), 0.0, 1e-9);
  EXPECT_NEAR(grid.origin_x() + 4.0, 1.2, 0.051);
  EXPECT_NEAR(grid.origin_y() + 4.0, -0.55, 0.051);
  const auto cell = grid.CellOf({1.23, -0.51});
  ASSERT_TRUE(cell.has_value());
  const Eigen::Vector2d centre = grid.CellCentre(cell->x(), cell->y());
  EXPECT_LE(std::abs(centre.x() - 1.23), 0.025 + 1e-9);
  EXPECT_LE(std::abs(centre.y() + 0.51), 0.025 + 1e-9);
  EXPECT_FALSE(grid.CellOf({1.23 + 4.1, 0.0}).has_value());
  EXPECT_EQ(grid.State(cell->x(), cell->y()), CellState::kUnknown);
}

TEST(OccupancyGridTest, AHitMarksACellAndFreeViewsClearItWithinTheBound) {
  PlannerOptions options;
  OccupancyGrid grid(options);
  grid.Follow({0, 0});
  const Eigen::Vector2d p(1.0, 0.5);
  for (int k = 0; k < 20; ++k) grid.Integrate(Layer::kLaser, Hit(p), kOrigin);
  ASSERT_TRUE(OccupiedAt(grid, p));
  const auto cell = *grid.CellOf(p);
  EXPECT_FLOAT_EQ(grid.LogOdds(Layer::kLaser, cell.x(), cell.y()), options.log_odds_max);
  // (3.5 - 0.5) / 0.4 = 7.5: eight free views clear even a long-seen obstacle, seven do not
  for (int k = 0; k < 7; ++k) grid.Integrate(Layer::kLaser, Free({0, 0}, {2.0, 1.0}), kOrigin);
  EXPECT_TRUE(OccupiedAt(grid, p));
  grid.Integrate(Layer::kLaser, Free({0, 0}, {2.0, 1.0}), kOrigin);
  EXPECT_FALSE(OccupiedAt(grid, p));
  EXPECT_EQ(grid.State(cell.x(), cell.y()), CellState::kUnknown);  // 0.3: no longer an obstacle
  grid.Integrate(Layer::kLaser, Free({0, 0}, {2.0, 1.0}), kOrigin);
  EXPECT_EQ(grid.State(cell.x(), cell.y()), CellState::kFree);
}

TEST(OccupancyGridTest, EachCellChangesOncePerFrameAndAHitWins) {
  PlannerOptions options;
  OccupancyGrid grid(options);
  grid.Follow({0, 0});
  // forty rays of one frame through the same cells, one of them ending in a hit there
  FloorEvidence many;
  for (int k = 0; k < 40; ++k) many.free.push_back({{0.0, 0.0}, {1.0, 0.01 * k}});
  many.hits.push_back({0.5, 0.0});
  grid.Integrate(Layer::kLaser, many, kOrigin);
  const auto near = *grid.CellOf({0.2, 0.0});
  EXPECT_FLOAT_EQ(grid.LogOdds(Layer::kLaser, near.x(), near.y()), -options.log_odds_miss);
  EXPECT_TRUE(OccupiedAt(grid, {0.5, 0.0}));
}

TEST(OccupancyGridTest, EvidenceIsInTheRobotFrameAtItsPose) {
  PlannerOptions options;
  OccupancyGrid grid(options);
  const Pose robot{1.0, 2.0, std::numbers::pi / 2};       // facing +y
  grid.Integrate(Layer::kGlass, Hit({1.0, 0.0}), robot);  // 1 m ahead of it
  EXPECT_TRUE(OccupiedAt(grid, {1.0, 3.0}));
  EXPECT_FALSE(OccupiedAt(grid, {2.0, 2.0}));
}

TEST(OccupancyGridTest, TheLaserDoesNotClearGlassNorTheCameraWalls) {
  PlannerOptions options;
  OccupancyGrid grid(options);
  grid.Follow({0, 0});
  grid.Integrate(Layer::kGlass, Hit({1.0, 0.0}), kOrigin);  // a pane
  grid.Integrate(Layer::kLaser, Hit({0.0, 1.0}), kOrigin);  // a wall
  for (int k = 0; k < 20; ++k) {
    grid.Integrate(Layer::kLaser, Free({0, 0}, {3.0, 0.0}), kOrigin);  // rays through the pane
    grid.Integrate(Layer::kGlass, Free({0, 0}, {0.0, 3.0}), kOrigin);  // a view without glass
  }
  EXPECT_TRUE(OccupiedAt(grid, {1.0, 0.0}));
  EXPECT_TRUE(OccupiedAt(grid, {0.0, 1.0}));
  // each in its own layer, as the masks of occupied() say too
  const Eigen::Vector2i pane = *grid.CellOf({1.0, 0.0}), wall = *grid.CellOf({0.0, 1.0});
  EXPECT_TRUE(grid.Occupied(Layer::kGlass, pane.x(), pane.y()));
  EXPECT_FALSE(grid.Occupied(Layer::kLaser, pane.x(), pane.y()));
  EXPECT_TRUE(grid.Occupied(Layer::kLaser, wall.x(), wall.y()));
  EXPECT_FALSE(grid.Occupied(Layer::kGlass, wall.x(), wall.y()));
  EXPECT_EQ(grid.occupied()[pane.y() * grid.cells() + pane.x()], LayerBit(Layer::kGlass));
  EXPECT_EQ(grid.occupied()[wall.y() * grid.cells() + wall.x()], LayerBit(Layer::kLaser));
}

TEST(OccupancyGridTest, MemorySurvivesTheRollAndWhatLeavesTheWindowIsForgotten) {
  PlannerOptions options;
  OccupancyGrid grid(options);
  grid.Follow({0, 0});
  grid.Integrate(Layer::kGlass, Hit({-1.0, 0.3}), kOrigin);
  grid.Integrate(Layer::kLaser, Hit({0.5, -0.5}), kOrigin);
  const double before = grid.origin_x();
  grid.Follow({0.9, 0.0});  // within grid_recenter_m: no roll
  EXPECT_DOUBLE_EQ(grid.origin_x(), before);
  grid.Follow({2.5, 0.4});  // rolls
  EXPECT_NEAR(grid.origin_x(), before + 2.5, 0.051);
  EXPECT_TRUE(OccupiedAt(grid, {-1.0, 0.3}));
  EXPECT_TRUE(OccupiedAt(grid, {0.5, -0.5}));
  EXPECT_FALSE(OccupiedAt(grid, {-1.0, 0.6}));
  // 4 m ahead of the glass, the window no longer holds it; back again, it is gone
  grid.Follow({6.0, 0.0});
  grid.Follow({0.0, 0.0});
  EXPECT_FALSE(OccupiedAt(grid, {-1.0, 0.3}));
}

}  // namespace
}  // namespace glassbot::controller
