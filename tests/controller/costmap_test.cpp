// The planner's costmap: the distance field against brute force, and the navigation function's
// costs, its path through a gap and around a wall, and its seeds for a goal beyond the window.
#include "costmap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace glassbot::controller::internal {
namespace {

const Pose kOrigin{0.0, 0.0, 0.0};

// a grid around the origin with laser hits at `points`
OccupancyGrid GridWith(const PlannerOptions& options, const std::vector<Eigen::Vector2d>& points) {
  OccupancyGrid grid(options);
  grid.Follow({0.0, 0.0});
  FloorEvidence e;
  e.hits = points;
  grid.Integrate(Layer::kLaser, e, kOrigin);
  return grid;
}

TEST(CostmapTest, DistanceFieldIsExactAtCellCentres) {
  PlannerOptions options;
  options.grid_size_m = 3.0;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 25; ++k) points.emplace_back(coordinate(rng), coordinate(rng));
  const OccupancyGrid grid = GridWith(options, points);
  DistanceField field;
  field.Compute(grid);
  for (int j = 0; j < grid.cells(); ++j)
    for (int i = 0; i < grid.cells(); ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (int b = 0; b < grid.cells(); ++b)
        for (int a = 0; a < grid.cells(); ++a)
          if (grid.Occupied(a, b))
            best = std::min(best, std::hypot(a - i, b - j) * grid.resolution());
      ASSERT_NEAR(field.AtCell(i, j), best, 1e-5) << i << "," << j;
      EXPECT_NEAR(field.At(grid.CellCentre(i, j), -1.0), best, 1e-5);
    }
  EXPECT_EQ(field.At({10.0, 0.0}, -1.0), -1.0);  // beyond the window
}

TEST(CostmapTest, PathGoesThroughTheMiddleOfAGapToAGoalBeyondTheWindow) {
  // a wall across x = 1 with a 0.8 m gap at y in [0.6, 1.4]; the goal 10 m away straight ahead
  PlannerOptions options;
  std::vector<Eigen::Vector2d> wall;
  for (double y = -3.9; y < 3.9; y += 0.02)
    if (y < 0.6 || y > 1.4) wall.emplace_back(1.0, y);
  const OccupancyGrid grid = GridWith(options, wall);
  DistanceField field;
  field.Compute(grid);
  NavigationFunction navfn;
  const double reach = 0.24;
  navfn.Compute(grid, field, {10.0, 0.0}, reach, options);
  const std::vector<Eigen::Vector2d> path = navfn.PathFrom({0.0, 0.0});
  ASSERT_GT(path.size(), 10u);
  bool crossed = false;
  for (std::size_t k = 1; k < path.size(); ++k)
    if ((path[k - 1].x() - 1.0) * (path[k].x() - 1.0) <= 0) {
      EXPECT_NEAR(path[k].y(), 1.0, 0.1);  // the gap's middle
      crossed = true;
    }
  EXPECT_TRUE(crossed);
  // it ends on the window's border, nearest the goal; costs fall along it
  EXPECT_GT(path.back().x(), 3.8);
  for (std::size_t k = 1; k < path.size(); ++k)
    EXPECT_LT(navfn.At(path[k]), navfn.At(path[k - 1]) + 1e-9);
  // in the wall the footprint does not fit; in the open a cell costs 1 per metre
  EXPECT_EQ(navfn.CostAt({1.0, -2.0}), options.lethal_cost);
  EXPECT_EQ(navfn.CostAt({-2.0, -2.0}), 1.0);
  EXPECT_TRUE(navfn.ComputedFor(grid, {10.0, 0.0}));
  EXPECT_TRUE(navfn.ComputedFor(grid, {10.0, 0.04}));
  EXPECT_FALSE(navfn.ComputedFor(grid, {10.0, 0.1}));
}

TEST(CostmapTest, AGoalInsideIsTheLowestCellAndDistancesAreMetric) {
  PlannerOptions options;
  options.obstacle_cost = 0.0;
  const OccupancyGrid grid = GridWith(options, {});
  DistanceField field;
  field.Compute(grid);
  NavigationFunction navfn;
  const Eigen::Vector2d goal(1.05, 0.55);
  navfn.Compute(grid, field, goal, 0.24, options);
  EXPECT_NEAR(navfn.At(goal), 0.0, 0.08);
  // 8-connected: within 8 % of the straight-line distance in open space
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(-2.0, 0.5), Eigen::Vector2d(1.0, -2.5), Eigen::Vector2d(-2.5, -2.5)})
    EXPECT_NEAR(navfn.At(p) / (p - goal).norm(), 1.0, 0.085) << p.transpose();
  const std::vector<Eigen::Vector2d> path = navfn.PathFrom({-2.0, -2.0});
  EXPECT_LT((path.back() - goal).norm(), 0.08);
}

}  // namespace
}  // namespace glassbot::controller::internal
