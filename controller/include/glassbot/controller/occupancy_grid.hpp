// The planner's memory of the floor: a square window of cells in the odometry frame that rolls
// with the robot (costmap_2d's rolling window), holding log-odds of occupancy in two layers.
// The layers are kept apart because each sensor is blind to the other's obstacles: a laser ray
// through a pane is no evidence that the pane is gone, nor is a view of floor without glass
// evidence against a wall that the floor-plane projection cannot see.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "glassbot/controller/floor_evidence.hpp"
#include "glassbot/controller/observation.hpp"
#include "glassbot/controller/planner_options.hpp"

namespace glassbot::controller {

enum class Layer {
  kGlass = 0,  // the camera's: glass and hazards projected onto the floor
  kLaser = 1,  // the laser's: opaque obstacles
};
inline constexpr int kLayers = 2;
// A layer's bit in the masks of OccupancyGrid::occupied()
constexpr std::uint8_t LayerBit(Layer layer) { return std::uint8_t(1u << static_cast<int>(layer)); }
inline constexpr std::uint8_t kAllLayers = (1u << kLayers) - 1;

enum class CellState { kUnknown, kFree, kOccupied };

class OccupancyGrid {
 public:
  // The window's size and resolution and the log-odds model from `options` (which must be valid).
  // Empty (every cell unknown) until the first Follow.
  explicit OccupancyGrid(const PlannerOptions& options);

  // Geometry, costmap_2d style: cell (i, j) covers [origin_x + i r, origin_x + (i + 1) r) x
  // [origin_y + j r, ...) of the odometry frame, r = resolution(), 0 <= i, j < cells().
  // The origin is always a whole number of cells, so a cell keeps its place when the window rolls.
  double resolution() const { return resolution_; }
  int cells() const { return cells_; }
  double origin_x() const { return origin_i_ * resolution_; }
  double origin_y() const { return origin_j_ * resolution_; }
  bool Contains(int i, int j) const { return i >= 0 && j >= 0 && i < cells_ && j < cells_; }
  // The cell holding point p (odometry frame, m); none outside the window.
  std::optional<Eigen::Vector2i> CellOf(const Eigen::Vector2d& p) const;
  Eigen::Vector2d CellCentre(int i, int j) const;

  // Keeps the robot at p near the centre: on the first call the window is centred on p; later
  // it rolls by whole cells once p is more than grid_recenter_m from the centre along x or y,
  // keeping every cell still inside and making the new ones unknown.
  void Follow(const Eigen::Vector2d& p);

  // Adds one frame of one sensor's evidence, given in the robot frame with the robot at X_OR.
  // Each cell the evidence touches changes once per call: +log_odds_hit if a hit falls in it,
  // else -log_odds_miss if a free segment crosses it, bounded to [log_odds_min, log_odds_max].
  // Evidence outside the window is dropped.
  void Integrate(Layer layer, const FloorEvidence& evidence, const Pose& X_OR);

  // Preconditions: Contains(i, j) (checked).
  float LogOdds(Layer layer, int i, int j) const;
  bool Occupied(int i, int j) const;  // some layer at or above occupied_log_odds
  bool Occupied(Layer layer, int i, int j) const;  // this layer at or above occupied_log_odds
  CellState State(int i,
                  int j) const;  // occupied; else free if some layer saw it free; else unknown
  // Every cell's occupied layers as a mask of LayerBit, row-major (index j * cells() + i), for
  // whole-grid passes.
  const std::vector<std::uint8_t>& occupied() const { return occupied_; }

  void Clear();  // every cell unknown; the window stays where it is

 private:
  int Index(int i, int j) const { return j * cells_ + i; }
  void Touch(int index, std::uint8_t what);
  void Traverse(const Eigen::Vector2d& a, const Eigen::Vector2d& b);  // marks free cells a -> b
  void Refresh(int index);  // recomputes occupied_[index] from the layers

  double resolution_ = 0.05;
  int cells_ = 0;
  double recenter_m_ = 1.0;
  float hit_ = 0.85f, miss_ = 0.4f, max_ = 3.5f, min_ = -2.0f, occupied_at_ = 0.5f;
  bool placed_ = false;
  long origin_i_ = 0, origin_j_ = 0;  // the origin in cells of the odometry frame
  std::vector<float> log_odds_[kLayers];
  std::vector<std::uint8_t> occupied_;
  // per-Integrate scratch: what touched each cell (1 = free, 2 = hit) and which cells were touched
  std::vector<std::uint8_t> mark_;
  std::vector<int> touched_;
  std::vector<float> scroll_;  // Follow's copy buffer
};

}  // namespace glassbot::controller
