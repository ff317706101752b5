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

// a grid around the origin with laser hits at `points` and the floor seen free everywhere else
// with y >= seen_from_y (a hit wins over free in its cell)
OccupancyGrid GridWith(const PlannerOptions& options, const std::vector<Eigen::Vector2d>& points,
                       double seen_from_y = -1e9) {
  OccupancyGrid grid(options);
  grid.Follow({0.0, 0.0});
  FloorEvidence e;
  e.hits = points;
  const double half = options.grid_size_m / 2, r = options.grid_resolution_m;
  for (double y = std::max(-half, seen_from_y) + r / 2; y < half; y += r)
    e.free.push_back({{-half, y}, {half, y}});
  grid.Integrate(Layer::kLaser, e, kOrigin);
  return grid;
}

// the planner's navigation function on `grid`: the distance fields to every obstacle and to the
// laser's, then the fast marching
NavigationFunction NavfnOn(const OccupancyGrid& grid, const Eigen::Vector2d& goal, double reach,
                           const PlannerOptions& options) {
  DistanceField all, opaque;
  all.Compute(grid);
  opaque.Compute(grid, LayerBit(Layer::kLaser));
  NavigationFunction navfn;
  navfn.Compute(grid, all, opaque, goal, reach, options);
  return navfn;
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
  const NavigationFunction navfn = NavfnOn(grid, {10.0, 0.0}, 0.24, options);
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
  // in the wall (the laser's) the footprint does not fit; in the open a cell costs 1 per metre
  EXPECT_EQ(navfn.CostAt({1.0, -2.0}), options.opaque_lethal_cost);
  EXPECT_EQ(navfn.CostAt({-2.0, -2.0}), 1.0);
  EXPECT_TRUE(navfn.ComputedFor(grid, {10.0, 0.0}));
  EXPECT_TRUE(navfn.ComputedFor(grid, {10.0, 0.04}));
  EXPECT_FALSE(navfn.ComputedFor(grid, {10.0, 0.1}));
}

TEST(CostmapTest, AGoalInsideIsTheLowestCellAndDistancesAreMetric) {
  PlannerOptions options;
  options.obstacle_cost = 0.0;
  const OccupancyGrid grid = GridWith(options, {});
  const Eigen::Vector2d goal(1.05, 0.55);
  const NavigationFunction navfn = NavfnOn(grid, goal, 0.24, options);
  EXPECT_NEAR(navfn.At(goal), 0.0, 0.08);
  // 8-connected: within 8 % of the straight-line distance in open space
  for (const Eigen::Vector2d& p :
       {Eigen::Vector2d(-2.0, 0.5), Eigen::Vector2d(1.0, -2.5), Eigen::Vector2d(-2.5, -2.5)})
    EXPECT_NEAR(navfn.At(p) / (p - goal).norm(), 1.0, 0.085) << p.transpose();
  const std::vector<Eigen::Vector2d> path = navfn.PathFrom({-2.0, -2.0});
  EXPECT_LT((path.back() - goal).norm(), 0.08);
}

TEST(CostmapTest, AGapOnlyTheArcsFitIsTightAndTakenWhereThereIsNoWiderOne) {
  // a wall across x = 1 with one gap centred on a navigation cell's centre, y = 1.05; the goal
  // beyond it; the footprint's reach 0.24 m, navfn_margin_m 0.05
  PlannerOptions options;
  const double reach = 0.24;
  auto navfn_for = [&](double gap) {
    std::vector<Eigen::Vector2d> wall;
    for (double y = -3.9; y < 3.9; y += 0.02)
      if (std::abs(y - 1.05) > gap / 2) wall.emplace_back(1.0, y);
    return NavfnOn(GridWith(options, wall), {3.0, 0.0}, reach, options);
  };
  // a wide gap is open; one the arcs fit through, but not with the margin, is tight; one the
  // footprint does not fit is lethal
  EXPECT_LT(navfn_for(1.0).CostAt({1.05, 1.05}), options.tight_cost);
  const NavigationFunction tight = navfn_for(0.68);  // 0.275 m from the gap's middle cells
  EXPECT_EQ(tight.CostAt({1.05, 1.05}), options.tight_cost);
  EXPECT_EQ(navfn_for(0.4).CostAt({1.05, 1.05}), options.opaque_lethal_cost);
  // the tight gap is still the way through: cheaper than crossing the wall
  bool crossed = false;
  const std::vector<Eigen::Vector2d> path = tight.PathFrom({0.0, 0.0});
  for (std::size_t k = 1; k < path.size(); ++k)
    if ((path[k - 1].x() - 1.0) * (path[k].x() - 1.0) <= 0) {
      EXPECT_NEAR(path[k].y(), 1.05, 0.1);
      crossed = true;
    }
  EXPECT_TRUE(crossed);
  // a cell narrows when its clearance now puts it in a harder band
  EXPECT_TRUE(tight.Narrowed(1.0, reach - 0.01));                 // open -> lethal
  EXPECT_TRUE(tight.Narrowed(1.0, reach + 0.01));                 // open -> tight
  EXPECT_TRUE(tight.Narrowed(options.tight_cost, reach - 0.01));  // tight -> lethal
  EXPECT_FALSE(tight.Narrowed(options.tight_cost, reach + 0.01));
  EXPECT_FALSE(tight.Narrowed(1.0, reach + 0.06));
  EXPECT_FALSE(tight.Narrowed(options.lethal_cost, 0.0));
}

TEST(CostmapTest, FloorNoSensorHasSeenCostsMoreThanFloorSeenFree) {
  // floor seen free for y >= -0.5 only; a wall across x = 1 for |y| < 1, so the ways round it
  // above and below are as long, but the one below crosses unknown floor
  PlannerOptions options;
  options.obstacle_cost = 0.0;
  std::vector<Eigen::Vector2d> wall;
  for (double y = -1.0; y <= 1.0; y += 0.02) wall.emplace_back(1.0, y);
  const OccupancyGrid grid = GridWith(options, wall, -0.5);
  NavigationFunction navfn = NavfnOn(grid, {2.0, 0.0}, 0.24, options);
  EXPECT_EQ(navfn.CostAt({-2.0, 2.0}), 1.0);
  EXPECT_EQ(navfn.CostAt({-2.0, -2.0}), options.unknown_cost);
  const std::vector<Eigen::Vector2d> path = navfn.PathFrom({0.0, 0.0});
  double highest = 0.0, lowest = 0.0;
  for (const Eigen::Vector2d& q : path) {
    highest = std::max(highest, q.y());
    lowest = std::min(lowest, q.y());
  }
  EXPECT_GT(highest, 1.0);  // round the top, through floor seen free
  EXPECT_GT(lowest, -0.5);
  // with unknown_cost 1 the two ways cost the same
  options.unknown_cost = 1.0;
  navfn = NavfnOn(grid, {2.0, 0.0}, 0.24, options);
  EXPECT_EQ(navfn.CostAt({-2.0, -2.0}), 1.0);
}

TEST(CostmapTest, AWayOnlyTheCameraClosesIsTakenBeforeOneThroughAWall) {
  // a laser wall across x = 1 with a gap at y in [0.6, 1.4] that the camera's glass closes with a
  // band 0.3 m deep (deeper than the wall, so by length alone the wall would be cheaper to cross);
  // the goal 3 m away straight ahead, inside the window (a goal beyond it would be reached by
  // leaving the window on this side, where nothing is known); walls ten times dearer than glass
  PlannerOptions options;
  options.opaque_lethal_cost = 10 * options.lethal_cost;
  std::vector<Eigen::Vector2d> wall;
  for (double y = -4.0; y <= 4.0; y += 0.02)
    if (y < 0.6 || y > 1.4) wall.emplace_back(1.0, y);
  OccupancyGrid grid = GridWith(options, wall);
  FloorEvidence glass;
  for (double x = 1.0; x <= 1.3; x += 0.02)
    for (double y = 0.6; y <= 1.4; y += 0.02) glass.hits.emplace_back(x, y);
  grid.Integrate(Layer::kGlass, glass, kOrigin);
  // where the wall crosses the straight line to the goal (y = 0), or in the glass band's middle
  auto crossing = [&](const NavigationFunction& navfn) {
    const std::vector<Eigen::Vector2d> path = navfn.PathFrom({0.0, 0.0});
    for (std::size_t k = 1; k < path.size(); ++k)
      if ((path[k - 1].x() - 1.0) * (path[k].x() - 1.0) <= 0) return path[k].y();
    return std::numeric_limits<double>::quiet_NaN();
  };
  const NavigationFunction navfn = NavfnOn(grid, {3.0, 0.0}, 0.24, options);
  EXPECT_EQ(navfn.CostAt({1.15, 1.0}), options.lethal_cost);  // glass only
  EXPECT_EQ(navfn.CostAt({1.0, -2.0}), options.opaque_lethal_cost);
  EXPECT_NEAR(crossing(navfn), 1.0, 0.15);
  // priced alike, the thinner wall is the cheaper crossing: nearer the straight line
  options.opaque_lethal_cost = options.lethal_cost;
  EXPECT_LT(crossing(NavfnOn(grid, {3.0, 0.0}, 0.24, options)), 0.5);
}

}  // namespace
}  // namespace glassbot::controller::internal
