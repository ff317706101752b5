// What the planner computes from the occupancy grid each frame: the distance from every cell to
// the nearest obstacle, and a navigation function (cost to the goal) on a coarser copy of it.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "glassbot/controller/occupancy_grid.hpp"
#include "glassbot/controller/planner_options.hpp"

namespace glassbot::controller::internal {

// Exact Euclidean distance from each cell centre to the nearest occupied cell centre (m), by
// Felzenszwalb and Huttenlocher's lower envelope of parabolas, one pass per axis.
class DistanceField {
 public:
  // `layers`: the mask of LayerBit whose obstacles count (a cell occupied in another only is free)
  void Compute(const OccupancyGrid& grid, std::uint8_t layers = kAllLayers);
  // Distance at p (odometry frame; bilinear between cell centres), or `outside` beyond the
  // window, where nothing is known: free.
  double At(const Eigen::Vector2d& p, double outside) const;
  double AtCell(int i, int j) const { return distance_[i * cells_ + j]; }
  int cells() const { return cells_; }

 private:
  int cells_ = 0;
  double resolution_ = 0.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  std::vector<float> distance_;  // by column: (i, j) at i * cells_ + j
  // scratch of the passes
  std::vector<double> columns_, d_, z_;
  std::vector<int> v_;
};

// The cost to the goal by fast marching from the goal (or, for a goal outside the window, from
// every border cell at its straight-line distance to the goal: beyond the window nothing is
// known, so free) over cells of navfn_resolution_m. A cell costs 1 per metre in the open
// (unknown_cost where no sensor has seen it), more near obstacles (obstacle_cost over
// inflation_m beyond the footprint's reach and navfn_margin_m), tight_cost where only the arcs'
// margin fits, and where the footprint does not fit lethal_cost (opaque_lethal_cost where it
// would overlap what the laser sees), so every cell has a finite value, paths keep to the middle
// of gaps, and a way that only the camera's glass closes is dearer than an open one but cheaper
// than one through a wall.
class NavigationFunction {
 public:
  // `distance`: to every obstacle; `opaque`: to the laser layer's only. `reach_m`: the clearance
  // the footprint needs at its circles' centres (radius plus the arcs' safety margin).
  void Compute(const OccupancyGrid& grid, const DistanceField& distance,
               const DistanceField& opaque, const Eigen::Vector2d& goal, double reach_m,
               const PlannerOptions& options);
  // The cost per metre of a cell whose nearest obstacle is `clearance_m` beyond it and nearest
  // opaque obstacle `opaque_clearance_m`, as the last Compute priced it (`seen`: some sensor saw
  // the cell).
  double CellCost(double clearance_m, double opaque_clearance_m, bool seen) const;
  // Whether a cell that the last Compute priced at `cost` (CostAt) is now, at `clearance_m`,
  // in a harder band: tight or lethal where it was open, lethal where it was tight.
  bool Narrowed(double cost, double clearance_m) const;
  // Cost to the goal at p (m, bilinear between cell centres, clamped to the window).
  double At(const Eigen::Vector2d& p) const;
  // The cost per metre of the cell holding p (clamped to the window).
  double CostAt(const Eigen::Vector2d& p) const;
  // Whether it was computed for this window (origin and size) and goal (within half a cell).
  bool ComputedFor(const OccupancyGrid& grid, const Eigen::Vector2d& goal) const;
  // The path of steepest descent from p to where the function is lowest (the goal's cell or a
  // border cell), as cell centres, p first; empty outside the window.
  std::vector<Eigen::Vector2d> PathFrom(const Eigen::Vector2d& p) const;

  int cells() const { return cells_; }
  double resolution() const { return resolution_; }
  double ValueAtCell(int a, int b) const { return value_[Index(a, b)]; }

 private:
  // cells are stored with a border of one cell that is never entered
  int Index(int a, int b) const { return (b + 1) * stride_ + (a + 1); }
  Eigen::Vector2d Centre(int a, int b) const {
    return origin_ + resolution_ * Eigen::Vector2d(a + 0.5, b + 0.5);
  }

  int cells_ = 0;
  int factor_ = 1;  // grid cells per side of one of ours
  int stride_ = 0;
  double resolution_ = 0.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal_ = Eigen::Vector2d::Zero();
  int grid_cells_ = -1;
  double reach_m_ = 0.0;
  PlannerOptions options_;
  std::vector<float> cost_;   // per metre
  std::vector<float> value_;  // cost to the goal (m)
  // Compute's scratch
  std::vector<int> seeds_;
  std::vector<std::vector<int>> buckets_;
  std::vector<std::uint8_t> done_;
};

}  // namespace glassbot::controller::internal
