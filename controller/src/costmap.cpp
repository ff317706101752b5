// The distance field (exact EDT) and the navigation function (Dijkstra on a coarser grid).
#include "costmap.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "glassbot/error.hpp"

namespace glassbot::controller::internal {
namespace {

// squared distance in cells standing for "no obstacle in this line": larger than any real one
constexpr double kFar = 1e12;

// One 1-D pass of Felzenszwalb & Huttenlocher (2012): d[q] = min_p (q - p)^2 + f[p].
void Transform1D(const double* f, int n, double* d, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    // drop the parabolas the new one hides (z[0] = -inf stops this at the first)
    double s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
    while (s <= z[k]) {
      --k;
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

void DistanceField::Compute(const OccupancyGrid& grid) {
  const int n = grid.cells();
  cells_ = n;
  resolution_ = grid.resolution();
  origin_ = {grid.origin_x(), grid.origin_y()};
  const std::vector<std::uint8_t>& occupied = grid.occupied();
  distance_.resize(static_cast<std::size_t>(n) * n);
  f_.resize(n);
  d_.resize(n);
  z_.resize(n + 1);
  v_.resize(n);
  std::vector<double>& rows = rows_;
  rows.resize(static_cast<std::size_t>(n) * n);

  // along x, row by row (a row without obstacles stays far)
  for (int j = 0; j < n; ++j) {
    bool any = false;
    for (int i = 0; i < n; ++i) {
      f_[i] = occupied[j * n + i] ? 0.0 : kFar;
      any |= occupied[j * n + i] != 0;
    }
    double* out = rows.data() + static_cast<std::size_t>(j) * n;
    if (!any) {
      std::fill(out, out + n, kFar);
      continue;
    }
    Transform1D(f_.data(), n, out, v_.data(), z_.data());
  }
  // along y, column by column
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) f_[j] = rows[static_cast<std::size_t>(j) * n + i];
    Transform1D(f_.data(), n, d_.data(), v_.data(), z_.data());
    for (int j = 0; j < n; ++j)
      distance_[static_cast<std::size_t>(j) * n + i] =
          static_cast<float>(std::sqrt(d_[j]) * resolution_);
  }
}

double DistanceField::At(const Eigen::Vector2d& p, double outside) const {
  const double gx = std::floor((p.x() - origin_.x()) / resolution_);
  const double gy = std::floor((p.y() - origin_.y()) / resolution_);
  if (!(gx >= 0 && gy >= 0 && gx < cells_ && gy < cells_)) return outside;
  return distance_[static_cast<std::size_t>(gy) * cells_ + static_cast<std::size_t>(gx)];
}

void NavigationFunction::Compute(const OccupancyGrid& grid, const DistanceField& distance,
                                 const Eigen::Vector2d& goal, double reach_m,
                                 const PlannerOptions& options) {
  const int n = grid.cells();
  factor_ = std::max(1, static_cast<int>(std::lround(options.navfn_resolution_m /
                                                      options.grid_resolution_m)));
  cells_ = (n + factor_ - 1) / factor_;
  resolution_ = factor_ * grid.resolution();
  origin_ = {grid.origin_x(), grid.origin_y()};
  const int m = cells_;
  const std::size_t count = static_cast<std::size_t>(m) * m;

  // cost per metre from the clearance of the cell's nearest obstacle (half a grid cell nearer
  // than the obstacle cell's centre)
  cost_.resize(count);
  for (int b = 0; b < m; ++b)
    for (int a = 0; a < m; ++a) {
      double nearest = std::numeric_limits<double>::infinity();
      for (int j = b * factor_; j < std::min(n, (b + 1) * factor_); ++j)
        for (int i = a * factor_; i < std::min(n, (a + 1) * factor_); ++i)
          nearest = std::min(nearest, distance.AtCell(i, j));
      const double clearance = nearest - grid.resolution() / 2;
      double cost = options.lethal_cost;
      if (clearance >= reach_m) {
        const double beyond = clearance - reach_m;
        const double near =
            options.inflation_m > 0 ? std::max(0.0, 1.0 - beyond / options.inflation_m) : 0.0;
        cost = 1.0 + options.obstacle_cost * near;
      }
      cost_[b * m + a] = static_cast<float>(cost);
    }

  // seeds: the goal's cell, or the border at the straight-line distance to a goal outside
  value_.assign(count, std::numeric_limits<float>::infinity());
  heap_.clear();
  auto seed = [&](int a, int b, double value) {
    const int index = b * m + a;
    if (value < value_[index]) {
      value_[index] = static_cast<float>(value);
      heap_.emplace_back(static_cast<float>(value), index);
    }
  };
  const Eigen::Vector2d g = (goal - origin_) / resolution_;
  if (g.x() >= 0 && g.y() >= 0 && g.x() < m && g.y() < m) {
    const int a = static_cast<int>(g.x()), b = static_cast<int>(g.y());
    seed(a, b, (Centre(a, b) - goal).norm());
  } else {
    for (int pass = 0; pass < 2 && heap_.empty(); ++pass)
      for (int b = 0; b < m; ++b)
        for (int a = 0; a < m; ++a) {
          if (a != 0 && b != 0 && a != m - 1 && b != m - 1) continue;
          // first pass: only cells the footprint fits in (else a wall crossing the border
          // would look like a way out)
          if (pass == 0 && cost_[b * m + a] >= options.lethal_cost) continue;
          seed(a, b, (Centre(a, b) - goal).norm());
        }
  }
  std::make_heap(heap_.begin(), heap_.end(), std::greater<>());

  // Dijkstra, 8-connected; an edge costs its length times the mean of its two cells' costs
  constexpr int kDa[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  constexpr int kDb[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const double diagonal = std::sqrt(2.0) * resolution_;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    const auto [value, index] = heap_.back();
    heap_.pop_back();
    if (value > value_[index]) continue;  // a stale entry
    const int a = index % m, b = index / m;
    for (int k = 0; k < 8; ++k) {
      const int na = a + kDa[k], nb = b + kDb[k];
      if (na < 0 || nb < 0 || na >= m || nb >= m) continue;
      const int next = nb * m + na;
      const double step = k < 4 ? resolution_ : diagonal;
      const float candidate =
          static_cast<float>(value + step * 0.5 * (cost_[index] + cost_[next]));
      if (candidate < value_[next]) {
        value_[next] = candidate;
        heap_.emplace_back(candidate, next);
        std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
      }
    }
  }
}

double NavigationFunction::At(const Eigen::Vector2d& p) const {
  GLASSBOT_CHECK(cells_ > 0);
  const Eigen::Vector2d g = (p - origin_) / resolution_ - Eigen::Vector2d(0.5, 0.5);
  const double x = std::clamp(g.x(), 0.0, cells_ - 1.0), y = std::clamp(g.y(), 0.0, cells_ - 1.0);
  const int a = std::min(static_cast<int>(x), cells_ - 2 < 0 ? 0 : cells_ - 2);
  const int b = std::min(static_cast<int>(y), cells_ - 2 < 0 ? 0 : cells_ - 2);
  if (cells_ == 1) return value_[0];
  const double fa = x - a, fb = y - b;
  const double v00 = value_[b * cells_ + a], v10 = value_[b * cells_ + a + 1];
  const double v01 = value_[(b + 1) * cells_ + a], v11 = value_[(b + 1) * cells_ + a + 1];
  return (1 - fb) * ((1 - fa) * v00 + fa * v10) + fb * ((1 - fa) * v01 + fa * v11);
}

std::vector<Eigen::Vector2d> NavigationFunction::PathFrom(const Eigen::Vector2d& p) const {
  std::vector<Eigen::Vector2d> path;
  const Eigen::Vector2d g = (p - origin_) / resolution_;
  if (!(g.x() >= 0 && g.y() >= 0 && g.x() < cells_ && g.y() < cells_)) return path;
  int a = static_cast<int>(g.x()), b = static_cast<int>(g.y());
  path.push_back(p);
  for (int guard = 0; guard < cells_ * cells_; ++guard) {
    int best = -1;
    float best_value = value_[b * cells_ + a];
    for (int db = -1; db <= 1; ++db)
      for (int da = -1; da <= 1; ++da) {
        const int na = a + da, nb = b + db;
        if ((da == 0 && db == 0) || na < 0 || nb < 0 || na >= cells_ || nb >= cells_) continue;
        if (value_[nb * cells_ + na] < best_value) {
          best_value = value_[nb * cells_ + na];
          best = nb * cells_ + na;
        }
      }
    if (best < 0) break;  // the goal's cell or a border seed
    a = best % cells_;
    b = best / cells_;
    path.push_back(Centre(a, b));
  }
  return path;
}

}  // namespace glassbot::controller::internal
