// The rolling two-layer log-odds grid: evidence integration along free segments (Amanatides &
// Woo's voxel traversal) and at hits, and the window's roll by whole cells.
#include "glassbot/controller/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glassbot/error.hpp"

namespace glassbot::controller {

OccupancyGrid::OccupancyGrid(const PlannerOptions& options)
    : resolution_(options.grid_resolution_m),
      cells_(static_cast<int>(std::lround(options.grid_size_m / options.grid_resolution_m))),
      recenter_m_(options.grid_recenter_m),
      hit_(static_cast<float>(options.log_odds_hit)),
      miss_(static_cast<float>(options.log_odds_miss)),
      max_(static_cast<float>(options.log_odds_max)),
      min_(static_cast<float>(options.log_odds_min)),
      occupied_at_(static_cast<float>(options.occupied_log_odds)) {
  GLASSBOT_CHECK_MSG(cells_ > 0 && resolution_ > 0, cells_ << " cells of " << resolution_ << " m");
  const std::size_t n = static_cast<std::size_t>(cells_) * cells_;
  for (std::vector<float>& layer : log_odds_) layer.assign(n, 0.0f);
  occupied_.assign(n, 0);
  mark_.assign(n, 0);
}

std::optional<Eigen::Vector2i> OccupancyGrid::CellOf(const Eigen::Vector2d& p) const {
  const double gx = std::floor(p.x() / resolution_) - origin_i_;
  const double gy = std::floor(p.y() / resolution_) - origin_j_;
  if (!(gx >= 0 && gy >= 0 && gx < cells_ && gy < cells_)) return std::nullopt;
  return Eigen::Vector2i(static_cast<int>(gx), static_cast<int>(gy));
}

Eigen::Vector2d OccupancyGrid::CellCentre(int i, int j) const {
  return {(origin_i_ + i + 0.5) * resolution_, (origin_j_ + j + 0.5) * resolution_};
}

void OccupancyGrid::Follow(const Eigen::Vector2d& p) {
  const long half = cells_ / 2;
  const long want_i = static_cast<long>(std::floor(p.x() / resolution_)) - half;
  const long want_j = static_cast<long>(std::floor(p.y() / resolution_)) - half;
  if (!placed_) {
    placed_ = true;
    origin_i_ = want_i;
    origin_j_ = want_j;
    return;
  }
  const double centre_x = (origin_i_ + cells_ / 2.0) * resolution_;
  const double centre_y = (origin_j_ + cells_ / 2.0) * resolution_;
  if (std::abs(p.x() - centre_x) <= recenter_m_ && std::abs(p.y() - centre_y) <= recenter_m_)
    return;

  // new cell (i, j) is old cell (i + di, j + dj)
  const long di = want_i - origin_i_, dj = want_j - origin_j_;
  for (std::vector<float>& layer : log_odds_) {
    scroll_.assign(layer.size(), 0.0f);
    for (int j = 0; j < cells_; ++j) {
      const long oj = j + dj;
      if (oj < 0 || oj >= cells_) continue;
      for (int i = 0; i < cells_; ++i) {
        const long oi = i + di;
        if (oi >= 0 && oi < cells_) scroll_[Index(i, j)] = layer[oj * cells_ + oi];
      }
    }
    layer.swap(scroll_);
  }
  origin_i_ = want_i;
  origin_j_ = want_j;
  for (int k = 0; k < cells_ * cells_; ++k) Refresh(k);
}

void OccupancyGrid::Touch(int index, std::uint8_t what) {
  if (mark_[index] == 0) touched_.push_back(index);
  mark_[index] |= what;
}

void OccupancyGrid::Traverse(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  // in cell units of the window
  const Eigen::Vector2d origin(origin_x(), origin_y());
  const Eigen::Vector2d p = (a - origin) / resolution_, q = (b - origin) / resolution_;
  const Eigen::Vector2d d = q - p;
  // clip to the window (Liang-Barsky)
  double t0 = 0.0, t1 = 1.0;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (p[k] < 0 || p[k] >= cells_) return;
      continue;
    }
    double ta = -p[k] / d[k], tb = (cells_ - p[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return;
  }
  const Eigen::Vector2d from = p + t0 * d, to = p + t1 * d;
  const Eigen::Vector2d span = to - from;
  auto cell = [&](double g) { return std::clamp(static_cast<int>(std::floor(g)), 0, cells_ - 1); };
  int i = cell(from.x()), j = cell(from.y());
  const int i_end = cell(to.x()), j_end = cell(to.y());

  // Amanatides & Woo: step into whichever cell boundary the segment crosses first
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int step_i = span.x() > 0 ? 1 : -1, step_j = span.y() > 0 ? 1 : -1;
  const double delta_i = span.x() != 0 ? std::abs(1.0 / span.x()) : kInf;
  const double delta_j = span.y() != 0 ? std::abs(1.0 / span.y()) : kInf;
  double next_i = span.x() > 0   ? (i + 1 - from.x()) / span.x()
                  : span.x() < 0 ? (from.x() - i) / -span.x()
                                 : kInf;
  double next_j = span.y() > 0   ? (j + 1 - from.y()) / span.y()
                  : span.y() < 0 ? (from.y() - j) / -span.y()
                                 : kInf;
  for (int guard = 0; guard <= 2 * cells_ + 2; ++guard) {
    Touch(Index(i, j), 1);
    if (i == i_end && j == j_end) break;
    if (next_i < next_j) {
      if (next_i > 1.0) break;
      i += step_i;
      next_i += delta_i;
    } else {
      if (next_j > 1.0) break;
      j += step_j;
      next_j += delta_j;
    }
    if (!Contains(i, j)) break;
  }
}

void OccupancyGrid::Integrate(Layer layer, const FloorEvidence& evidence, const Pose& X_OR) {
  if (!placed_) Follow({X_OR.x, X_OR.y});
  const double c = std::cos(X_OR.yaw), s = std::sin(X_OR.yaw);
  auto to_odom = [&](const Eigen::Vector2d& p_R) {
    return Eigen::Vector2d(X_OR.x + c * p_R.x() - s * p_R.y(), X_OR.y + s * p_R.x() + c * p_R.y());
  };
  for (const FloorSegment& segment : evidence.free)
    Traverse(to_odom(segment.from), to_odom(segment.to));
  for (const Eigen::Vector2d& hit : evidence.hits)
    if (const auto cell = CellOf(to_odom(hit))) Touch(Index(cell->x(), cell->y()), 2);

  std::vector<float>& values = log_odds_[static_cast<int>(layer)];
  for (int index : touched_) {
    float& value = values[index];
    value = (mark_[index] & 2) ? std::min(max_, value + hit_) : std::max(min_, value - miss_);
    mark_[index] = 0;
    Refresh(index);
  }
  touched_.clear();
}

void OccupancyGrid::Refresh(int index) {
  std::uint8_t occupied = 0;
  for (int layer = 0; layer < kLayers; ++layer)
    if (log_odds_[layer][index] >= occupied_at_) occupied |= LayerBit(static_cast<Layer>(layer));
  occupied_[index] = occupied;
}

float OccupancyGrid::LogOdds(Layer layer, int i, int j) const {
  GLASSBOT_CHECK_MSG(Contains(i, j), "cell " << i << "," << j);
  return log_odds_[static_cast<int>(layer)][Index(i, j)];
}

bool OccupancyGrid::Occupied(int i, int j) const {
  GLASSBOT_CHECK_MSG(Contains(i, j), "cell " << i << "," << j);
  return occupied_[Index(i, j)] != 0;
}

bool OccupancyGrid::Occupied(Layer layer, int i, int j) const {
  GLASSBOT_CHECK_MSG(Contains(i, j), "cell " << i << "," << j);
  return (occupied_[Index(i, j)] & LayerBit(layer)) != 0;
}

CellState OccupancyGrid::State(int i, int j) const {
  if (Occupied(i, j)) return CellState::kOccupied;
  for (const std::vector<float>& layer : log_odds_)
    if (layer[Index(i, j)] < 0) return CellState::kFree;
  return CellState::kUnknown;
}

void OccupancyGrid::Clear() {
  for (std::vector<float>& layer : log_odds_) std::fill(layer.begin(), layer.end(), 0.0f);
  std::fill(occupied_.begin(), occupied_.end(), 0);
}

}  // namespace glassbot::controller
