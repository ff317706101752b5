// The distance field (exact EDT) and the navigation function (fast marching on a coarser grid).
#include "costmap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glassbot/error.hpp"

namespace glassbot::controller::internal {
namespace {

// squared distance in cells standing for "no obstacle in this line": larger than any real one
constexpr double kFar = 1e12;

// One 1-D pass of Felzenszwalb & Huttenlocher (2012): d[q] = min_p (q - p)^2 + f[p]. Only the
// p with f[p] < kFar can be on the lower envelope, so only those are put on it (in a map with a
// few obstacles most are far); all far gives all far.
void Transform1D(const double* f, int n, double* d, int* v, double* z) {
  int first = 0;
  while (first < n && f[first] >= kFar) ++first;
  if (first == n) {
    std::fill(d, d + n, kFar);
    return;
  }
  int k = 0;
  v[0] = first;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = first + 1; q < n; ++q) {
    if (f[q] >= kFar) continue;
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

void DistanceField::Compute(const OccupancyGrid& grid, std::uint8_t layers) {
  const int n = grid.cells();
  cells_ = n;
  resolution_ = grid.resolution();
  origin_ = {grid.origin_x(), grid.origin_y()};
  const std::vector<std::uint8_t>& occupied = grid.occupied();
  const std::size_t count = static_cast<std::size_t>(n) * n;
  distance_.resize(count);
  columns_.resize(count);
  d_.resize(n);
  z_.resize(n + 1);
  v_.resize(n);

  // along x: the squared distance to the nearest obstacle of the row, by a scan each way,
  // stored by column for the second pass
  for (int j = 0; j < n; ++j) {
    const std::uint8_t* row = occupied.data() + static_cast<std::size_t>(j) * n;
    int last = -1;  // the last obstacle seen
    for (int i = 0; i < n; ++i) {
      if (row[i] & layers) last = i;
      columns_[static_cast<std::size_t>(i) * n + j] =
          last < 0 ? kFar : double(i - last) * (i - last);
    }
    last = -1;
    for (int i = n - 1; i >= 0; --i) {
      if (row[i] & layers) last = i;
      double& out = columns_[static_cast<std::size_t>(i) * n + j];
      if (last >= 0) out = std::min(out, double(last - i) * (last - i));
    }
  }
  // along y, column by column (both buffers are by column: contiguous here)
  for (int i = 0; i < n; ++i) {
    Transform1D(columns_.data() + static_cast<std::size_t>(i) * n, n, d_.data(), v_.data(),
                z_.data());
    float* out = distance_.data() + static_cast<std::size_t>(i) * n;
    const float resolution = static_cast<float>(resolution_);
    for (int j = 0; j < n; ++j) out[j] = std::sqrt(static_cast<float>(d_[j])) * resolution;
  }
}

double DistanceField::At(const Eigen::Vector2d& p, double outside) const {
  // bilinear between cell centres, so that the clearance of a moving footprint changes
  // smoothly rather than in steps of a cell
  const double gx = (p.x() - origin_.x()) / resolution_ - 0.5;
  const double gy = (p.y() - origin_.y()) / resolution_ - 0.5;
  if (!(gx >= -0.5 && gy >= -0.5 && gx < cells_ - 0.5 && gy < cells_ - 0.5)) return outside;
  const double x = std::clamp(gx, 0.0, cells_ - 1.0), y = std::clamp(gy, 0.0, cells_ - 1.0);
  const int i = std::min(static_cast<int>(x), cells_ - 2),
            j = std::min(static_cast<int>(y), cells_ - 2);
  const double fx = x - i, fy = y - j;
  const float* column = distance_.data() + static_cast<std::size_t>(i) * cells_ + j;  // (i, j)
  return (1 - fx) * ((1 - fy) * column[0] + fy * column[1]) +
         fx * ((1 - fy) * column[cells_] + fy * column[cells_ + 1]);
}

void NavigationFunction::Compute(const OccupancyGrid& grid, const DistanceField& distance,
                                 const DistanceField& opaque, const Eigen::Vector2d& goal,
                                 double reach_m, const PlannerOptions& options) {
  const int n = grid.cells();
  factor_ = std::max(
      1, static_cast<int>(std::lround(options.navfn_resolution_m / options.grid_resolution_m)));
  cells_ = (n + factor_ - 1) / factor_;
  resolution_ = factor_ * grid.resolution();
  origin_ = {grid.origin_x(), grid.origin_y()};
  goal_ = goal;
  grid_cells_ = n;
  reach_m_ = reach_m;
  options_ = options;
  const int m = cells_;
  stride_ = m + 2;  // a border of cells that are never entered saves the bounds checks
  const std::size_t count = static_cast<std::size_t>(stride_) * stride_;

  // cost per metre from the clearance of the cell's nearest obstacle (half a grid cell nearer
  // than the obstacle cell's centre)
  cost_.assign(count, 0.0f);
  done_.assign(count, 1);
  for (int b = 0; b < m; ++b)
    for (int a = 0; a < m; ++a) {
      double nearest = std::numeric_limits<double>::infinity(), nearest_opaque = nearest;
      bool seen = false;
      for (int j = b * factor_; j < std::min(n, (b + 1) * factor_); ++j)
        for (int i = a * factor_; i < std::min(n, (a + 1) * factor_); ++i) {
          nearest = std::min(nearest, distance.AtCell(i, j));
          nearest_opaque = std::min(nearest_opaque, opaque.AtCell(i, j));
          seen = seen || grid.State(i, j) != CellState::kUnknown;
        }
      const double half_cell = grid.resolution() / 2;
      const double cost = CellCost(nearest - half_cell, nearest_opaque - half_cell, seen);
      cost_[Index(a, b)] = static_cast<float>(cost);
      done_[Index(a, b)] = 0;
    }

  // seeds: the goal's cell, or the border at the straight-line distance to a goal outside
  value_.assign(count, std::numeric_limits<float>::infinity());
  seeds_.clear();
  auto seed = [&](int a, int b, double value) {
    const int index = Index(a, b);
    if (value < value_[index]) {
      value_[index] = static_cast<float>(value);
      seeds_.push_back(index);
    }
  };
  const Eigen::Vector2d g = (goal - origin_) / resolution_;
  if (g.x() >= 0 && g.y() >= 0 && g.x() < m && g.y() < m) {
    const int a = static_cast<int>(g.x()), b = static_cast<int>(g.y());
    seed(a, b, (Centre(a, b) - goal).norm());
  } else {
    for (int pass = 0; pass < 2 && seeds_.empty(); ++pass)
      for (int b = 0; b < m; ++b)
        for (int a = 0; a < m; ++a) {
          if (a != 0 && b != 0 && a != m - 1 && b != m - 1) continue;
          // first pass: only cells the footprint fits in (else a wall crossing the border
          // would look like a way out)
          if (pass == 0 && cost_[Index(a, b)] >= options.lethal_cost) continue;
          seed(a, b, (Centre(a, b) - goal).norm());
        }
  }

  // The fast marching method (Sethian 1996): each cell's value solves the eikonal equation
  // |grad T| = cost from its accepted neighbours, so that in the open the value is the
  // straight-line distance to the goal in every direction (an 8-connected Dijkstra's would be
  // the octile distance, whose gradient points along the axes and diagonals only). Cells are
  // taken in order from Dial's bucket queue ("untidy" fast marching, Yatziv et al. 2006):
  // buckets as wide as the least step a value makes (a cell's side over sqrt 2, in the open),
  // in a ring that spans the seeds' spread and the dearest step.
  const double h = resolution_;
  const double width = h / std::sqrt(2.0), per_width = 1.0 / width;
  double lowest = std::numeric_limits<double>::infinity(), highest = 0.0;
  for (int index : seeds_) {
    lowest = std::min<double>(lowest, value_[index]);
    highest = std::max<double>(highest, value_[index]);
  }
  const double dearest = h * std::max({options.opaque_lethal_cost, options.tight_cost,
                                       options.unknown_cost + options.obstacle_cost});
  const long ring = static_cast<long>(std::ceil((highest - lowest + dearest) * per_width)) + 2;
  if (static_cast<long>(buckets_.size()) < ring) buckets_.resize(ring);
  for (std::vector<int>& bucket : buckets_) bucket.clear();
  // values are >= 0, so truncation is the floor
  auto bucket_of = [per_width](double value) { return static_cast<long>(value * per_width); };
  long pending = 0;
  for (int index : seeds_) {
    buckets_[bucket_of(value_[index]) % ring].push_back(index);
    ++pending;
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // an accepted cell's value; the border (never entered) and cells not yet taken count as none
  auto accepted = [&](int index) { return done_[index] && std::isfinite(value_[index]) ? double(value_[index]) : kInf; };
  const int offsets[4] = {1, -1, stride_, -stride_};
  for (long current = seeds_.empty() ? 0 : bucket_of(lowest); pending > 0; ++current) {
    std::vector<int>& bucket = buckets_[current % ring];
    // the bucket may grow while it is taken (a step of exactly its width can round into it)
    for (std::size_t k = 0; k < bucket.size(); ++k) {
      const int index = bucket[k];
      --pending;
      if (done_[index] || bucket_of(value_[index]) != current) continue;  // stale
      done_[index] = 1;
      for (int e = 0; e < 4; ++e) {
        const int next = index + offsets[e];
        if (done_[next]) continue;
        // the least accepted neighbour along each axis, and the upwind update from them
        const double tx = std::min(accepted(next - 1), accepted(next + 1));
        const double ty = std::min(accepted(next - stride_), accepted(next + stride_));
        const double f = h * cost_[next];
        const double t = std::abs(tx - ty) >= f
                             ? std::min(tx, ty) + f
                             : 0.5 * (tx + ty + std::sqrt(2 * f * f - (tx - ty) * (tx - ty)));
        const float candidate = static_cast<float>(t);
        if (candidate < value_[next]) {
          value_[next] = candidate;
          buckets_[std::max(current, bucket_of(candidate)) % ring].push_back(next);
          ++pending;
        }
      }
    }
    bucket.clear();
  }
}

double NavigationFunction::CellCost(double clearance_m, double opaque_clearance_m,
                                    bool seen) const {
  const PlannerOptions& o = options_;
  if (opaque_clearance_m < reach_m_) return o.opaque_lethal_cost;
  if (clearance_m < reach_m_) return o.lethal_cost;
  const double beyond = clearance_m - reach_m_ - o.navfn_margin_m;
  if (beyond < 0) return o.tight_cost;
  const double near = o.inflation_m > 0 ? std::max(0.0, 1.0 - beyond / o.inflation_m) : 0.0;
  return (seen ? 1.0 : o.unknown_cost) + o.obstacle_cost * near;
}

bool NavigationFunction::Narrowed(double cost, double clearance_m) const {
  // the bands by cost (as stored: in floats): lethal, tight, open (the open band's costs lie
  // below tight_cost unless the options make them overlap; then those count as tight)
  auto band = [this](double c) {
    const float f = static_cast<float>(c);
    return f >= static_cast<float>(options_.lethal_cost)  ? 2
           : f >= static_cast<float>(options_.tight_cost) ? 1
                                                          : 0;
  };
  // (glass or opaque: both lethal costs are in the lethal band)
  return band(CellCost(clearance_m, clearance_m, /*seen=*/true)) > band(cost);
}

double NavigationFunction::At(const Eigen::Vector2d& p) const {
  GLASSBOT_CHECK(cells_ > 0);
  if (cells_ == 1) return value_[Index(0, 0)];
  const Eigen::Vector2d g = (p - origin_) / resolution_ - Eigen::Vector2d(0.5, 0.5);
  const double x = std::clamp(g.x(), 0.0, cells_ - 1.0), y = std::clamp(g.y(), 0.0, cells_ - 1.0);
  const int a = std::min(static_cast<int>(x), cells_ - 2);
  const int b = std::min(static_cast<int>(y), cells_ - 2);
  const double fa = x - a, fb = y - b;
  const double v00 = value_[Index(a, b)], v10 = value_[Index(a + 1, b)];
  const double v01 = value_[Index(a, b + 1)], v11 = value_[Index(a + 1, b + 1)];
  return (1 - fb) * ((1 - fa) * v00 + fa * v10) + fb * ((1 - fa) * v01 + fa * v11);
}

double NavigationFunction::CostAt(const Eigen::Vector2d& p) const {
  GLASSBOT_CHECK(cells_ > 0);
  const Eigen::Vector2d g = (p - origin_) / resolution_;
  const int a = std::clamp(static_cast<int>(std::floor(g.x())), 0, cells_ - 1);
  const int b = std::clamp(static_cast<int>(std::floor(g.y())), 0, cells_ - 1);
  return cost_[Index(a, b)];
}

bool NavigationFunction::ComputedFor(const OccupancyGrid& grid, const Eigen::Vector2d& goal) const {
  // a goal that moved less than half a cell (as one given through drifting odometry does from
  // frame to frame) would seed the same cell
  return grid_cells_ == grid.cells() &&
         origin_ == Eigen::Vector2d(grid.origin_x(), grid.origin_y()) &&
         (goal_ - goal).norm() < resolution_ / 2;
}

std::vector<Eigen::Vector2d> NavigationFunction::PathFrom(const Eigen::Vector2d& p) const {
  std::vector<Eigen::Vector2d> path;
  const Eigen::Vector2d g = (p - origin_) / resolution_;
  if (!(g.x() >= 0 && g.y() >= 0 && g.x() < cells_ && g.y() < cells_)) return path;
  int a = static_cast<int>(g.x()), b = static_cast<int>(g.y());
  path.push_back(p);
  for (int guard = 0; guard < cells_ * cells_; ++guard) {
    // the neighbour the value falls to fastest per metre (the steepest descent; by value alone
    // the longer diagonal steps would win)
    int best_a = -1, best_b = -1;
    const float here = value_[Index(a, b)];
    double best_slope = 0.0;
    for (int db = -1; db <= 1; ++db)
      for (int da = -1; da <= 1; ++da) {
        if (da == 0 && db == 0) continue;
        // the border cells are infinite: never lower
        const double slope = (here - value_[Index(a + da, b + db)]) / (da && db ? std::sqrt(2.0) : 1.0);
        if (slope > best_slope) {
          best_slope = slope;
          best_a = a + da;
          best_b = b + db;
        }
      }
    if (best_a < 0) break;  // the goal's cell or a border seed
    a = best_a;
    b = best_b;
    path.push_back(Centre(a, b));
  }
  return path;
}

}  // namespace glassbot::controller::internal
